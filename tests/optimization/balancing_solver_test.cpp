// The SLSQP solver of Problem 1: Fig. 3's behaviours, feasibility of every answer, the
// multi-start against a dense search on seeded random instances, the paper's settings, bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <wrench_balancing/optimization/balancing_solver.hpp>

namespace wrench_balancing::optimization {
namespace {

BalancingProblem paper_problem(const Vector3& p_com, double alpha, double beta) {
  BalancingProblem problem;
  problem.p_com = p_com;
  problem.f_com = Vector3(0, 0, -0.5 * kStandardGravity);
  problem.weights.alpha = alpha;
  problem.weights.beta = beta;
  problem.weights.gamma = 1000.0;
  problem.weights.d_min = 0.15;
  const GraspRegions regions = rectangle_regions(model::TrayModel::paper_tray());
  problem.region1 = regions.region1;
  problem.region2 = regions.region2;
  return problem;
}

void expect_feasible(const BalancingProblem& problem, const BalancingResult& r) {
  EXPECT_TRUE(problem.region1.contains(r.p1, 1e-9)) << r.p1.transpose();
  EXPECT_TRUE(problem.region2.contains(r.p2, 1e-9)) << r.p2.transpose();
  EXPECT_LE(r.max_violation, 1e-9);
}

TEST(BalancingSolver, ForceOnlyBalancesTheForces) {  // Fig. 3: beta = 0
  const BalancingProblem problem = paper_problem(Vector3(0.03, 0.02, 0), 10.0, 0.0);
  const BalancingResult r = solve_global(problem);
  expect_feasible(problem, r);
  EXPECT_EQ(to_status(r.status), Status::kOk) << to_string(r.status);
  ASSERT_EQ(r.wrench.status, Status::kOk);
  EXPECT_NEAR(r.wrench.quantities.r1_prime, r.wrench.quantities.r2_prime, 1e-5);
  EXPECT_LT(r.wrench.quantities.f_e.norm(), 1e-4);
}

TEST(BalancingSolver, TorqueOnlyPutsTheComOnTheGraspLine) {  // Fig. 3: alpha = 0
  const BalancingProblem problem = paper_problem(Vector3(0.04, -0.03, 0), 0.0, 100.0);
  const BalancingResult r = solve_global(problem);
  expect_feasible(problem, r);
  ASSERT_EQ(r.wrench.status, Status::kOk);
  EXPECT_LT(r.wrench.quantities.r_a.norm(), 1e-5);
  // p_com on the segment p1-p2: the cross product of (p_com - p1) and (p2 - p1) vanishes.
  const Vector2 c = problem.p_com.head<2>();
  EXPECT_NEAR(model::cross2(c - r.p1, r.p2 - r.p1), 0.0, 1e-6);
}

TEST(BalancingSolver, BothTermsBalanceAReachableCom) {
  const BalancingProblem problem = paper_problem(Vector3(0.01, 0.03, 0), 10.0, 100.0);
  const BalancingResult r = solve_global(problem);
  expect_feasible(problem, r);
  EXPECT_LT(r.cost, 1e-8);
  EXPECT_TRUE(model::is_balanced(r.wrench.quantities, {1e-3, 1e-3}));
}

TEST(BalancingSolver, DistanceCostPushesCloseSolutionsApart) {  // Fig. 3b
  // Regions meeting at x = 0 and a COM near the middle: without the distance cost the grasps
  // can balance arbitrarily close to each other; with it they end at least ~d_min apart.
  BalancingProblem problem;
  problem.p_com = Vector3(0.0, 0.0, 0.0);
  problem.region1 = GraspRegion::rectangle(-0.15, -0.1, -0.01, 0.1);
  problem.region2 = GraspRegion::rectangle(0.01, -0.1, 0.15, 0.1);
  problem.weights.gamma = 1000.0;
  problem.weights.d_min = 0.15;
  MultiStartOptions ms;
  ms.initial = GraspPair{Vector2(-0.012, 0.0), Vector2(0.012, 0.0)};
  ms.random_starts = 0;
  const BalancingResult with = solve_global(problem, ms);
  expect_feasible(problem, with);
  EXPECT_GE((with.p2 - with.p1).norm(), 0.15 - 1e-4);
  EXPECT_LT(with.cost, 1e-8);
  problem.weights.gamma = 0.0;
  const BalancingResult without = solve_local(problem, *ms.initial);
  EXPECT_LT((without.p2 - without.p1).norm(), 0.1);  // stays close: nothing pushes them apart
}

TEST(BalancingSolver, SideRegionsKeepEachGraspOnItsSide) {
  const model::TrayModel tray = model::TrayModel::paper_tray();
  const GraspRegions regions = side_regions(tray, model::GripperModel::yumi_smart_gripper());
  EXPECT_EQ(regions.region1.size(), 3u);  // -x edge + halves of the two long edges
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-0.14, 0.14), y(-0.09, 0.09);
  for (int i = 0; i < 20; ++i) {
    BalancingProblem problem;
    problem.p_com = Vector3(x(rng), y(rng), 0.0);
    problem.weights.alpha = 10.0;
    problem.weights.beta = 0.0;  // the force experiments
    problem.region1 = regions.region1;
    problem.region2 = regions.region2;
    const BalancingResult r = solve_global(problem);
    expect_feasible(problem, r);
    EXPECT_LE(r.p1.x(), 1e-9);
    EXPECT_GE(r.p2.x(), -1e-9);
    // In the band: no deeper than the finger joints (52 mm fingers, tips 6 mm beyond the TCP).
    EXPECT_LE(-tray.outline.signed_distance(r.p1), 0.046 + 1e-9);
    EXPECT_LE(-tray.outline.signed_distance(r.p2), 0.046 + 1e-9);
  }
}

TEST(BalancingSolver, AmongEqualOptimaTheNearestToTheCurrentGraspsWins) {
  // With the COM at the tray's centre every pair p2 = -p1 zeroes eq. (10)'s force and torque
  // terms: a continuum of optima. Started 1 cm off one of them (p2 moved along its edge), every
  // optimum is at least |delta| = 1 cm of grasp motion away (the midpoint must move by delta / 2)
  // and some are within it; the answer must be one of those near ones, not an optimum across the
  // tray.
  const model::TrayModel tray = model::TrayModel::paper_tray();
  const GraspRegions regions = side_regions(tray, model::GripperModel::yumi_smart_gripper());
  BalancingProblem problem;
  problem.p_com = Vector3::Zero();
  problem.weights.alpha = 10.0;
  problem.weights.beta = 100.0;
  problem.region1 = regions.region1;
  problem.region2 = regions.region2;
  struct Case {
    Vector2 p1, delta;  // delta: along the edge p2 = -p1 lies on
  };
  const std::vector<Case> cases = {{Vector2(-0.13, 0.03), Vector2(0.0, 0.01)},
                                   {Vector2(-0.13, -0.05), Vector2(0.0, -0.01)},
                                   {Vector2(-0.08, 0.08), Vector2(0.01, 0.0)},
                                   {Vector2(-0.06, -0.085), Vector2(-0.01, 0.0)},
                                   {Vector2(-0.14, 0.0), Vector2(0.0, 0.01)}};
  for (const Case& c : cases) {
    SCOPED_TRACE(testing::Message() << "p1 = " << c.p1.transpose());
    MultiStartOptions multistart;
    multistart.initial = GraspPair{c.p1, -c.p1 + c.delta};
    const BalancingResult r = solve_global(problem, multistart);
    expect_feasible(problem, r);
    EXPECT_LT(r.cost, 1e-8);
    const double move = (r.p1 - c.p1).norm() + (r.p2 - (-c.p1 + c.delta)).norm();
    EXPECT_LT(move, 0.02);
  }
}

TEST(BalancingSolver, PaperExperimentSettingsRun) {
  // gamma = 1000, d_min = 0.15; force balancing alpha = 10, beta = 0 on the side regions, torque
  // balancing alpha = 0, beta = 100 on the rectangles; both penalty readings.
  const GraspRegions sides =
      side_regions(model::TrayModel::paper_tray(), model::GripperModel::yumi_smart_gripper());
  for (DistancePenalty penalty : {DistancePenalty::kSmooth, DistancePenalty::kPaper}) {
    BalancingProblem force = paper_problem(Vector3(0.05, 0.02, 0), 10.0, 0.0);
    force.region1 = sides.region1;
    force.region2 = sides.region2;
    force.weights.penalty = penalty;
    const BalancingResult rf = solve_global(force);
    expect_feasible(force, rf);
    EXPECT_NE(rf.status, OptimizationStatus::kSolverFailure);
    BalancingProblem torque = paper_problem(Vector3(0.05, 0.02, 0), 0.0, 100.0);
    torque.weights.penalty = penalty;
    const BalancingResult rt = solve_global(torque);
    expect_feasible(torque, rt);
    if (penalty == DistancePenalty::kSmooth) {
      EXPECT_LT(rf.wrench.quantities.f_e.norm(), 1e-3);
      EXPECT_LT(rt.wrench.quantities.tau_e.norm(), 1e-4);
    } else {
      // The literal eq. (11) is active everywhere here: it trades balance for its own term.
      EXPECT_GT(rt.terms.distance, 0.0);
    }
  }
}

// Random convex regions: a random rectangle on each side, rotated a little.
BalancingProblem random_problem(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto rect = [&](double x_lo, double x_hi) {
    const double cx = x_lo + (x_hi - x_lo) * u(rng), cy = -0.08 + 0.16 * u(rng);
    return model::Polygon2::oriented_rectangle(Vector2(cx, cy), 0.02 + 0.08 * u(rng),
                                               0.02 + 0.12 * u(rng), -0.5 + u(rng));
  };
  BalancingProblem p;
  p.p_com = Vector3(-0.12 + 0.24 * u(rng), -0.09 + 0.18 * u(rng), 0.0);
  p.weights.alpha = u(rng) < 0.3 ? 0.0 : 10.0 * u(rng) + 0.1;
  p.weights.beta = p.weights.alpha == 0.0 || u(rng) < 0.7 ? 100.0 * u(rng) + 1.0 : 0.0;
  p.weights.gamma = 1000.0;
  p.weights.d_min = 0.15;
  p.weights.form = u(rng) < 0.25 ? CostForm::kWrench : CostForm::kGeometric;
  p.region1 = GraspRegion({rect(-0.12, -0.02)});
  p.region2 = GraspRegion({rect(0.02, 0.12)});
  return p;
}

TEST(BalancingSolver, MultiStartMatchesDenseSearchOnSeededInstances) {
  std::mt19937 rng(2024);
  int worse = 0;
  for (int i = 0; i < 60; ++i) {
    const BalancingProblem problem = random_problem(rng);
    const BalancingResult r = solve_global(problem);
    expect_feasible(problem, r);
    const Certification c = certify(problem, r, CertificationOptions{0.008});
    // The grid's best is an upper bound of the true optimum: SLSQP must reach it or do better.
    if (c.gap > 1e-7 * std::max(1.0, c.best_search_cost)) {
      ++worse;
      ADD_FAILURE() << "instance " << i << ": SLSQP cost " << r.cost << " vs dense search "
                    << c.best_search_cost << " at " << c.best_search.p1.transpose() << " / "
                    << c.best_search.p2.transpose();
    }
    // ... and polishing the grid's best pair (the dense search's basin) does not beat it either.
    const BalancingResult polished = solve_local(problem, c.best_search);
    EXPECT_LE(r.cost, polished.cost + 1e-7 * std::max(1.0, polished.cost)) << "instance " << i;
  }
  EXPECT_EQ(worse, 0);
}

TEST(BalancingSolver, EveryAnswerIsFeasibleEvenWhenTheBudgetRunsOut) {
  std::mt19937 rng(99);
  for (int i = 0; i < 40; ++i) {
    const BalancingProblem problem = random_problem(rng);
    SolverOptions options;
    options.max_evaluations = 1 + i % 4;
    const BalancingResult r =
        solve_local(problem, GraspPair{Vector2(-0.3, 0.3), Vector2(0.4, -0.2)}, options);
    expect_feasible(problem, r);
    EXPECT_LE(r.evaluations, options.max_evaluations + 1);
  }
  const BalancingProblem problem = paper_problem(Vector3(0.03, 0.02, 0), 10.0, 100.0);
  SolverOptions one;
  one.max_evaluations = 1;
  const BalancingResult r =
      solve_local(problem, GraspPair{Vector2(-0.12, 0.0), Vector2(0.12, 0.05)}, one);
  EXPECT_EQ(r.status, OptimizationStatus::kMaxEvaluations);
}

TEST(BalancingSolver, UnbalanceableComReturnsBestFeasiblePairAndTheImbalance) {
  // The COM far outside the regions' reach in y: no grasp line passes through it.
  BalancingProblem problem = paper_problem(Vector3(0.0, 0.5, 0.0), 0.0, 100.0);
  const BalancingResult r = solve_global(problem);
  expect_feasible(problem, r);
  ASSERT_EQ(r.wrench.status, Status::kOk);
  EXPECT_EQ(to_status(r.status), Status::kOk);
  // How far from balanced: |tau_e| = |r_a| |f_com| (f_com is normal to the tray), r_a being the
  // COM's distance to the (infinite) grasp line; nothing in the regions does better.
  EXPECT_GT(r.wrench.quantities.tau_e.norm(), 0.5);
  EXPECT_NEAR(r.wrench.quantities.tau_e.norm(),
              r.wrench.quantities.r_a.norm() * problem.f_com.norm(), 1e-9);
  const Certification c = certify(problem, r, CertificationOptions{0.01});
  EXPECT_LE(c.gap, 1e-9);
}

TEST(BalancingSolver, MultiStartIsDeterministicForASeed) {
  std::mt19937 rng(5);
  const BalancingProblem problem = random_problem(rng);
  MultiStartOptions ms;
  ms.seed = 42;
  ms.random_starts = 4;
  const BalancingResult a = solve_global(problem, ms), b = solve_global(problem, ms);
  EXPECT_EQ(a.p1, b.p1);
  EXPECT_EQ(a.p2, b.p2);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.starts, b.starts);
  EXPECT_LE(a.starts, 8);  // centroids + 3 grid + 4 random (repeated starts skipped)
}

