#pragma once
/// @file
/// The COM Kalman filter of the paper, eq. (12)-(14): a constant state p_com and the observation
/// z = C p_com built from the two grasp wrenches. Everything is in the tray frame T (origin at the
/// centre of the top surface, n = +z), SI units. Sign convention (docs/conventions.md): f_i and
/// tau_i are the force and torque the tray exerts on gripper i at p_i; f_com = f1 + f2 is the
/// load's weight.
///
/// Two measurement models share C = -S(f_com) (MeasurementModel):
///  - kEquilibrium (default): the tray's moment balance about the origin of T,
///      z := tau1 + tau2 + p1 x f1 + p2 x f2 = p_com x f_com = -S(f_com) p_com = C p_com.
///    It holds for any split of the load between the grasps (model/grasp_statics.hpp), so it is
///    exact on a real robot, whose two grasps share the load's moment.
///  - kPaper: eq. (13) as printed. From eq. (2), (5), (6): f1 = r'_2 f_com, f2 = r'_1 f_com
///    (eq. 14), and (tau1 + tau2)/2 = r_a x f_com with r_a = p_com - q, q = r'_1 p2 + r'_2 p1, so
///      z := (tau1 + tau2)/2 - S(f_com) q = C p_com.
///    Exact only when each arm carries the whole moment r_a x f_com (eq. 6). With physical
///    torques (tau1 + tau2 = r_a x f_com in total) it places the COM at half its distance from
///    the grasp line, whatever the split (tests/estimation/com_kalman_filter_test.cpp shows it).
///
/// C has rank 2 (its null space is f_com): the COM component along the load is unobservable. The
/// state is therefore the in-plane coordinates s = (x, y) of p_com = E s, E = [e_x e_y] (the
/// COM projected on the top surface z = 0, as in the model), and the filter uses C E (3 x 2).
/// The update is noexcept, fixed-size and allocation-free.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include <Eigen/LU>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/math.hpp>
#include <wrench_balancing/core/small_matrix.hpp>
#include <wrench_balancing/core/status.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/estimation/chi_square.hpp>
#include <wrench_balancing/model/wrench_model.hpp>

