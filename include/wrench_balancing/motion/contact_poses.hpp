#pragma once
/// @file
/// From a contact path on the tray (planning::ContactPath) to gripper (TCP) poses in the robot
/// base: interpolation to a configurable resolution and the grasp frame G of each contact.
///
/// Grasp frame (docs/conventions.md, model/gripper.hpp): for a contact waypoint {p_T, theta},
/// z_G = (cos theta, sin theta, 0) in T (palm -> fingertips, into the tray); the closing axis
/// x_G = +n or -n (the symmetric parallel gripper can pinch either way up: GraspFlip);
/// y_G = z_G x x_G. The TCP sits between the pads on the tray's mid-plane,
/// p_TG = (x, y, -thickness / 2).

#include <algorithm>
#include <cmath>
#include <vector>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/planning/contact_path.hpp>

namespace wrench_balancing::motion {

/// Which way up the gripper pinches: closing axis x_G = +n (kUp) or -n (kDown).
enum class GraspFlip { kUp, kDown };

/// Pose X_TG of the grasp frame G (TCP) in the tray frame T for one contact waypoint.
/// @param thickness tray plate thickness [m]
inline RigidTransform grasp_pose_in_tray(const planning::ContactWaypoint& w, double thickness,
                                         GraspFlip flip) noexcept {
  const Vector3 z_G(std::cos(w.theta), std::sin(w.theta), 0.0);
  const Vector3 x_G = flip == GraspFlip::kUp ? Vector3::UnitZ() : Vector3(-Vector3::UnitZ());
  RigidTransform X_TG = RigidTransform::Identity();
  X_TG.linear().col(0) = x_G;
  X_TG.linear().col(1) = z_G.cross(x_G);
  X_TG.linear().col(2) = z_G;
  X_TG.translation() = Vector3(w.p_T.x(), w.p_T.y(), -0.5 * thickness);
  return X_TG;
}

/// Resolution of the interpolated contact path.
struct ContactInterpolation {
  double max_step = 0.005;       ///< largest contact displacement per step [m]
  double max_angle_step = 0.05;  ///< largest approach-angle change per step [rad]
  void validate() const {
    if (!(max_step > 0.0) || !std::isfinite(max_step)) {
      throw_invalid_argument("ContactInterpolation", "max_step", max_step,
                             "must be positive and finite");
    }
    if (!(max_angle_step > 0.0) || !std::isfinite(max_angle_step)) {
      throw_invalid_argument("ContactInterpolation", "max_angle_step", max_angle_step,
                             "must be positive and finite");
    }
  }
};

/// Densifies a contact path: each leg is a straight slide of p_T with theta along the shortest
/// arc, split into equal steps no longer than the resolution. Keeps every original waypoint.
/// Throws std::invalid_argument for an empty path or a non-finite waypoint.
inline planning::ContactPath interpolate_contact_path(const planning::ContactPath& path,
                                                      const ContactInterpolation& resolution = {}) {
  resolution.validate();
  if (path.empty())
    throw_invalid_argument("interpolate_contact_path", "path", "empty", "is required");
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!path[i].p_T.allFinite() || !std::isfinite(path[i].theta)) {
      throw_invalid_argument("interpolate_contact_path", "path[" + std::to_string(i) + "]",
                             "non-finite", "must be finite");
    }
  }
  planning::ContactPath out;
  out.push_back(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const planning::ContactWaypoint& a = path[i - 1];
    const planning::ContactWaypoint& b = path[i];
    const double d = (b.p_T - a.p_T).norm();
    const double dtheta = angle_difference(b.theta, a.theta);
    const double n_d = std::ceil(d / resolution.max_step - 1e-9);
    const double n_a = std::ceil(std::abs(dtheta) / resolution.max_angle_step - 1e-9);
    const int n = std::max(1, static_cast<int>(std::max(n_d, n_a)));
    for (int k = 1; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      planning::ContactWaypoint w;
      w.p_T = a.p_T + s * (b.p_T - a.p_T);
      w.theta = k == n ? b.theta : wrap_angle(a.theta + s * dtheta);
      out.push_back(w);
    }
  }
  return out;
}

/// Length a finger pad rubs along the tray between two contacts [m]: the contact's displacement
/// plus the arc a pad edge travels when the approach angle turns (pad_radius * |dtheta|).
inline double sliding_length(const planning::ContactWaypoint& a, const planning::ContactWaypoint& b,
                             double pad_radius) noexcept {
  return (b.p_T - a.p_T).norm() + pad_radius * angular_distance(b.theta, a.theta);
}

/// Gripper (TCP) poses X_BG = X_BT * X_TG in the robot base for every waypoint.
inline std::vector<RigidTransform> gripper_poses(const planning::ContactPath& path,
                                                 const RigidTransform& X_BT, double thickness,
                                                 GraspFlip flip) {
  if (!(thickness > 0.0) || !std::isfinite(thickness)) {
    throw_invalid_argument("gripper_poses", "thickness", thickness, "must be positive and finite");
  }
  std::vector<RigidTransform> poses;
  poses.reserve(path.size());
  for (const auto& w : path) poses.push_back(X_BT * grasp_pose_in_tray(w, thickness, flip));
  return poses;
}

}  // namespace wrench_balancing::motion
