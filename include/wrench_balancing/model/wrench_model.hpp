#pragma once
/// @file
/// The paper's wrench model, eq. (1)-(9): how the load f_com applied at p_com is shared between
/// two rigid grasps at p1 and p2 of a tray. Every quantity is expressed in the tray frame T, SI
/// units. Sign convention (docs/conventions.md): f_com is the force the load exerts on the tray
/// (its weight, pointing down for a level tray); f_i and tau_i are the force and torque the tray
/// exerts on gripper i at p_i, i.e. what arm i carries. Header-only, no allocation.

#include <cmath>

#include <wrench_balancing/core/math.hpp>
#include <wrench_balancing/core/status.hpp>
#include <wrench_balancing/core/types.hpp>

namespace wrench_balancing::model {

/// Tolerances of the wrench model.
struct WrenchModelOptions {
  /// Grasps closer than this [m] make p_r degenerate: eq. (3) divides by ||p_r||^2.
  double min_grasp_distance = 1e-6;
};

/// Every quantity of eq. (1)-(9) for one configuration (p1, p2, p_com, f_com).
struct WrenchModelQuantities {
  Vector3 r1 = Vector3::Zero();        ///< eq. (1): r1 = p_com - p1 [m]
  Vector3 r2 = Vector3::Zero();        ///< eq. (1): r2 = p2 - p_com [m]
  Vector3 p_r = Vector3::Zero();       ///< p_r = p2 - p1 [m]
  double r1_prime = 0.0;               ///< eq. (3): r'_1 = r1 . p_r / ||p_r||^2 [-]
  double r2_prime = 0.0;               ///< eq. (3): r'_2 = r2 . p_r / ||p_r||^2 [-]
  Vector3 f1 = Vector3::Zero();        ///< eq. (2): f1 = (1 - r'_1) f_com [N]
  Vector3 f2 = Vector3::Zero();        ///< eq. (2): f2 = (1 - r'_2) f_com [N]
  Vector3 tau1_eq4 = Vector3::Zero();  ///< eq. (4): tau1 = r1 x f_com - p_r x f2 [N m]
  Vector3 tau2_eq4 = Vector3::Zero();  ///< eq. (4): tau2 = -r2 x f_com + p_r x f1 [N m]
  Vector3 r_a = Vector3::Zero();       ///< eq. (5): r_a = p_com - (r'_1 p2 + r'_2 p1) [m]
  Vector3 tau1 = Vector3::Zero();      ///< eq. (6): tau1 = r_a x f_com [N m]
  Vector3 tau2 = Vector3::Zero();      ///< eq. (6): tau2 = r_a x f_com [N m]
  Vector3 f_e = Vector3::Zero();       ///< eq. (7)/(9): f_e = f2 - f1 = (r'_1 - r'_2) f_com [N]
  Vector3 tau_e = Vector3::Zero();     ///< eq. (7)/(9): tau_e = (tau1 + tau2)/2 = r_a x f_com
};

/// Result of evaluate(): `quantities` is meaningful only when status == Status::kOk.
struct WrenchModelResult {
  /// kOk; kInvalidInput (a NaN or Inf input); kDegenerate (||p_r|| < min_grasp_distance).
  Status status = Status::kInvalidInput;
  /// True when status is kOk: the data is valid (core/status.hpp).
  [[nodiscard]] bool ok() const noexcept { return wrench_balancing::ok(status); }
  WrenchModelQuantities quantities;
};

/// Evaluates eq. (1)-(9).
/// @param p1, p2  grasp points in the tray frame [m]
/// @param p_com   the load's centre of mass projected on the tray surface [m]
/// @param f_com   the force the load exerts at p_com, in the tray frame [N]
inline WrenchModelResult evaluate(const Vector3& p1, const Vector3& p2, const Vector3& p_com,
                                  const Vector3& f_com,
                                  const WrenchModelOptions& options = {}) noexcept {
  WrenchModelResult result;
  if (!p1.allFinite() || !p2.allFinite() || !p_com.allFinite() || !f_com.allFinite() ||
      !std::isfinite(options.min_grasp_distance)) {
    result.status = Status::kInvalidInput;
    return result;
  }
  WrenchModelQuantities& q = result.quantities;
  q.p_r = p2 - p1;
  const double p_r_squared = q.p_r.squaredNorm();
  if (!(p_r_squared >= options.min_grasp_distance * options.min_grasp_distance) ||
      p_r_squared == 0.0) {
    result.status = Status::kDegenerate;
    return result;
  }
  q.r1 = p_com - p1;                                    // eq. (1)
  q.r2 = p2 - p_com;                                    // eq. (1)
  q.r1_prime = q.r1.dot(q.p_r) / p_r_squared;           // eq. (3)
  q.r2_prime = q.r2.dot(q.p_r) / p_r_squared;           // eq. (3)
  q.f1 = (1.0 - q.r1_prime) * f_com;                    // eq. (2)
  q.f2 = (1.0 - q.r2_prime) * f_com;                    // eq. (2)
  q.tau1_eq4 = q.r1.cross(f_com) - q.p_r.cross(q.f2);   // eq. (4)
  q.tau2_eq4 = -q.r2.cross(f_com) + q.p_r.cross(q.f1);  // eq. (4)
  q.r_a = p_com - (q.r1_prime * p2 + q.r2_prime * p1);  // eq. (5)
  q.tau1 = q.r_a.cross(f_com);                          // eq. (6)
  q.tau2 = q.tau1;                                      // eq. (6)
  q.f_e = (q.r1_prime - q.r2_prime) * f_com;            // eq. (9)
  q.tau_e = 0.5 * (q.tau1 + q.tau2);                    // eq. (7)
  result.status = Status::kOk;
  return result;
}

/// Tolerances of Definition 1 (balanced wrenches).
struct BalanceTolerance {
  double force = 1e-6;   ///< ||f_e|| at or below this counts as zero [N]
  double torque = 1e-6;  ///< ||tau_e|| at or below this counts as zero [N m]
};

/// Definition 1: the wrenches are balanced when f_e = 0 and tau_e = 0 (eq. 7), within tolerance.
inline bool is_balanced(const WrenchModelQuantities& q,
                        const BalanceTolerance& tolerance = {}) noexcept {
  return q.f_e.norm() <= tolerance.force && q.tau_e.norm() <= tolerance.torque;
}

/// Definition 1 for a configuration; false when the model is undefined there (degenerate/NaN).
inline bool is_balanced(const Vector3& p1, const Vector3& p2, const Vector3& p_com,
                        const Vector3& f_com, const BalanceTolerance& tolerance = {},
                        const WrenchModelOptions& options = {}) noexcept {
  const WrenchModelResult r = evaluate(p1, p2, p_com, f_com, options);
  return r.ok() && is_balanced(r.quantities, tolerance);
}

}  // namespace wrench_balancing::model