namespace wrench_balancing::estimation {

using Matrix32 = Eigen::Matrix<double, 3, 2>;
using Matrix23 = Eigen::Matrix<double, 2, 3>;

/// One synchronous pair of grasp wrenches, all in the tray frame T (the output of
/// preprocess_wrench() for both arms, or a simulator).
struct ComMeasurement {
  Vector3 f1 = Vector3::Zero();    ///< force the tray exerts on gripper 1 at p1 [N]
  Vector3 tau1 = Vector3::Zero();  ///< torque the tray exerts on gripper 1 about p1 [N m]
  Vector3 f2 = Vector3::Zero();    ///< force the tray exerts on gripper 2 at p2 [N]
  Vector3 tau2 = Vector3::Zero();  ///< torque the tray exerts on gripper 2 about p2 [N m]
  Vector3 p1 = Vector3::Zero();    ///< grasp point 1 on the top surface [m]
  Vector3 p2 = Vector3::Zero();    ///< grasp point 2 on the top surface [m]
};

/// Why an update was or was not applied.
enum class ComUpdateStatus : std::uint8_t {
  kAccepted = 0,     ///< the measurement updated the estimate
  kNonFinite,        ///< a NaN or Inf in the measurement
  kInvalidTimeStep,  ///< dt is negative, NaN or Inf (nothing was changed)
  kLowNormalLoad,    ///< |f_com . n| below min_normal_force: eq. (14) is ill-conditioned
  kInnovationGate,   ///< the innovation failed the chi-square gate (outlier)
};

/// Number of ComUpdateStatus values (for per-reason counters).
inline constexpr std::size_t kComUpdateStatusCount = 5;

/// Stable lower-case name used in JSON output.
constexpr std::string_view to_string(ComUpdateStatus s) noexcept {
  switch (s) {
    case ComUpdateStatus::kAccepted:
      return "accepted";
    case ComUpdateStatus::kNonFinite:
      return "non_finite";
    case ComUpdateStatus::kInvalidTimeStep:
      return "invalid_time_step";
    case ComUpdateStatus::kLowNormalLoad:
      return "low_normal_load";
    case ComUpdateStatus::kInnovationGate:
      return "innovation_gate";
  }
  return "unknown";
}

/// The library-wide Status for a filter outcome.
constexpr Status to_status(ComUpdateStatus s) noexcept {
  switch (s) {
    case ComUpdateStatus::kAccepted:
      return Status::kOk;
    case ComUpdateStatus::kNonFinite:
    case ComUpdateStatus::kInvalidTimeStep:
      return Status::kInvalidInput;
    case ComUpdateStatus::kLowNormalLoad:
      return Status::kDegenerate;
    case ComUpdateStatus::kInnovationGate:
      return Status::kRejected;
  }
  return Status::kInternalError;
}

/// Which relation between the grasp wrenches and p_com the filter inverts (see the file comment).
enum class MeasurementModel : std::uint8_t {
  kEquilibrium = 0,  ///< z = tau1 + tau2 + p1 x f1 + p2 x f2: exact for every split (default)
  kPaper,            ///< eq. (13): z = (tau1 + tau2)/2 - S(f_com) q: exact for eq. (6)'s torques
};

/// Stable lower-case name ("equilibrium", "paper") used in YAML, JSON and on the command line.
constexpr std::string_view to_string(MeasurementModel m) noexcept {
  return m == MeasurementModel::kPaper ? "paper" : "equilibrium";
}

/// The observation of eq. (13)-(14) for one measurement.
struct ComObservation {
  /// kAccepted when z and C are valid; kNonFinite or kLowNormalLoad otherwise.
  ComUpdateStatus status = ComUpdateStatus::kNonFinite;
  /// True for kAccepted: to_status(status) == Status::kOk (core/status.hpp).
  [[nodiscard]] bool ok() const noexcept { return wrench_balancing::ok(to_status(status)); }
  Vector3 f_com = Vector3::Zero();  ///< f1 + f2 [N]
  double r1_prime = 0.0;            ///< eq. (14): f2 . n / f_com . n
  double r2_prime = 0.0;            ///< eq. (14): f1 . n / f_com . n
  Vector3 z = Vector3::Zero();      ///< the measurement of the chosen model [N m]
  Matrix32 C = Matrix32::Zero();    ///< eq. (13) C = -S(f_com), restricted to the plane: C E [N]
  double mass = 0.0;                ///< |f_com| / g [kg]
};

/// Builds the observation z = C p_com (eq. 13-14, or the equilibrium form) from a measurement.
/// n = +z of T. Loads with |f_com . n| below `min_normal_force` [N] give kLowNormalLoad (both
/// models: eq. (14) and the plane restriction need a load across the tray).
inline ComObservation make_observation(
    const ComMeasurement& m, double min_normal_force,
    MeasurementModel model = MeasurementModel::kEquilibrium) noexcept {
  ComObservation o;
  if (!m.f1.allFinite() || !m.tau1.allFinite() || !m.f2.allFinite() || !m.tau2.allFinite() ||
      !m.p1.allFinite() || !m.p2.allFinite()) {
    o.status = ComUpdateStatus::kNonFinite;
    return o;
  }
  o.f_com = m.f1 + m.f2;
  o.mass = o.f_com.norm() / kStandardGravity;
  const double f_com_n = o.f_com.z();  // f_com . n with n = e_z
  if (!(std::abs(f_com_n) >= min_normal_force)) {
    o.status = ComUpdateStatus::kLowNormalLoad;
    return o;
  }
  o.r1_prime = m.f2.z() / f_com_n;  // eq. (14)
  o.r2_prime = m.f1.z() / f_com_n;  // eq. (14)
  if (model == MeasurementModel::kPaper) {
    const Vector3 q = o.r1_prime * m.p2 + o.r2_prime * m.p1;  // r'_1 p2 + r'_2 p1
    o.z = 0.5 * (m.tau1 + m.tau2) - o.f_com.cross(q);         // eq. (13)
  } else {
    o.z = m.tau1 + m.tau2 + m.p1.cross(m.f1) + m.p2.cross(m.f2);  // = p_com x f_com
  }
  // C = -S(f_com); its first two columns are C E for p_com = (x, y, 0).
  const Vector3& f = o.f_com;
  o.C << 0.0, f.z(),  //
      -f.z(), 0.0,    //
      f.y(), -f.x();
  o.status = ComUpdateStatus::kAccepted;
  return o;
}

/// The measured balance of eq. (7)/(9) from two grasp wrenches.
///
/// The tray's equilibrium fixes f_com = f1 + f2 and z = p_com x f_com (the COM), but not how the
/// load is split between two rigid grasps (docs/conventions.md): the measured f2 - f1 carries, on
/// top of the lever rule of eq. (2), the part of the load that the grasps' rotational stiffness
/// takes as wrist torque about the in-plane axis across the grasp line. No plan can predict that
/// part (it depends on the arms' stiffness), so comparing it with a plan's prediction asks for
/// corrective moves that cannot help. kEquilibrium therefore reports the balance as the wrench
/// model defines it, at the COM the sample measures: p_hat from z = C p_hat (least squares in
/// the tray plane), then eq. (1)-(9) at (p1, p2, p_hat, f_com). Both are split-free:
///  - tau_e = r_a x f_com, the load's moment about the grasp line (eq. 5-7),
///  - f_e_lever = (r'_1 - r'_2) f_com, the lever-rule imbalance (eq. 9),
/// and f_e keeps the physical f2 - f1 (what the arms carry, for reports and load checks).
/// kPaper: eq. (7) as printed, tau_e = (tau1 + tau2)/2 (half the load's moment on a real robot)
/// and f_e_lever = f_e = f2 - f1.
struct MeasuredBalance {
  bool valid = false;                   ///< false for NaN/Inf input or a load too small
  Vector3 f_com = Vector3::Zero();      ///< f1 + f2 [N]
  Vector3 f_e = Vector3::Zero();        ///< eq. (7): f2 - f1 as measured [N]
  Vector3 f_e_lever = Vector3::Zero();  ///< eq. (9) at the measured COM (see above) [N]
  Vector3 tau_e = Vector3::Zero();      ///< r_a x f_com as measured [N m]
  Vector3 p_com = Vector3::Zero();      ///< kEquilibrium: the sample's COM, z = 0 [m]
};

/// See MeasuredBalance. Noexcept and allocation-free (real-time path).
inline MeasuredBalance measured_balance(
    const ComMeasurement& m, double min_normal_force,
    MeasurementModel model = MeasurementModel::kEquilibrium) noexcept {
  MeasuredBalance b;
  const ComObservation o = make_observation(m, min_normal_force, MeasurementModel::kEquilibrium);
  if (o.status == ComUpdateStatus::kNonFinite) return b;
  b.f_com = m.f1 + m.f2;
  b.f_e = m.f2 - m.f1;
  if (model == MeasurementModel::kPaper) {
    b.tau_e = 0.5 * (m.tau1 + m.tau2);  // eq. (7)
    b.f_e_lever = b.f_e;
    b.valid = true;
    return b;
  }
  if (o.status != ComUpdateStatus::kAccepted) return b;  // too little normal load for p_hat
  // p_hat: least squares of C E s = z (C E is 3 x 2 of rank 2 when f_com has a normal part).
  const Matrix2 normal = o.C.transpose() * o.C;
  if (!(normal.determinant() > 0.0)) return b;
  const Vector2 s = normal.inverse() * (o.C.transpose() * o.z);  // closed-form 2 x 2 inverse
  b.p_com = Vector3(s.x(), s.y(), 0.0);
  const model::WrenchModelResult w = model::evaluate(m.p1, m.p2, b.p_com, o.f_com);
  if (!w.ok() || !s.allFinite()) return b;
  b.tau_e = w.quantities.tau_e;
  b.f_e_lever = w.quantities.f_e;
  b.valid = true;
  return b;
}

/// Per what time the process noise is given.
enum class ProcessNoiseUnit : std::uint8_t {
  kPerSecond,  ///< Q is a rate [m^2/s]: each update adds Q * dt (dt from the timestamps)
  kPerUpdate,  ///< Q [m^2] is added once per update, whatever dt is
};

/// How the covariance is updated.
enum class CovarianceUpdate : std::uint8_t {
  kInformation,  ///< P+ = (P^-1 + C^T R^-1 C)^-1 (2 x 2 inverses only; the default, fastest)
  kJoseph,       ///< P+ = (I - K C) P (I - K C)^T + K R K^T (symmetric, PSD by construction)
};

/// Configuration of ComKalmanFilter. Defaults are the paper's (section IV-A): observation noise
/// 0.1 I and process noise 0.01 I, the latter read as a rate per second.
struct ComKalmanFilterOptions {
  /// R: covariance of the noise on z of eq. (13), per sample [N^2 m^2]. Paper: 0.1 I.
  Matrix3 observation_covariance = 0.1 * Matrix3::Identity();
  /// Q: in-plane process noise of the random walk p_com' = w [m^2/s or m^2]. Paper: 0.01 I.
  Matrix2 process_noise = 0.01 * Matrix2::Identity();
  ProcessNoiseUnit process_noise_unit = ProcessNoiseUnit::kPerSecond;
  /// Initial in-plane estimate (x, y) in T [m].
  Vector2 initial_estimate = Vector2::Zero();
  /// Initial in-plane covariance [m^2]; default (0.1 m)^2 I, the size of the paper's tray.
  Matrix2 initial_covariance = 0.01 * Matrix2::Identity();
  /// Updates with |f_com . n| below this [N] are skipped (eq. 14 divides by f_com . n).
  double min_normal_force = 0.5;
  /// Probability that a measurement that fits the model is rejected by the chi-square gate on
  /// the innovation (3 dof). 0 disables the gate.
  double gate_probability = 1e-6;
  CovarianceUpdate covariance_update = CovarianceUpdate::kInformation;
  /// Which relation the filter inverts: the equilibrium (exact for every split of the load
  /// between the grasps; default) or the paper's eq. (13).
  MeasurementModel measurement_model = MeasurementModel::kEquilibrium;

