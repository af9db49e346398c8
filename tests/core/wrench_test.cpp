#include <wrench_balancing/core/wrench.hpp>

#include <gtest/gtest.h>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/math.hpp>
#include <wrench_balancing/core/status.hpp>

namespace wrench_balancing {
namespace {

TEST(Wrench, VectorIsForceThenTorque) {
  const Wrench w(Vector3(1, 2, 3), Vector3(4, 5, 6));
  Vector6 expected;
  expected << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(w.vector(), expected);
  const Wrench back = Wrench::from_vector(expected);
  EXPECT_EQ(back.force(), w.force());
  EXPECT_EQ(back.torque(), w.torque());
}

TEST(Wrench, ShiftMovesTorqueByLeverArm) {
  // A 10 N downward force applied at the origin; about the point Q = (1, 0, 0) it produces the
  // torque (p_P - p_Q) x f = (-1, 0, 0) x (0, 0, -10) = (0, -10, 0).
  const Wrench at_origin(Vector3(0, 0, -10), Vector3::Zero());
  const Wrench at_q = at_origin.shifted(Vector3(1, 0, 0));
  EXPECT_TRUE(at_q.force().isApprox(Vector3(0, 0, -10)));
  EXPECT_TRUE(at_q.torque().isApprox(Vector3(0, -10, 0)));
  // Shifting back returns the original wrench.
  EXPECT_TRUE(at_q.shifted(Vector3(-1, 0, 0)).torque().isZero(1e-15));
}

TEST(Wrench, RotationAppliesToBothParts) {
  const Wrench w(Vector3(1, 0, 0), Vector3(0, 1, 0));
  const RotationMatrix R = Eigen::AngleAxisd(kPi / 2, Vector3::UnitZ()).toRotationMatrix();
  const Wrench r = w.rotated(R);
  EXPECT_TRUE(r.force().isApprox(Vector3(0, 1, 0)));
  EXPECT_TRUE(r.torque().isApprox(Vector3(-1, 0, 0)));
}

TEST(Wrench, FinitenessAndArithmetic) {
  Wrench w(Vector3(1, 1, 1), Vector3(2, 2, 2));
  EXPECT_TRUE(w.all_finite());
  const Wrench sum = w + w - 0.5 * w;
  EXPECT_TRUE(sum.force().isApprox(Vector3(1.5, 1.5, 1.5)));
  w.torque().y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(w.all_finite());
}

TEST(Math, SkewRealisesCrossProduct) {
  const Vector3 a(0.3, -1.2, 2.0);
  const Vector3 b(-0.7, 0.4, 1.1);
  EXPECT_TRUE((skew(a) * b).isApprox(a.cross(b)));
  EXPECT_TRUE((skew(a) + skew(a).transpose()).isZero());
}

TEST(Angles, WrapAndDistanceAreCircular) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle_positive(-kPi / 2), 3 * kPi / 2, 1e-15);
  EXPECT_NEAR(angular_distance(deg_to_rad(350), deg_to_rad(10)), deg_to_rad(20), 1e-12);
  EXPECT_NEAR(angle_difference(deg_to_rad(10), deg_to_rad(350)), deg_to_rad(20), 1e-12);
  EXPECT_NEAR(rad_to_deg(deg_to_rad(123.0)), 123.0, 1e-12);
}

TEST(Status, EveryValueHasAStableName) {
  EXPECT_EQ(to_string(Status::kOk), "ok");
  EXPECT_EQ(to_string(Status::kDegenerate), "degenerate");
  EXPECT_EQ(to_string(Status::kNoPath), "no_path");
  EXPECT_EQ(to_string(Status::kInternalError), "internal_error");
}

TEST(Assert, InvalidArgumentMessageNamesFieldAndValue) {
  try {
    throw_invalid_argument("TrayModel", "thickness", -0.002, "must be positive");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "TrayModel: thickness = -0.002: must be positive");
  }
}

}  // namespace
}  // namespace wrench_balancing
