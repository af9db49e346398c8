#include <wrench_balancing/model/wrench_model.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace wrench_balancing::model {
namespace {

Vector3 random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vector3(u(rng), u(rng), u(rng));
}

// Random instances in the tray's size range, grasps at least 5 cm apart.
struct Instance {
  Vector3 p1, p2, p_com, f_com;
};
Instance random_instance(std::mt19937& rng) {
  Instance in;
  do {
    in.p1 = random_vector(rng, 0.2);
    in.p2 = random_vector(rng, 0.2);
  } while ((in.p2 - in.p1).norm() < 0.05);
  in.p_com = random_vector(rng, 0.2);
  in.f_com = random_vector(rng, 5.0);
  return in;
}

TEST(WrenchModel, ForcesSumToLoadAndProjectionsSumToOne) {
  std::mt19937 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const Instance in = random_instance(rng);
    const WrenchModelResult r = evaluate(in.p1, in.p2, in.p_com, in.f_com);
    ASSERT_EQ(r.status, Status::kOk);
    const WrenchModelQuantities& q = r.quantities;
    EXPECT_TRUE((q.f1 + q.f2).isApprox(in.f_com, 1e-12));  // f_com = f1 + f2
    EXPECT_NEAR(q.r1_prime + q.r2_prime, 1.0, 1e-12);      // r'_1 + r'_2 = 1
  }
}

TEST(WrenchModel, TorquesByEquation4EqualEquation6) {
  std::mt19937 rng(11);
  for (int i = 0; i < 1000; ++i) {
    const Instance in = random_instance(rng);
    const WrenchModelQuantities q = evaluate(in.p1, in.p2, in.p_com, in.f_com).quantities;
    const double scale = 1.0 + q.tau1.norm();
    EXPECT_LT((q.tau1_eq4 - q.tau1).norm(), 1e-12 * scale);
    EXPECT_LT((q.tau2_eq4 - q.tau2).norm(), 1e-12 * scale);
  }
}

TEST(WrenchModel, BalanceErrorsByEquation7EqualEquation9) {
  std::mt19937 rng(13);
  for (int i = 0; i < 1000; ++i) {
    const Instance in = random_instance(rng);
    const WrenchModelQuantities q = evaluate(in.p1, in.p2, in.p_com, in.f_com).quantities;
    const double scale = 1.0 + in.f_com.norm();
    EXPECT_LT(((q.f2 - q.f1) - q.f_e).norm(), 1e-12 * scale);                    // (7) vs (9)
    EXPECT_LT((0.5 * (q.tau1_eq4 + q.tau2_eq4) - q.r_a.cross(in.f_com)).norm(),  // (7) vs (9)
              1e-12 * scale);
  }
}

TEST(WrenchModel, ComAtMidpointIsBalanced) {
  const Vector3 p1(-0.1, 0.05, 0), p2(0.1, -0.05, 0);
  const Vector3 f_com(0, 0, -3.0);
  const WrenchModelResult r = evaluate(p1, p2, 0.5 * (p1 + p2), f_com);
  ASSERT_EQ(r.status, Status::kOk);
  EXPECT_NEAR(r.quantities.r1_prime, 0.5, 1e-15);
  EXPECT_TRUE(r.quantities.f1.isApprox(Vector3(0, 0, -1.5)));
  EXPECT_TRUE(r.quantities.f_e.isZero(1e-15));
  EXPECT_TRUE(r.quantities.tau_e.isZero(1e-15));
  EXPECT_TRUE(is_balanced(r.quantities));
}

TEST(WrenchModel, ComAtGraspPointLoadsOnlyThatArm) {
  const Vector3 p1(-0.15, 0, 0), p2(0.15, 0, 0);
  const Vector3 f_com(0, 0, -2.0);
  const WrenchModelQuantities q = evaluate(p1, p2, p1, f_com).quantities;
  EXPECT_NEAR(q.r1_prime, 0.0, 1e-15);
  EXPECT_NEAR(q.r2_prime, 1.0, 1e-15);
  EXPECT_TRUE(q.f1.isApprox(f_com));
  EXPECT_TRUE(q.f2.isZero());
  EXPECT_TRUE(q.f_e.isApprox(-f_com));  // f_e = f2 - f1
  EXPECT_TRUE(q.tau_e.isZero());
  EXPECT_FALSE(is_balanced(q));
}

TEST(WrenchModel, ComOffTheGraspLineGivesTorqueAboutTheLine) {
  // Grasps along x, COM 4 cm off the line along y, weight 2 N down: r_a = (0, 0.04, 0) and
  // tau = r_a x f_com = (0.04 * -2, 0, 0) = (-0.08, 0, 0) N m, a roll about the grasp line.
  const Vector3 p1(-0.15, 0, 0), p2(0.15, 0, 0), p_com(0.0, 0.04, 0);
  const Vector3 f_com(0, 0, -2.0);
  const WrenchModelQuantities q = evaluate(p1, p2, p_com, f_com).quantities;
  EXPECT_TRUE(q.r_a.isApprox(Vector3(0, 0.04, 0)));
  EXPECT_TRUE(q.tau1.isApprox(Vector3(-0.08, 0, 0)));
  EXPECT_TRUE(q.tau_e.isApprox(Vector3(-0.08, 0, 0)));
  EXPECT_TRUE(q.f_e.isZero(1e-15));
  EXPECT_FALSE(is_balanced(q));
  EXPECT_TRUE(is_balanced(q, BalanceTolerance{1e-9, 0.1}));
}

TEST(WrenchModel, CoincidentGraspsAreDegenerate) {
  const Vector3 p(0.1, 0.1, 0);
  const WrenchModelResult r =
      evaluate(p, p + Vector3(1e-8, 0, 0), Vector3::Zero(), Vector3(0, 0, -1));
  EXPECT_EQ(r.status, Status::kDegenerate);
  EXPECT_EQ(evaluate(p, p, Vector3::Zero(), Vector3(0, 0, -1)).status, Status::kDegenerate);
  EXPECT_FALSE(is_balanced(p, p, p, Vector3(0, 0, -1)));
  // The tolerance is configurable.
  WrenchModelOptions options;
  options.min_grasp_distance = 0.01;
  EXPECT_EQ(evaluate(p, p + Vector3(0.005, 0, 0), p, Vector3(0, 0, -1), options).status,
            Status::kDegenerate);
}

TEST(WrenchModel, NonFiniteInputIsRejectedWithoutNaNOutput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Vector3 p1(-0.1, 0, 0), p2(0.1, 0, 0), c(0, 0, 0), f(0, 0, -1);
  EXPECT_EQ(evaluate(Vector3(nan, 0, 0), p2, c, f).status, Status::kInvalidInput);
  EXPECT_EQ(evaluate(p1, Vector3(0, inf, 0), c, f).status, Status::kInvalidInput);
  EXPECT_EQ(evaluate(p1, p2, Vector3(0, 0, nan), f).status, Status::kInvalidInput);
  const WrenchModelResult r = evaluate(p1, p2, c, Vector3(0, 0, -inf));
  EXPECT_EQ(r.status, Status::kInvalidInput);
  EXPECT_TRUE(r.quantities.f1.allFinite());
  EXPECT_TRUE(r.quantities.tau_e.allFinite());
}

}  // namespace
}  // namespace wrench_balancing::model