  /// Throws std::invalid_argument naming the bad field.
  void validate() const {
    const char* where = "ComKalmanFilterOptions";
    if (!is_positive_definite(observation_covariance)) {
      throw_invalid_argument(where, "observation_covariance",
                             observation_covariance.diagonal().transpose(),
                             "must be finite, symmetric and positive definite");
    }
    if (!is_positive_semidefinite(process_noise)) {
      throw_invalid_argument(where, "process_noise", process_noise.diagonal().transpose(),
                             "must be finite, symmetric and positive semi-definite");
    }
    if (!initial_estimate.allFinite()) {
      throw_invalid_argument(where, "initial_estimate", initial_estimate.transpose(),
                             "must be finite");
    }
    if (!is_positive_definite(initial_covariance)) {
      throw_invalid_argument(where, "initial_covariance", initial_covariance.diagonal().transpose(),
                             "must be finite, symmetric and positive definite");
    }
    if (!(min_normal_force > 0.0) || !std::isfinite(min_normal_force)) {
      throw_invalid_argument(where, "min_normal_force", min_normal_force,
                             "must be positive and finite [N]");
    }
    if (!(gate_probability >= 0.0 && gate_probability < 1.0)) {
      throw_invalid_argument(where, "gate_probability", gate_probability,
                             "must be in [0, 1) (0 disables the gate)");
    }
    if (measurement_model != MeasurementModel::kEquilibrium &&
        measurement_model != MeasurementModel::kPaper) {
      throw_invalid_argument(where, "measurement_model", static_cast<int>(measurement_model),
                             "must be kEquilibrium or kPaper");
    }
  }
};

/// What one update did.
struct ComUpdateResult {
  ComUpdateStatus status = ComUpdateStatus::kNonFinite;
  /// True for kAccepted: to_status(status) == Status::kOk (core/status.hpp).
  [[nodiscard]] bool ok() const noexcept { return wrench_balancing::ok(to_status(status)); }
  Vector3 innovation = Vector3::Zero();  ///< y = z - C s before the update [N m]
  double nis = 0.0;                      ///< y^T S^-1 y, chi-square(3) under the model
  double mass = 0.0;                     ///< |f_com| / g of this measurement [kg]
  ComObservation observation;            ///< eq. (13)-(14) for this measurement
};

/// The COM Kalman filter, eq. (12)-(14), with the state in the tray plane.
class ComKalmanFilter {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit ComKalmanFilter(const ComKalmanFilterOptions& options = {}) : options_(options) {
    options_.validate();
    R_inv_ = options_.observation_covariance.inverse();
    gate_threshold_ = options_.gate_probability > 0.0
                          ? chi_square_upper_quantile(options_.gate_probability, 3)
                          : std::numeric_limits<double>::infinity();
    reset();
  }

