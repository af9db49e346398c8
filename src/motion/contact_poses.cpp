#include <wrench_balancing/motion/contact_poses.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include <wrench_balancing/core/assert.hpp>

namespace wrench_balancing::motion {

RigidTransform grasp_pose_in_tray(const planning::ContactWaypoint& w, double thickness,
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

void ContactInterpolation::validate() const {
  if (!(max_step > 0.0) || !std::isfinite(max_step)) {
    throw_invalid_argument("ContactInterpolation", "max_step", max_step,
                           "must be positive and finite");
  }
  if (!(max_angle_step > 0.0) || !std::isfinite(max_angle_step)) {
    throw_invalid_argument("ContactInterpolation", "max_angle_step", max_angle_step,
                           "must be positive and finite");
  }
}

planning::ContactPath interpolate_contact_path(const planning::ContactPath& path,
                                               const ContactInterpolation& resolution) {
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

std::vector<RigidTransform> gripper_poses(const planning::ContactPath& path,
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
