// The cost of Problem 1 (eq. 10), the wrench form (eq. 8) and the distance cost (eq. 11):
// identities with the wrench model and analytic gradients against central finite differences.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <wrench_balancing/model/wrench_model.hpp>
#include <wrench_balancing/optimization/balancing_cost.hpp>

namespace wrench_balancing::optimization {
namespace {

Vector2 random_point(std::mt19937& rng, double half_x = 0.15, double half_y = 0.10) {
  std::uniform_real_distribution<double> x(-half_x, half_x), y(-half_y, half_y);
  return {x(rng), y(rng)};
}

Vector3 lift(const Vector2& p) { return Vector3(p.x(), p.y(), 0.0); }

// Central differences of the cost in each of the 4 coordinates.
void expect_gradient_matches(const BalancingCost& cost, const Vector2& p1, const Vector2& p2) {
  Vector2 g1, g2;
  cost(p1, p2, &g1, &g2);
  const double h = 1e-6;
  Eigen::Vector4d analytic(g1.x(), g1.y(), g2.x(), g2.y()), numeric;
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector4d x(p1.x(), p1.y(), p2.x(), p2.y());
    Eigen::Vector4d xp = x, xm = x;
    xp(k) += h;
    xm(k) -= h;
    numeric(k) = (cost(xp.head<2>(), xp.tail<2>()) - cost(xm.head<2>(), xm.tail<2>())) / (2 * h);
  }
  const double scale = std::max(1.0, analytic.norm());
  EXPECT_LE((analytic - numeric).norm() / scale, 1e-6)
      << "p1 = " << p1.transpose() << " p2 = " << p2.transpose() << "\nanalytic "
      << analytic.transpose() << "\nnumeric  " << numeric.transpose();
}

TEST(BalancingCost, TermsMatchTheWrenchModel) {
  std::mt19937 rng(7);
  const Vector3 f_com(0.3, -0.2, -9.0);
  for (int i = 0; i < 50; ++i) {
    const Vector2 p1 = random_point(rng), p2 = random_point(rng);
    const Vector3 p_com = lift(random_point(rng));
    const auto q = model::evaluate(lift(p1), lift(p2), p_com, f_com).quantities;
    BalancingWeights w;
    w.alpha = 3.0;
    w.beta = 5.0;
    w.gamma = 0.0;
    const BalancingCostTerms geometric = BalancingCost(p_com, f_com, w).evaluate(p1, p2);
    EXPECT_NEAR(geometric.force, 3.0 * std::pow(q.r1_prime - q.r2_prime, 2), 1e-9);  // eq. (10)
    EXPECT_NEAR(geometric.torque, 5.0 * q.r_a.squaredNorm(), 1e-9);
    w.form = CostForm::kWrench;
    const BalancingCostTerms wrench = BalancingCost(p_com, f_com, w).evaluate(p1, p2);
    EXPECT_NEAR(wrench.force, 3.0 * q.f_e.squaredNorm(), 1e-7);  // eq. (8)
    EXPECT_NEAR(wrench.torque, 5.0 * q.tau_e.squaredNorm(), 1e-7);
  }
}

TEST(BalancingCost, GradientsMatchFiniteDifferencesInEveryForm) {
  std::mt19937 rng(11);
  for (CostForm form : {CostForm::kGeometric, CostForm::kWrench}) {
    for (DistancePenalty penalty : {DistancePenalty::kSmooth, DistancePenalty::kPaper}) {
      BalancingWeights w;
      w.form = form;
      w.penalty = penalty;
      w.alpha = 10.0;
      w.beta = 100.0;
      w.gamma = 1000.0;
      w.d_min = penalty == DistancePenalty::kSmooth ? 0.15 : 0.02;  // paper: kink at 0.141 m
      const Vector3 f_com(0.4, 0.1, -6.0);
      int checked = 0;
      while (checked < 40) {
        const Vector2 p1 = random_point(rng), p2 = random_point(rng);
        const double n = (p2 - p1).norm();
        // Keep away from the penalty's switching surface, where a difference straddles it.
        const double kink = penalty == DistancePenalty::kSmooth ? w.d_min : std::sqrt(w.d_min);
        if (std::abs(n - kink) < 1e-3 || n < 1e-2) continue;
        const BalancingCost cost(Vector3(random_point(rng).x(), random_point(rng).y(), 0.01), f_com,
                                 w);
        expect_gradient_matches(cost, p1, p2);
        ++checked;
      }
    }
  }
}

TEST(BalancingCost, SmoothDistanceCostIsOurReadingOfEq11) {
  BalancingWeights w;
  w.d_min = 0.15;
  const BalancingCost cost(Vector3::Zero(), Vector3(0, 0, -9.81), w);
  Vector3 g = Vector3::Zero();
  // (d_min - ||p_r||)^2 below d_min, zero above, with a continuous derivative at d_min.
  EXPECT_NEAR(cost.distance_cost(Vector3(0.1, 0, 0), 0.01, &g), 0.05 * 0.05, 1e-15);
  EXPECT_NEAR(g.x(), -2 * 0.05, 1e-15);
  EXPECT_EQ(cost.distance_cost(Vector3(0.2, 0, 0), 0.04, nullptr), 0.0);
  g.setZero();
  const double just_below = 0.15 - 1e-9;
  EXPECT_LT(cost.distance_cost(Vector3(just_below, 0, 0), just_below * just_below, &g), 1e-17);
  EXPECT_LT(g.norm(), 1e-8);
}

TEST(BalancingCost, PaperDistanceCostIsActiveEverywhereOnThePaperTray) {
  // eq. (11) as printed compares ||p_r||^2 with d_min = 0.15: any two points of a 300 x 200 mm
  // tray are at most 0.36 m apart, ||p_r||^2 <= 0.13 < 0.15, so the literal cost never vanishes.
  BalancingWeights w;
  w.penalty = DistancePenalty::kPaper;
  w.d_min = 0.15;
  const BalancingCost cost(Vector3::Zero(), Vector3(0, 0, -9.81), w);
  const Vector3 diagonal(0.3, 0.2, 0.0);
  const double c = cost.distance_cost(diagonal, diagonal.squaredNorm(), nullptr);
  EXPECT_NEAR(c, std::pow(0.3 - 0.15, 2) + std::pow(0.2 - 0.15, 2) + 0.15 * 0.15, 1e-15);
  // It jumps at ||p_r||^2 = d_min: from ||p_r - d_min 1||^2 > 0 to 0.
  const double edge = std::sqrt(0.15);
  const Vector3 below(edge - 1e-9, 0, 0), above(edge + 1e-9, 0, 0);
  EXPECT_GT(cost.distance_cost(below, below.squaredNorm(), nullptr), 0.05);
  EXPECT_EQ(cost.distance_cost(above, above.squaredNorm(), nullptr), 0.0);
}

TEST(BalancingCost, BadWeightsNameTheField) {
  const Vector3 c = Vector3::Zero(), f(0, 0, -9.81);
  auto message = [&](const BalancingWeights& w, const Vector3& p_com, const Vector3& f_com) {
    try {
      BalancingCost cost(p_com, f_com, w);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  BalancingWeights w;
  w.alpha = 0.0;
  w.beta = 0.0;
  EXPECT_NE(message(w, c, f).find("alpha + beta = 0"), std::string::npos) << message(w, c, f);
  w = BalancingWeights{};
  w.gamma = -1.0;
  EXPECT_NE(message(w, c, f).find("gamma = -1"), std::string::npos) << message(w, c, f);
  w = BalancingWeights{};
  w.beta = std::nan("");
  EXPECT_NE(message(w, c, f).find("beta = nan"), std::string::npos) << message(w, c, f);
  w = BalancingWeights{};
  const Vector3 nan_com(std::nan(""), 0, 0);
  EXPECT_NE(message(w, nan_com, f).find("p_com"), std::string::npos);
  w.form = CostForm::kWrench;
  EXPECT_NE(message(w, c, Vector3::Zero()).find("f_com = 0"), std::string::npos);
}

}  // namespace
}  // namespace wrench_balancing::optimization