  /// Back to the initial estimate and covariance; clears the counters.
  void reset() noexcept {
    s_ = options_.initial_estimate;
    P_ = options_.initial_covariance;
    counts_.fill(0);
    mass_sum_ = 0.0;
    mass_count_ = 0;
  }

  /// Keeps the estimate and restarts the covariance at the initial covariance (after a detected
  /// COM change), so the filter converges to the new COM as fast as from the start. Also
  /// restarts the mass average (the load changed); the counters are kept.
  void restart_covariance() noexcept {
    P_ = options_.initial_covariance;
    mass_sum_ = 0.0;
    mass_count_ = 0;
  }

  /// Multiplies the covariance by `factor` (>= 1 to inflate); ignored when not finite or <= 0.
  void inflate_covariance(double factor) noexcept {
    if (std::isfinite(factor) && factor > 0.0) P_ *= factor;
  }

  /// eq. (12): propagates the constant-state model over `dt` [s] (adds Q dt or Q).
  void predict(double dt) noexcept {
    P_ += options_.process_noise_unit == ProcessNoiseUnit::kPerSecond ? options_.process_noise * dt
                                                                      : options_.process_noise;
  }

  /// Predicts over `dt` [s] since the previous measurement, then updates with `m` (eq. 12-14).
  /// The prediction happens whenever dt is valid, even if the measurement is then gated.
  ComUpdateResult update(const ComMeasurement& m, double dt) noexcept {
    ComUpdateResult result;
    if (!std::isfinite(dt) || dt < 0.0) {
      result.status = ComUpdateStatus::kInvalidTimeStep;
      ++counts_[static_cast<std::size_t>(result.status)];
      return result;
    }
    predict(dt);
    result.observation = make_observation(m, options_.min_normal_force, options_.measurement_model);
    result.mass = result.observation.mass;
    if (result.observation.status != ComUpdateStatus::kAccepted) {
      result.status = result.observation.status;
      ++counts_[static_cast<std::size_t>(result.status)];
      return result;
    }
    update_with(result.observation, result);
    ++counts_[static_cast<std::size_t>(result.status)];
    if (result.status == ComUpdateStatus::kAccepted) {
      mass_sum_ += result.mass;
      ++mass_count_;
    }
    return result;
  }

