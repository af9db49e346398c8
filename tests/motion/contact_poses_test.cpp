// Contact waypoints -> grasp frames and the interpolated contact path.
#include <gtest/gtest.h>

#include <wrench_balancing/motion/contact_poses.hpp>

namespace {

using namespace wrench_balancing;
using namespace wrench_balancing::motion;
using planning::ContactWaypoint;

TEST(GraspPose, FrameFollowsTheConventions) {
  const ContactWaypoint w{Vector2(-0.14, 0.03), 0.3};
  for (GraspFlip f : {GraspFlip::kUp, GraspFlip::kDown}) {
    const RigidTransform X = grasp_pose_in_tray(w, 0.002, f);
    const Matrix3 R = X.linear();
    EXPECT_LT((R.transpose() * R - Matrix3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    EXPECT_LT((R.col(2) - Vector3(std::cos(0.3), std::sin(0.3), 0)).norm(), 1e-14);  // approach
    EXPECT_NEAR(std::abs(R.col(0).z()), 1.0, 1e-14);  // closing axis along the normal
    EXPECT_NEAR(R.col(0).z(), f == GraspFlip::kUp ? 1.0 : -1.0, 1e-14);
    EXPECT_LT((X.translation() - Vector3(-0.14, 0.03, -0.001)).norm(), 1e-15);  // mid-plane
  }
}

TEST(GraspPose, GripperPosesComposeWithTheTrayPose) {
  RigidTransform X_BT = RigidTransform::Identity();
  X_BT.linear() = Eigen::AngleAxisd(0.5, Vector3::UnitZ()).toRotationMatrix();
  X_BT.translation() = Vector3(0.4, 0.1, 0.2);
  const planning::ContactPath path{{Vector2(0.1, 0.0), kPi}, {Vector2(0.1, 0.05), kPi}};
  const auto poses = gripper_poses(path, X_BT, 0.004, GraspFlip::kDown);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_LT((poses[1].translation() - X_BT * Vector3(0.1, 0.05, -0.002)).norm(), 1e-14);
  EXPECT_THROW(gripper_poses(path, X_BT, 0.0, GraspFlip::kUp), std::invalid_argument);
}

TEST(InterpolateContactPath, StepsAreWithinTheResolutionAndKeepTheWaypoints) {
  const planning::ContactPath path{
      {Vector2(0, 0), 3.0}, {Vector2(0.021, 0), -3.0}, {Vector2(0.021, 0), -2.5}};
  ContactInterpolation res;
  res.max_step = 0.005;
  res.max_angle_step = 0.05;
  const auto out = interpolate_contact_path(path, res);
  // Leg 1: 21 mm -> 5 steps; the angle crosses pi by the short way (0.283 rad) -> 6 steps.
  // Leg 2: 0.5 rad -> 10 steps.
  ASSERT_EQ(out.size(), 1u + 6u + 10u);
  EXPECT_EQ(out[6].p_T, path[1].p_T);
  EXPECT_EQ(out[6].theta, path[1].theta);
  for (std::size_t i = 1; i < out.size(); ++i) {
    EXPECT_LE((out[i].p_T - out[i - 1].p_T).norm(), 0.005 + 1e-12);
    EXPECT_LE(angular_distance(out[i].theta, out[i - 1].theta), 0.05 + 1e-12);
  }
  for (std::size_t i = 1; i < 6; ++i) {  // the short arc through +-pi, never through 0
    EXPECT_GT(std::abs(out[i].theta), 2.8);
  }
}

TEST(InterpolateContactPath, RejectsEmptyAndNonFinite) {
  try {
    interpolate_contact_path({});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "interpolate_contact_path: path = empty: is required");
  }
  const planning::ContactPath bad{{Vector2(0, 0), 0.0}, {Vector2(0, 0), std::nan("")}};
  EXPECT_THROW(interpolate_contact_path(bad), std::invalid_argument);
  ContactInterpolation r;
  r.max_step = 0.0;
  EXPECT_THROW(interpolate_contact_path({{Vector2(0, 0), 0.0}}, r), std::invalid_argument);
}

TEST(SlidingLength, AddsThePadArcOfATurn) {
  const ContactWaypoint a{Vector2(0, 0), 0.0};
  const ContactWaypoint b{Vector2(0.03, 0.04), 0.5};
  EXPECT_NEAR(sliding_length(a, b, 0.01), 0.05 + 0.005, 1e-15);
}

}  // namespace