// A region of `count` random small rectangles in x in [x_lo, x_hi] (they may overlap), as the
// regions cut to the arms' reach are: many small pieces.
GraspRegion random_pieces(std::mt19937& rng, double x_lo, double x_hi, int count) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<model::Polygon2> pieces;
  for (int k = 0; k < count; ++k) {
    pieces.push_back(model::Polygon2::oriented_rectangle(
        Vector2(x_lo + (x_hi - x_lo) * u(rng), -0.09 + 0.18 * u(rng)), 0.005 + 0.04 * u(rng),
        0.005 + 0.04 * u(rng), -0.5 + u(rng)));
  }
  return GraspRegion(pieces, "random pieces");
}

// The lowest cost over a dense sample of the pair (a grid over each piece, its vertices and
// centroid): an upper bound of the pair's minimum.
double sampled_minimum(const BalancingCost& cost, const ConvexPiece& a, const ConvexPiece& b) {
  const auto sample = [](const ConvexPiece& piece) {
    std::vector<Vector2> points(piece.polygon.vertices());
    points.push_back(piece.polygon.centroid());
    const auto [lo, hi] = piece.polygon.bounding_box();
    for (int ix = 0; ix <= 14; ++ix) {
      for (int iy = 0; iy <= 14; ++iy) {
        const Vector2 p = lo + Vector2(ix / 14.0, iy / 14.0).cwiseProduct(hi - lo);
        if (piece.violation(p) <= 0.0) points.push_back(p);
      }
    }
    return points;
  };
  double best = std::numeric_limits<double>::infinity();
  for (const Vector2& p1 : sample(a)) {
    for (const Vector2& p2 : sample(b)) best = std::min(best, cost(p1, p2));
  }
  return best;
}