  /// p_com estimate on the top surface, (x, y, 0) in T [m].
  Vector3 estimate() const noexcept { return Vector3(s_.x(), s_.y(), 0.0); }
  /// In-plane estimate (x, y) in T [m].
  const Vector2& in_plane_estimate() const noexcept { return s_; }
  /// In-plane covariance of (x, y) [m^2].
  const Matrix2& covariance() const noexcept { return P_; }
  /// The covariance embedded in 3-D, E P E^T (zero along n: the estimate stays on the surface).
  Matrix3 covariance_3d() const noexcept {
    Matrix3 P3 = Matrix3::Zero();
    P3.topLeftCorner<2, 2>() = P_;
    return P3;
  }
  /// Mean |f_com| / g over the accepted updates since reset() or restart_covariance() [kg];
  /// 0 before any.
  double mass() const noexcept {
    return mass_count_ > 0 ? mass_sum_ / static_cast<double>(mass_count_) : 0.0;
  }
  /// Number of updates with the given status since reset().
  std::uint64_t count(ComUpdateStatus s) const noexcept {
    return counts_[static_cast<std::size_t>(s)];
  }
  /// Number of accepted updates since reset().
  std::uint64_t accepted() const noexcept { return count(ComUpdateStatus::kAccepted); }
  /// The chi-square(3) gate threshold on the NIS (infinity when the gate is disabled).
  double gate_threshold() const noexcept { return gate_threshold_; }
  const ComKalmanFilterOptions& options() const noexcept { return options_; }
  /// R^-1 [1/(N^2 m^2)].
  const Matrix3& observation_information() const noexcept { return R_inv_; }

