#include <wrench_balancing/motion/kinematic_chain.hpp>

namespace wrench_balancing::motion {

template class KinematicChain<7>;

Vector3 rotation_error(const Matrix3& R_target, const Matrix3& R_current) noexcept {
  const Eigen::AngleAxisd aa(R_target * R_current.transpose());
  return aa.angle() * aa.axis();
}

Vector6 pose_error(const RigidTransform& X_target, const RigidTransform& X_current) noexcept {
  Vector6 e;
  e.head<3>() = X_target.translation() - X_current.translation();
  e.tail<3>() = rotation_error(X_target.linear(), X_current.linear());
  return e;
}

}  // namespace wrench_balancing::motion