TEST(PairCostLowerBound, IsTheCostWhereThePiecesShrinkToPoints) {
  // Grasps about (-0.1, 0.05) and (0.1, 0.05), the COM at the origin: the midpoints are 5 cm
  // from it, the grasp line is along x, |d| = 0.2 m > d_min. At the centres r'_1 = r'_2 = 1/2
  // and |r_a| = 0.05 m, so the cost is beta 0.05^2 = 0.25, and the bound
  // min(4 alpha / |d|max^2, beta) |w|^2 tends to it as the pieces shrink.
  BalancingWeights w;  // alpha 10, beta 100: 4 alpha / 0.2^2 = 1000 > beta
  const BalancingCost cost(Vector3::Zero(), Vector3(0, 0, -9.81), w);
  const auto square = [](const Vector2& centre, double half) {
    ConvexPiece piece;
    piece.polygon = model::Polygon2::rectangle(centre.x() - half, centre.y() - half,
                                               centre.x() + half, centre.y() + half);
    piece.polygon.halfplanes(piece.A, piece.b);
    return piece;
  };
  for (const double half : {1e-3, 1e-4, 1e-5}) {
    const ConvexPiece a = square(Vector2(-0.1, 0.05), half);
    const ConvexPiece b = square(Vector2(0.1, 0.05), half);
    const double bound = pair_cost_lower_bound(cost, a, b);
    EXPECT_LE(bound, cost(Vector2(-0.1, 0.05), Vector2(0.1, 0.05)));
    // |w| is short by up to sqrt(2) half: 2 beta 0.05 sqrt(2) half to first order
    EXPECT_NEAR(bound, 0.25, 15.0 * half);
  }
  // Pieces that touch (eq. 3 may degenerate): no bound.
  EXPECT_EQ(pair_cost_lower_bound(cost, square(Vector2(-0.005, 0.0), 0.005),
                                  square(Vector2(0.005, 0.0), 0.005)),
            0.0);
}

