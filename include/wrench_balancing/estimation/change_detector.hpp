#pragma once
/// @file
/// Detects that the tray's load changed (an object added, removed or moved) from the stream of
/// COM observations, eq. (13): a windowed generalized likelihood ratio (GLR) test that compares
/// the last W observations with a reference made of all older observations since the last reset.
/// Beyond the paper, where a person had to prompt the system. Header-only; update() is noexcept
/// and allocation-free (the window's ring buffer is allocated once, in the constructor).
///
/// The test. Each accepted observation gives a_k = C^T R^-1 C (2 x 2) and b_k = C^T R^-1 z. The
/// reference (samples older than the window) has the least-squares COM p_ref = A_ref^-1 b_ref
/// with covariance A_ref^-1. Over the window, J = sum a_k and d = sum b_k; if the COM did not
/// change, the residual r = d - J p_ref is Gaussian with zero mean and covariance
/// J + J A_ref^-1 J (window and reference hold disjoint, independent samples), so
///   T_com = r^T (J + J A_ref^-1 J)^-1 r  ~  chi-square(2).
/// The load's weight w = |f_com| gives a second, independent channel: the difference of the
/// window's and the reference's mean weight, with variance sigma_w^2 (1/W + 1/N_ref), squared
/// and normalised, T_w ~ chi-square(1). An alarm is raised when T = T_com + T_w exceeds the
/// chi-square(2 or 3) quantile of `false_alarm_probability`.
///
/// Hold: while T is above the (much lower) quantile of `hold_probability`, the observations that
/// leave the window are dropped instead of joining the reference, so that a change too small to
/// raise the alarm at once does not leak into the reference and hide itself; the window keeps
/// testing the new data against the old reference until the alarm is raised (or T falls back).

#include <cmath>
#include <cstddef>
#include <vector>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/estimation/chi_square.hpp>
#include <wrench_balancing/estimation/com_kalman_filter.hpp>

namespace wrench_balancing::estimation {

/// Configuration of ChangeDetector.
struct ChangeDetectorOptions {
  /// W: the number of most recent observations tested against the reference [samples].
  std::size_t window = 200;
  /// No test until the reference holds at least this many observations [samples].
  std::size_t min_reference_samples = 200;
  /// Probability that one test of a static load exceeds the threshold. Consecutive tests share
  /// samples, so the false-alarm rate per sample is at most this.
  double false_alarm_probability = 1e-7;
  /// While a test exceeds the quantile of this probability, samples leaving the window are not
  /// added to the reference (see the file comment). Must be >= false_alarm_probability.
  double hold_probability = 1e-2;
  /// Standard deviation of |f_com| per sample [N]; <= 0 disables the weight channel.
  double weight_noise_std = 0.1;

  /// Throws std::invalid_argument naming the bad field.
  void validate() const {
    const char* where = "ChangeDetectorOptions";
    if (window < 1) throw_invalid_argument(where, "window", window, "must be at least 1");
    if (min_reference_samples < 1) {
      throw_invalid_argument(where, "min_reference_samples", min_reference_samples,
                             "must be at least 1");
    }
    if (!(false_alarm_probability > 0.0 && false_alarm_probability < 1.0)) {
      throw_invalid_argument(where, "false_alarm_probability", false_alarm_probability,
                             "must be in (0, 1)");
    }
    if (!(hold_probability >= false_alarm_probability && hold_probability < 1.0)) {
      throw_invalid_argument(where, "hold_probability", hold_probability,
                             "must be in [false_alarm_probability, 1)");
    }
    if (!std::isfinite(weight_noise_std)) {
      throw_invalid_argument(where, "weight_noise_std", weight_noise_std,
                             "must be finite (<= 0 disables the weight channel)");
    }
  }
};

/// Outcome of one ChangeDetector::update().
struct ChangeDetectorResult {
  bool armed = false;             ///< the reference and the window are full: a test was made
  bool change = false;            ///< the test exceeded the threshold
  double statistic = 0.0;         ///< T = T_com + T_w
  double com_statistic = 0.0;     ///< T_com, chi-square(2) without a change
  double weight_statistic = 0.0;  ///< T_w, chi-square(1) without a change (0 when disabled)
  bool holding = false;           ///< T is above the hold threshold: the reference is frozen
};

/// Windowed GLR change detector on COM observations (see the file comment).
class ChangeDetector {
 public:
  /// `observation_covariance`: R of the filter [N^2 m^2]. Throws std::invalid_argument.
  explicit ChangeDetector(const ChangeDetectorOptions& options = {},
                          const Matrix3& observation_covariance = 0.1 * Matrix3::Identity())
      : options_(options) {
    options_.validate();
    if (!is_positive_definite(observation_covariance)) {
      throw_invalid_argument("ChangeDetector", "observation_covariance",
                             observation_covariance.diagonal().transpose(),
                             "must be finite and positive definite");
    }
    R_inv_ = observation_covariance.inverse();
    const bool weight = options_.weight_noise_std > 0.0;
    weight_variance_ = weight ? options_.weight_noise_std * options_.weight_noise_std : 0.0;
    threshold_ = chi_square_upper_quantile(options_.false_alarm_probability, weight ? 3 : 2);
    hold_threshold_ = chi_square_upper_quantile(options_.hold_probability, weight ? 3 : 2);
    ring_.resize(options_.window);
    reset();
  }

