#pragma once
/// @file
/// ComEstimator: the COM Kalman filter (eq. 12-14) with change detection wired in. Feed it
/// timestamped measurements in the tray frame; on a detected load change it restarts the
/// filter's covariance so the estimate converges to the new COM. update() is noexcept and
/// allocation-free.

#include <cmath>
#include <cstdint>

#include <wrench_balancing/estimation/change_detector.hpp>
#include <wrench_balancing/estimation/com_kalman_filter.hpp>

namespace wrench_balancing::estimation {

/// Configuration of ComEstimator.
struct ComEstimatorOptions {
  ComKalmanFilterOptions filter;
  ChangeDetectorOptions detector;
  bool detect_changes = true;  ///< false: the plain filter of the paper
};

/// Outcome of one ComEstimator::update().
struct ComEstimatorResult {
  ComUpdateResult filter;         ///< what the filter did with the measurement
  ChangeDetectorResult detector;  ///< the change test (armed == false while it builds up)
  bool change_detected = false;   ///< a load change was detected at this sample
};

/// The filter plus the change detector; see the file comment.
class ComEstimator {
 public:
  /// Throws std::invalid_argument when an option is invalid.
  explicit ComEstimator(const ComEstimatorOptions& options = {})
      : options_(options),
        filter_(options.filter),
        detector_(options.detector, options.filter.observation_covariance) {}

  /// Processes the measurement taken at time `t` [s]. The first call uses dt = 0; a later call
  /// with t earlier than the previous one is rejected as kInvalidTimeStep.
  ComEstimatorResult update(const ComMeasurement& m, double t) noexcept {
    ComEstimatorResult result;
    const double dt = has_time_ ? t - last_time_ : 0.0;
    result.filter = filter_.update(m, dt);
    if (result.filter.status == ComUpdateStatus::kInvalidTimeStep) return result;
    last_time_ = t;
    has_time_ = true;
    if (!options_.detect_changes) return result;
    // Gated measurements are still evidence of a change: a large jump fails the gate.
    result.detector = detector_.update(result.filter.observation);
    if (result.detector.change) {
      result.change_detected = true;
      ++changes_;
      last_change_time_ = t;
      filter_.restart_covariance();
      detector_.reset();
    }
    return result;
  }

  /// The load may have changed in a way the detector could not see (e.g. found by comparing a
  /// move's measured result with its prediction): forget the confidence and the reference.
  void restart() noexcept {
    filter_.restart_covariance();
    detector_.reset();
  }

  const ComKalmanFilter& filter() const noexcept { return filter_; }
  const ChangeDetector& detector() const noexcept { return detector_; }
  /// Number of detected load changes.
  std::uint64_t changes() const noexcept { return changes_; }
  /// Time of the last detected change [s]; NaN if none.
  double last_change_time() const noexcept { return last_change_time_; }

 private:
  ComEstimatorOptions options_;
  ComKalmanFilter filter_;
  ChangeDetector detector_;
  bool has_time_ = false;
  double last_time_ = 0.0;
  std::uint64_t changes_ = 0;
  double last_change_time_ = std::nan("");
};

}  // namespace wrench_balancing::estimation