TEST(PairCostLowerBound, NeverExceedsTheCostAnywhereOnThePair) {
  // Random pairs of small pieces, loads (COM off the surface too, slanted forces) and weights in
  // every form and reading of eq. (11): the bound stays below the sampled minimum, and it is not
  // vacuous (it prunes: positive on most pairs far from the COM).
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int positive = 0;
  const int instances = 400;
  for (int i = 0; i < instances; ++i) {
    const GraspRegion a = random_pieces(rng, -0.14, -0.01, 1);
    const GraspRegion b = random_pieces(rng, 0.01, 0.14, 1);
    BalancingWeights w;
    w.alpha = u(rng) < 0.2 ? 0.0 : 20.0 * u(rng);
    w.beta = w.alpha == 0.0 || u(rng) < 0.8 ? 0.1 + 200.0 * u(rng) : 0.0;
    w.gamma = 1000.0 * u(rng);
    w.d_min = 0.3 * u(rng);
    w.penalty = u(rng) < 0.3 ? DistancePenalty::kPaper : DistancePenalty::kSmooth;
    w.form = u(rng) < 0.4 ? CostForm::kWrench : CostForm::kGeometric;
    const Vector3 com(-0.1 + 0.2 * u(rng), -0.1 + 0.2 * u(rng), u(rng) < 0.3 ? 0.03 * u(rng) : 0.0);
    const Vector3 f = Vector3(u(rng) < 0.5 ? 0.0 : u(rng) - 0.5, 0.0, -1.0 - 5.0 * u(rng));
    const BalancingCost cost(com, f, w);
    const double bound = pair_cost_lower_bound(cost, a.pieces()[0], b.pieces()[0]);
    const double sampled = sampled_minimum(cost, a.pieces()[0], b.pieces()[0]);
    EXPECT_GE(bound, 0.0);
    EXPECT_LE(bound, sampled * (1.0 + 1e-12) + 1e-15) << "instance " << i;
    positive += bound > 0.0 ? 1 : 0;
  }
  EXPECT_GT(positive, instances / 2);
}

