#pragma once
/// @file
/// A serial chain of revolute joints: fixed origin transforms, each joint rotating about its own
/// z axis, joint limits, a fixed tip (tool) transform. Forward kinematics of every frame and the
/// geometric Jacobian, fixed-size and allocation-free (the joint count is a template argument).

#include <array>
#include <cmath>
#include <string>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/types.hpp>

namespace wrench_balancing::motion {

/// One revolute joint: its frame J_i is X_{P J_i} = origin * Rz(q_i), P the previous joint frame.
struct RevoluteJoint {
  std::string name;  ///< e.g. "yumi_joint_1_r"
  RigidTransform origin =
      RigidTransform::Identity();                ///< previous joint frame -> this joint at q = 0
  double lower = -3.14159265358979323846;        ///< position limit [rad]
  double upper = 3.14159265358979323846;         ///< position limit [rad]
  double max_velocity = 3.14159265358979323846;  ///< [rad/s]
};

/// A serial chain of N revolute joints ending in a fixed tip frame (Pinocchio-style constant
/// description: all methods are const, thread-safe and allocation-free).
template <int N>
class KinematicChain {
 public:
  static_assert(N > 0, "a chain needs at least one joint");
  static constexpr std::size_t kSize = static_cast<std::size_t>(N);
  using JointVector = Eigen::Matrix<double, N, 1>;
  /// Geometric Jacobian in the base frame: rows [linear velocity of the tip; angular velocity].
  using Jacobian = Eigen::Matrix<double, 6, N>;
  /// Poses in the base frame: [0 .. N-1] joint frames J_1 .. J_N (after their rotation), [N] tip.
  using Frames = std::array<RigidTransform, kSize + 1>;

  KinematicChain() = default;

  /// Builds a chain; throws std::invalid_argument on a non-finite origin or bad limits.
  KinematicChain(std::array<RevoluteJoint, kSize> joints, const RigidTransform& X_LastTip);

  static constexpr int size() noexcept { return N; }
  const std::array<RevoluteJoint, kSize>& joints() const noexcept { return joints_; }
  const RigidTransform& tip_transform() const noexcept { return X_LastTip_; }
  const JointVector& lower_limits() const noexcept { return lower_; }
  const JointVector& upper_limits() const noexcept { return upper_; }
  const JointVector& max_velocities() const noexcept { return max_velocity_; }

  /// True when lower <= q <= upper (+ slack) for every joint.
  bool within_limits(const JointVector& q, double slack = 0.0) const noexcept {
    return ((q.array() >= lower_.array() - slack) && (q.array() <= upper_.array() + slack)).all();
  }

  /// q clamped into the limits.
  JointVector clamp(const JointVector& q) const noexcept {
    return q.cwiseMax(lower_).cwiseMin(upper_);
  }

  /// Poses of every joint frame and of the tip in the base frame at joint positions q [rad].
  void forward_kinematics(const JointVector& q, Frames& X_B) const noexcept;

  /// Pose of the tip frame in the base frame, X_B_Tip(q).
  RigidTransform tip_pose(const JointVector& q) const noexcept {
    Frames X_B;
    forward_kinematics(q, X_B);
    return X_B[static_cast<std::size_t>(N)];
  }

  /// Geometric Jacobian of the tip from frames computed by forward_kinematics():
  /// column i = [z_i x (p_tip - p_i); z_i], all in the base frame.
  static void jacobian(const Frames& X_B, Jacobian& J) noexcept;

  /// Tip pose and geometric Jacobian at q in one pass.
  void pose_and_jacobian(const JointVector& q, RigidTransform& X_B_Tip,
                         Jacobian& J) const noexcept {
    Frames X_B;
    forward_kinematics(q, X_B);
    jacobian(X_B, J);
    X_B_Tip = X_B[static_cast<std::size_t>(N)];
  }

 private:
  std::array<RevoluteJoint, kSize> joints_{};
  RigidTransform X_LastTip_ = RigidTransform::Identity();
  std::array<Matrix3, kSize> R_origin_{};
  std::array<Vector3, kSize> p_origin_{};
  JointVector lower_ = JointVector::Zero();
  JointVector upper_ = JointVector::Zero();
  JointVector max_velocity_ = JointVector::Zero();
};

template <int N>
KinematicChain<N>::KinematicChain(std::array<RevoluteJoint, kSize> joints,
                                  const RigidTransform& X_LastTip)
    : joints_(std::move(joints)), X_LastTip_(X_LastTip) {
  for (int i = 0; i < N; ++i) {
    const RevoluteJoint& j = joints_[static_cast<std::size_t>(i)];
    const std::string field = "joints[" + std::to_string(i) + "] (" + j.name + ")";
    if (!j.origin.matrix().allFinite()) {
      throw_invalid_argument("KinematicChain", field + ".origin", "non-finite", "must be finite");
    }
    if (!(j.lower < j.upper) || !std::isfinite(j.lower) || !std::isfinite(j.upper)) {
      throw_invalid_argument("KinematicChain", field + ".lower", j.lower,
                             "limits must be finite with lower < upper");
    }
    if (!(j.max_velocity > 0.0) || !std::isfinite(j.max_velocity)) {
      throw_invalid_argument("KinematicChain", field + ".max_velocity", j.max_velocity,
                             "must be positive and finite");
    }
    R_origin_[static_cast<std::size_t>(i)] = j.origin.linear();
    p_origin_[static_cast<std::size_t>(i)] = j.origin.translation();
    lower_[i] = j.lower;
    upper_[i] = j.upper;
    max_velocity_[i] = j.max_velocity;
  }
  if (!X_LastTip.matrix().allFinite()) {
    throw_invalid_argument("KinematicChain", "X_LastTip", "non-finite", "must be finite");
  }
}

template <int N>
void KinematicChain<N>::forward_kinematics(const JointVector& q, Frames& X_B) const noexcept {
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    p += R * p_origin_[k];
    // R_{B J_i} = R_{B J_{i-1}} * R_origin * Rz(q_i); Rz only mixes the first two columns.
    const Matrix3 Ro = R * R_origin_[k];
    const double c = std::cos(q[i]);
    const double s = std::sin(q[i]);
    R.col(0) = c * Ro.col(0) + s * Ro.col(1);
    R.col(1) = c * Ro.col(1) - s * Ro.col(0);
    R.col(2) = Ro.col(2);
    X_B[k].linear() = R;
    X_B[k].translation() = p;
    X_B[k].makeAffine();
  }
  X_B[static_cast<std::size_t>(N)] = X_B[static_cast<std::size_t>(N - 1)] * X_LastTip_;
}

template <int N>
void KinematicChain<N>::jacobian(const Frames& X_B, Jacobian& J) noexcept {
  const Vector3 p_tip = X_B[static_cast<std::size_t>(N)].translation();
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vector3 z = X_B[k].linear().col(2);
    J.template block<3, 1>(0, i) = z.cross(p_tip - X_B[k].translation());
    J.template block<3, 1>(3, i) = z;
  }
}

// The YuMi's 7-joint chain is compiled once, in src/motion/kinematic_chain.cpp.
extern template class KinematicChain<7>;

/// Orientation error of R_current w.r.t. R_target as a rotation vector in the base frame:
/// exp([w]) R_current = R_target ([rad]).
Vector3 rotation_error(const Matrix3& R_target, const Matrix3& R_current) noexcept;

/// 6-D pose error [p_target - p; rotation_error] (m, rad) in the base frame.
Vector6 pose_error(const RigidTransform& X_target, const RigidTransform& X_current) noexcept;

}  // namespace wrench_balancing::motion