 private:
  void update_with(const ComObservation& o, ComUpdateResult& result) noexcept {
    const Matrix32& C = o.C;
    result.innovation = o.z - C * s_;  // y = z - C s
    const Vector3& y = result.innovation;
    if (options_.covariance_update == CovarianceUpdate::kInformation) {
      const Matrix23 CtRinv = C.transpose() * R_inv_;
      const Matrix2 info_post = inverse2(P_) + CtRinv * C;  // P+^-1 = P^-1 + C^T R^-1 C
      const Matrix2 P_post = inverse2(info_post);
      const Vector2 b = CtRinv * y;
      // Woodbury: y^T S^-1 y = y^T R^-1 y - b^T (P^-1 + C^T R^-1 C)^-1 b.
      result.nis = y.dot(R_inv_ * y) - b.dot(P_post * b);
      if (!(result.nis <= gate_threshold_)) {
        result.status = ComUpdateStatus::kInnovationGate;
        return;
      }
      s_ += P_post * b;  // K y with K = P+ C^T R^-1
      P_ = 0.5 * (P_post + P_post.transpose());
    } else {
      const Matrix3 S = C * P_ * C.transpose() + options_.observation_covariance;
      const Matrix3 S_inv = S.inverse();  // 3x3 SPD: the closed-form inverse is exact enough
      const Vector3 S_inv_y = S_inv * y;
      result.nis = y.dot(S_inv_y);
      if (!(result.nis <= gate_threshold_)) {
        result.status = ComUpdateStatus::kInnovationGate;
        return;
      }
      const Matrix23 K = P_ * C.transpose() * S_inv;  // K = P C^T S^-1
      s_ += K * y;
      const Matrix2 A = Matrix2::Identity() - K * C;
      const Matrix2 P_post =
          A * P_ * A.transpose() + K * options_.observation_covariance * K.transpose();
      P_ = 0.5 * (P_post + P_post.transpose());
    }
    result.status = ComUpdateStatus::kAccepted;
  }

  ComKalmanFilterOptions options_;
  Matrix3 R_inv_ = Matrix3::Identity();
  double gate_threshold_ = 0.0;
  Vector2 s_ = Vector2::Zero();
  Matrix2 P_ = Matrix2::Identity();
  std::array<std::uint64_t, kComUpdateStatusCount> counts_{};
  double mass_sum_ = 0.0;
  std::uint64_t mass_count_ = 0;
};

}  // namespace wrench_balancing::estimation