TEST(BalancingSolver, PruningPairsLeavesTheAnswerAsItIs) {
  // Regions of many small pieces (as the regions cut to reach): skipping the pairs whose bound
  // is above the best answer so far gives the same answer, bit for bit, with fewer starts.
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int starts_pruned = 0, starts_all = 0;
  for (int i = 0; i < 30; ++i) {
    BalancingProblem problem = random_problem(rng);
    problem.region1 = random_pieces(rng, -0.14, -0.02, 3 + i % 6);
    problem.region2 = random_pieces(rng, 0.02, 0.14, 3 + (i / 6) % 6);
    MultiStartOptions pruned;
    pruned.grid_starts = 1 + i % 3;
    pruned.random_starts = i % 2;
    if (i % 3 != 0) {
      pruned.initial = GraspPair{Vector2(-0.08 + 0.02 * u(rng), 0.0), Vector2(0.08, 0.02 * u(rng))};
    }
    MultiStartOptions all = pruned;
    all.prune_pairs = false;
    const BalancingResult a = solve_global(problem, pruned), b = solve_global(problem, all);
    EXPECT_EQ(a.p1, b.p1) << "instance " << i;
    EXPECT_EQ(a.p2, b.p2) << "instance " << i;
    EXPECT_EQ(a.piece1, b.piece1) << "instance " << i;
    EXPECT_EQ(a.piece2, b.piece2) << "instance " << i;
    EXPECT_EQ(a.cost, b.cost) << "instance " << i;
    EXPECT_EQ(a.status, b.status) << "instance " << i;
    EXPECT_LE(a.starts, b.starts);
    starts_pruned += a.starts;
    starts_all += b.starts;
  }
  // Random weights include torque-only ones, whose bound is the distance term alone: 54 % of
  // the starts here, against about a quarter on the planner's cut regions.
  EXPECT_LT(starts_pruned, 0.7 * starts_all);
}

