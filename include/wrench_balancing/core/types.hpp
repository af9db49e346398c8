#pragma once
/// @file
/// Fixed-size Eigen aliases and frame/pose conventions used across the library.
///
/// Frames follow Drake's monogram notation (see docs/conventions.md):
///   p_TG1  position of grasp point G1 measured from the tray origin T, expressed in T;
///   R_BT   orientation of frame T in frame B;
///   X_BT   pose (rigid transform) of frame T in frame B, so p_BG = X_BT * p_TG.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wrench_balancing {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix2 = Eigen::Matrix2d;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Quaternion = Eigen::Quaterniond;
using RotationMatrix = Eigen::Matrix3d;
/// A rigid transform X_AB (pose of frame B in frame A): rotation R_AB and translation p_AB.
using RigidTransform = Eigen::Isometry3d;

/// Most joints an arm of the library may have. Every common research and industrial arm fits
/// (UR and other 6-joint arms, Franka, Kinova Gen3, KUKA iiwa and YuMi arms with 7).
inline constexpr int kMaxArmJoints = 7;
/// Joint positions [rad] (or velocities, accelerations) of one arm in chain order. The size is
/// the arm's joint count, known at run time (a property of its chain); the storage is inline
/// (capacity kMaxArmJoints), so copying, resizing and arithmetic never allocate. A
/// default-constructed vector is empty: size it from the chain (e.g. `JointVector::Zero(n)`).
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxArmJoints, 1>;

/// Standard gravity [m/s^2].
inline constexpr double kStandardGravity = 9.80665;

}  // namespace wrench_balancing