  /// Forgets everything: the next min_reference_samples + window observations build a new
  /// reference before any test.
  void reset() noexcept {
    A_ref_.setZero();
    b_ref_.setZero();
    w_ref_ = 0.0;
    n_ref_ = 0;
    J_.setZero();
    d_.setZero();
    w_win_ = 0.0;
    n_win_ = 0;
    head_ = 0;
    holding_ = false;
  }

  /// Adds one observation (only accepted ones, status == kAccepted, are used) and tests.
  ChangeDetectorResult update(const ComObservation& o) noexcept {
    ChangeDetectorResult result;
    if (o.status != ComUpdateStatus::kAccepted) return result;
    Entry e;
    const Matrix23 CtRinv = o.C.transpose() * R_inv_;
    e.a = CtRinv * o.C;
    e.b = CtRinv * o.z;
    e.w = o.f_com.norm();
    if (n_win_ == options_.window) {  // the oldest leaves the window for the reference
      const Entry& old = ring_[head_];
      if (!holding_) {
        A_ref_ += old.a;
        b_ref_ += old.b;
        w_ref_ += old.w;
        ++n_ref_;
      }
      J_ -= old.a;
      d_ -= old.b;
      w_win_ -= old.w;
      --n_win_;
    }
    ring_[head_] = e;
    head_ = (head_ + 1) % options_.window;
    J_ += e.a;
    d_ += e.b;
    w_win_ += e.w;
    ++n_win_;
    if (n_win_ < options_.window || n_ref_ < options_.min_reference_samples) return result;

    result.armed = true;
    const Matrix2 A_ref_inv = inverse2(A_ref_);
    const Vector2 p_ref = A_ref_inv * b_ref_;
    const Vector2 r = d_ - J_ * p_ref;
    const Matrix2 cov = J_ + J_ * A_ref_inv * J_;
    result.com_statistic = r.dot(inverse2(cov) * r);
    if (weight_variance_ > 0.0) {
      const double n_w = static_cast<double>(n_win_);
      const double n_r = static_cast<double>(n_ref_);
      const double diff = w_win_ / n_w - w_ref_ / n_r;
      result.weight_statistic = diff * diff / (weight_variance_ * (1.0 / n_w + 1.0 / n_r));
    }
    result.statistic = result.com_statistic + result.weight_statistic;
    result.change = !(result.statistic <= threshold_);  // NaN counts as a change
    holding_ = !(result.statistic <= hold_threshold_);
    result.holding = holding_;
    return result;
  }

  /// The alarm threshold on T (chi-square quantile) [-].
  double threshold() const noexcept { return threshold_; }
  /// The hold threshold on T [-].
  double hold_threshold() const noexcept { return hold_threshold_; }
  /// Least-squares COM of the reference, (x, y) in T [m]; zero before any reference sample.
  Vector2 reference_estimate() const noexcept {
    if (n_ref_ == 0) return Vector2::Zero();
    return inverse2(A_ref_) * b_ref_;
  }
  /// Observations in the reference.
  std::size_t reference_samples() const noexcept { return n_ref_; }
  const ChangeDetectorOptions& options() const noexcept { return options_; }

 private:
  struct Entry {
    Matrix2 a = Matrix2::Zero();
    Vector2 b = Vector2::Zero();
    double w = 0.0;
  };

  ChangeDetectorOptions options_;
  Matrix3 R_inv_ = Matrix3::Identity();
  double weight_variance_ = 0.0;
  double threshold_ = 0.0;
  double hold_threshold_ = 0.0;
  bool holding_ = false;
  std::vector<Entry> ring_;
  std::size_t head_ = 0;
  Matrix2 A_ref_ = Matrix2::Zero();
  Vector2 b_ref_ = Vector2::Zero();
  double w_ref_ = 0.0;
  std::size_t n_ref_ = 0;
  Matrix2 J_ = Matrix2::Zero();
  Vector2 d_ = Vector2::Zero();
  double w_win_ = 0.0;
  std::size_t n_win_ = 0;
};

}  // namespace wrench_balancing::estimation
