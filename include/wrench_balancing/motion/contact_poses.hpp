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

#include <vector>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/planning/contact_path.hpp>

namespace wrench_balancing::motion {

/// Which way up the gripper pinches: closing axis x_G = +n (kUp) or -n (kDown).
enum class GraspFlip { kUp, kDown };

/// Pose X_TG of the grasp frame G (TCP) in the tray frame T for one contact waypoint.
/// @param thickness tray plate thickness [m]
RigidTransform grasp_pose_in_tray(const planning::ContactWaypoint& w, double thickness,
                                  GraspFlip flip) noexcept;

/// Resolution of the interpolated contact path.
struct ContactInterpolation {
  double max_step = 0.005;       ///< largest contact displacement per step [m]
  double max_angle_step = 0.05;  ///< largest approach-angle change per step [rad]
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// Densifies a contact path: each leg is a straight slide of p_T with theta along the shortest
/// arc, split into equal steps no longer than the resolution. Keeps every original waypoint.
/// Throws std::invalid_argument for an empty path or a non-finite waypoint.
planning::ContactPath interpolate_contact_path(const planning::ContactPath& path,
                                               const ContactInterpolation& resolution = {});

/// Length a finger pad rubs along the tray between two contacts [m]: the contact's displacement
/// plus the arc a pad edge travels when the approach angle turns (pad_radius * |dtheta|).
inline double sliding_length(const planning::ContactWaypoint& a, const planning::ContactWaypoint& b,
                             double pad_radius) noexcept {
  return (b.p_T - a.p_T).norm() + pad_radius * angular_distance(b.theta, a.theta);
}

/// Gripper (TCP) poses X_BG = X_BT * X_TG in the robot base for every waypoint.
/// Throws std::invalid_argument for a non-positive or non-finite thickness.
std::vector<RigidTransform> gripper_poses(const planning::ContactPath& path,
                                          const RigidTransform& X_BT, double thickness,
                                          GraspFlip flip);

}  // namespace wrench_balancing::motion