TEST(BalancingSolver, CertifyAcceptsExternalCandidates) {
  const BalancingProblem problem = paper_problem(Vector3(0.02, 0.0, 0), 0.0, 100.0);
  const BalancingResult r = solve_global(problem);
  const Certification c =
      certify(problem, r, {Vector2(-0.1, 0.0), Vector2(-0.12, 0.05)}, {Vector2(0.1, 0.0)});
  EXPECT_EQ(c.candidates1, 2u);
  EXPECT_NEAR(c.best_search_cost, 0.0, 1e-12);  // (-0.1, 0)-(0.1, 0) passes through the COM
  EXPECT_LE(c.gap, 1e-8);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(BalancingSolver, BadInputNamesTheField) {
  BalancingProblem p = paper_problem(Vector3(0, 0, 0), 0.0, 0.0);
  EXPECT_NE(error_of([&] { solve_global(p); }).find("weights: alpha + beta = 0"), std::string::npos)
      << error_of([&] { solve_global(p); });
  p = paper_problem(Vector3(std::nan(""), 0, 0), 1.0, 1.0);
  EXPECT_NE(error_of([&] { solve_global(p); }).find("p_com = [nan"), std::string::npos)
      << error_of([&] { solve_global(p); });
  p = paper_problem(Vector3(0, 0, 0), 1.0, 1.0);
  p.region2 = GraspRegion();
  EXPECT_NE(error_of([&] { solve_global(p); }).find("region2 = empty"), std::string::npos);
  EXPECT_NE(error_of([] {
              GraspRegion(std::vector<model::Polygon2>{}, "region1");
            }).find("region1: pieces = []"),
            std::string::npos);
  EXPECT_NE(
      error_of([] { GraspRegion::rectangle(0.0, 0.0, 0.0005, 0.0005, "region1"); }).find("area"),
      std::string::npos);
  EXPECT_NE(error_of([] {
              GraspRegion({model::Polygon2({{0, 0}, {0.1, 0}, {0.02, 0.02}, {0, 0.1}})}, "r");
            }).find("r: pieces[0] = non-convex"),
            std::string::npos);
  p = paper_problem(Vector3(0, 0, 0), 1.0, 1.0);
  SolverOptions bad;
  bad.max_evaluations = 0;
  EXPECT_NE(error_of([&] { solve_global(p, {}, bad); }).find("max_evaluations = 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              solve_local(p, GraspPair{Vector2(std::nan(""), 0), Vector2(0, 0)});
            }).find("start"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              certify(p, BalancingResult{}, CertificationOptions{-1.0});
            }).find("grid_spacing = -1"),
            std::string::npos);
}

TEST(GraspRegion, EdgeBandCoversTheRingAndProjects) {
  const model::Polygon2 outline = model::Polygon2::rectangle(-0.15, -0.1, 0.15, 0.1);
  const auto pieces = edge_band_pieces(outline, 0.0, 0.05);
  ASSERT_EQ(pieces.size(), 4u);
  double area = 0.0;
  for (const auto& p : pieces) area += p.area();
  EXPECT_NEAR(area, 0.3 * 0.2 - 0.2 * 0.1, 1e-12);
  const GraspRegion band(pieces, "band");
  EXPECT_TRUE(band.contains(Vector2(-0.14, 0.0)));
  EXPECT_FALSE(band.contains(Vector2(0.0, 0.0)));
  const auto [q, piece] = band.closest_point(Vector2(0.0, 0.02));
  EXPECT_NEAR(q.y(), 0.05, 1e-12);  // nearest band point is on the inner edge of the top strip
  EXPECT_NEAR(q.x(), 0.0, 1e-12);
  (void)piece;
  const auto left = clip_pieces_x(pieces, 0.0, true);
  double left_area = 0.0;
  for (const auto& p : left) left_area += p.area();
  EXPECT_NEAR(left_area, 0.5 * area, 1e-12);
  EXPECT_NE(error_of([&] { edge_band_pieces(outline, 0.0, 0.2); }).find("max_depth = 0.2"),
            std::string::npos);
}

TEST(GraspRegion, CutToPointsKeepsTheSlicesNearThePoints) {
  // A 0.30 x 0.02 strip along x; allowed points every 1 cm from x = -0.10 to -0.05 and from
  // 0.05 to 0.12, on the strip's midline: two slices, from half a spacing before each run's
  // first point to half a spacing after its last, one spacing wide across the row.
  const GraspRegion strip = GraspRegion::rectangle(-0.15, -0.01, 0.15, 0.01, "strip");
  std::vector<Vector2> points;
  for (int i = -10; i <= -5; ++i) points.emplace_back(0.01 * i, 0.0);
  for (int i = 5; i <= 12; ++i) points.emplace_back(0.01 * i, 0.0);
  points.emplace_back(0.0, 0.5);  // far outside the strip: ignored
  const auto pieces = cut_to_points(strip, points, 0.01);
  ASSERT_EQ(pieces.size(), 2u);
  const GraspRegion cut(pieces, "cut");
  double area = 0.0;
  for (const auto& p : pieces) area += p.area();
  EXPECT_NEAR(area, (0.06 + 0.08) * 0.01, 1e-12);
  EXPECT_TRUE(cut.contains(Vector2(-0.105, 0.0049)));
  EXPECT_FALSE(cut.contains(Vector2(-0.08, 0.006)));
  EXPECT_FALSE(cut.contains(Vector2(-0.106, 0.0)));
  EXPECT_FALSE(cut.contains(Vector2(0.0, 0.0)));  // the gap
  EXPECT_TRUE(cut.contains(Vector2(0.125, -0.0049)));
  EXPECT_FALSE(cut.contains(Vector2(0.126, 0.0)));
  EXPECT_TRUE(cut_to_points(strip, {}, 0.01).empty());
  // Two rows on a wider piece: x = 0, 0.01 and 0.03 at y = -0.01 (two runs: the 2 cm gap is
  // wider than 1.5 cells) and x = 0.02 at y = 0.01.
  const GraspRegion wide = GraspRegion::rectangle(-0.15, -0.03, 0.15, 0.03, "wide");
  const auto rows = cut_to_points(
      wide, {Vector2(0.0, -0.01), Vector2(0.01, -0.01), Vector2(0.03, -0.01), Vector2(0.02, 0.01)},
      0.01);
  ASSERT_EQ(rows.size(), 3u);
  const GraspRegion two_rows(rows, "rows");
  EXPECT_FALSE(two_rows.contains(Vector2(0.02, -0.01)));  // the gap in row 1
  EXPECT_TRUE(two_rows.contains(Vector2(0.034, -0.014)));
  EXPECT_FALSE(two_rows.contains(Vector2(0.01, 0.0)));   // between the rows
  EXPECT_FALSE(two_rows.contains(Vector2(0.01, 0.01)));  // row 2 is only around x = 0.02
  EXPECT_TRUE(two_rows.contains(Vector2(0.024, 0.014)));
  EXPECT_NE(error_of([&] { cut_to_points(strip, points, 0.0); }).find("spacing"),
            std::string::npos);
}

}  // namespace
}  // namespace wrench_balancing::optimization

namespace wrench_balancing::optimization {
namespace {

TEST(OptimizationStatus, NamesAndLibraryStatuses) {
  EXPECT_EQ(to_string(OptimizationStatus::kConverged), "converged");
  EXPECT_EQ(to_string(OptimizationStatus::kRoundoffLimited), "roundoff_limited");
  EXPECT_EQ(to_string(OptimizationStatus::kMaxEvaluations), "max_evaluations");
  EXPECT_EQ(to_string(OptimizationStatus::kInfeasible), "infeasible");
  EXPECT_EQ(to_string(OptimizationStatus::kStopped), "stopped");
  EXPECT_EQ(to_string(OptimizationStatus::kSolverFailure), "solver_failure");
  EXPECT_EQ(to_status(OptimizationStatus::kConverged), Status::kOk);
  EXPECT_EQ(to_status(OptimizationStatus::kRoundoffLimited), Status::kOk);
  EXPECT_EQ(to_status(OptimizationStatus::kMaxEvaluations), Status::kMaxEvaluations);
  EXPECT_EQ(to_status(OptimizationStatus::kInfeasible), Status::kInfeasible);
  EXPECT_EQ(to_status(OptimizationStatus::kSolverFailure), Status::kInternalError);
}

}  // namespace
}  // namespace wrench_balancing::optimization
