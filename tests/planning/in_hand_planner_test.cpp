#include <wrench_balancing/planning/in_hand_planner.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include <wrench_balancing/core/angles.hpp>

#include "planning/planning_fixtures.hpp"

namespace wrench_balancing::planning {
namespace {

using testing::kGripper;

DmgOptions coarse() {
  DmgOptions options;
  options.resolution = 0.01;
  return options;
}

using testing::paper_dmg;

// Only a strip along the bottom edge is graspable: grippers cannot pass each other there.
const Dmg& corridor_dmg() {
  static const Dmg dmg = [] {
    model::TrayModel tray = model::TrayModel::paper_tray();
    tray.features.push_back({"plate", model::Polygon2::rectangle(-0.15, -0.04, 0.15, 0.1, "plate"),
                             model::TrayFace::kTop, 0.01});
    return Dmg::build(tray, kGripper, coarse());
  }();
  return dmg;
}

InHandProblem problem(const Grasp& g1, const Grasp& g2, const Vector2& t1, const Vector2& t2) {
  InHandProblem p;
  p.start = {g1, g2};
  p.targets = {t1, t2};
  p.p_com = Vector3(0.0, 0.0, 0.0);
  p.f_com = Vector3(0.0, 0.0, -0.186 * kStandardGravity);
  return p;
}

TEST(InHandPlanner, BlockingGripperLeavesOneValidOrderAndAlgorithm1FindsIt) {
  const Dmg& dmg = corridor_dmg();
  // Arm 1 left of arm 2 on the strip; p1* lies beyond arm 2's start, p2* beyond that.
  const InHandProblem pr =
      problem({Vector2(-0.10, -0.085), kPi / 2}, {Vector2(0.0, -0.085), kPi / 2},
              Vector2(0.03, -0.085), Vector2(0.11, -0.085));
  PlannerOptions options;
  options.mode = OrderingMode::kPaper;
  InHandWorkspace ws;
  const InHandPlan plan = find_in_hand_paths(dmg, pr, options, ws);
  ASSERT_EQ(plan.status, Status::kOk) << plan.message;
  int valid = 0;
  for (const InHandCandidate& c : plan.candidates) valid += c.paths_valid ? 1 : 0;
  EXPECT_EQ(valid, 1);
  EXPECT_EQ(plan.chosen, 1);  // targets as given, arm 2 first
  EXPECT_FALSE(plan.swapped_targets);
  EXPECT_EQ(plan.order[0], Arm::kSecond);
  EXPECT_EQ(plan.order[1], Arm::kFirst);
  // Arm 1 moving first would run into arm 2: that leg is the one that failed.
  EXPECT_EQ(plan.candidates[0].paths[0].status, Status::kNoPath);
  // The paths end at the targets.
  EXPECT_NEAR((plan.contact_paths[0].back().p_T - pr.targets[0]).norm(), 0.0, 1e-12);
  EXPECT_NEAR((plan.contact_paths[1].back().p_T - pr.targets[1]).norm(), 0.0, 1e-12);
  EXPECT_NEAR((plan.contact_paths[0].front().p_T - pr.start[0].p).norm(), 0.0, 1e-12);
  // The second mover never touches the first mover's final footprint.
  const auto holder = gripper_footprint(kGripper, pr.targets[1], plan.goals[1].theta);
  for (const ContactWaypoint& w : plan.paths[0].waypoints) {
    const auto fp = gripper_footprint(kGripper, w.p_T, w.theta);
    for (const auto& a : fp) {
      for (const auto& b : holder) {
        EXPECT_FALSE(a.intersects(b)) << w.p_T.transpose();
      }
    }
  }
}

TEST(InHandPlanner, SwapsTargetsWhenThatIsShorter) {
  const Dmg& dmg = paper_dmg();
  // Arm 1 on the left edge, arm 2 on the right; p1* is near the right, p2* near the left.
  const InHandProblem pr = problem({Vector2(-0.145, 0.0), 0.0}, {Vector2(0.145, 0.0), kPi},
                                   Vector2(0.09, -0.085), Vector2(-0.09, 0.085));
  PlannerOptions options;
  options.mode = OrderingMode::kPaper;
  InHandWorkspace ws;
  const InHandPlan plan = find_in_hand_paths(dmg, pr, options, ws);
  ASSERT_EQ(plan.status, Status::kOk) << plan.message;
  EXPECT_TRUE(plan.swapped_targets);
  EXPECT_GE(plan.chosen, 2);
  const double chosen = plan.candidates[static_cast<std::size_t>(plan.chosen)].measure;
  for (const InHandCandidate& c : plan.candidates) {
    if (c.paths_valid) {
      EXPECT_LE(chosen, c.measure);
    }
  }
  EXPECT_LT(chosen, std::min(plan.candidates[0].measure, plan.candidates[1].measure));
  // Arm 1 ends at p2*, arm 2 at p1*.
  EXPECT_NEAR((plan.contact_paths[0].back().p_T - pr.targets[1]).norm(), 0.0, 1e-12);
  EXPECT_NEAR((plan.contact_paths[1].back().p_T - pr.targets[0]).norm(), 0.0, 1e-12);
  // Target angles: normal to the nearest edge (the bottom edge for p1*, the top for p2*).
  EXPECT_NEAR(angular_distance(plan.goals[1].theta, kPi / 2), 0.0, 1e-9);
  EXPECT_NEAR(angular_distance(plan.goals[0].theta, -kPi / 2), 0.0, 1e-9);
}

TEST(InHandPlanner, TiesFollowThePapersStrictComparison) {
  // A mirror-symmetric problem: both orders have the same SIZE, so "if a < b" takes the else
  // branch, order 2-1, in each ORDEREDPATHS, and again in the outer comparison.
  const Dmg& dmg = paper_dmg();
  const InHandProblem pr = problem({Vector2(-0.145, 0.0), 0.0}, {Vector2(0.145, 0.0), kPi},
                                   Vector2(-0.145, 0.0), Vector2(0.145, 0.0));
  PlannerOptions options;
  options.mode = OrderingMode::kPaper;
  InHandWorkspace ws;
  const InHandPlan plan = find_in_hand_paths(dmg, pr, options, ws);
  ASSERT_EQ(plan.status, Status::kOk) << plan.message;
  ASSERT_EQ(plan.candidates[0].measure, plan.candidates[1].measure);
  EXPECT_GT(plan.candidates[2].measure, plan.candidates[0].measure);
  EXPECT_EQ(plan.chosen, 1);
  EXPECT_EQ(plan.paths[0].size(), 1u);  // nothing to move
  EXPECT_EQ(plan.paths[1].size(), 1u);
}

TEST(InHandPlanner, AllNullPathsReportEveryFailedLeg) {
  // Starts on the bottom half, targets on the top half of a tray cut in two by walls.
  model::TrayModel tray = model::TrayModel::paper_tray();
  tray.features.push_back({"left wall",
                           model::Polygon2::rectangle(-0.15, -0.005, -0.09, 0.005, "left wall"),
                           model::TrayFace::kTop, 0.02});
  tray.features.push_back({"right wall",
                           model::Polygon2::rectangle(0.09, -0.005, 0.15, 0.005, "right wall"),
                           model::TrayFace::kTop, 0.02});
  const Dmg dmg = Dmg::build(tray, kGripper, coarse());
  const InHandProblem pr =
      problem({Vector2(-0.08, -0.085), kPi / 2}, {Vector2(0.08, -0.085), kPi / 2},
              Vector2(-0.08, 0.085), Vector2(0.08, 0.085));
  InHandWorkspace ws;
  const InHandPlan plan = find_in_hand_paths(dmg, pr, PlannerOptions{}, ws);
  EXPECT_EQ(plan.status, Status::kNoPath);
  EXPECT_EQ(plan.chosen, -1);
  for (const InHandCandidate& c : plan.candidates) {
    EXPECT_FALSE(c.paths_valid);
    EXPECT_EQ(c.paths[static_cast<std::size_t>(detail::arm_index(c.order[0]))].status,
              Status::kNoPath);
  }
  EXPECT_NE(plan.message.find("direct targets, order 1-2: arm 1 node"), std::string::npos)
      << plan.message;
  EXPECT_NE(plan.message.find("swapped targets, order 2-1: arm 2 node"), std::string::npos)
      << plan.message;
  EXPECT_NE(plan.message.find("no_path"), std::string::npos);
}

TEST(InHandPlanner, APenalisedCrossingIsRankedButNeverReturned) {
  // A box across the whole strip between arm 1 and both targets: every candidate's arm 1 would
  // slide through it. Under the penalty policy the search still returns such a path (with
  // obstacle_crossings > 0); Algorithm 1 must refuse it, naming the crossing.
  const Dmg& dmg = corridor_dmg();
  InHandProblem pr = problem({Vector2(-0.10, -0.085), kPi / 2}, {Vector2(0.12, -0.085), kPi / 2},
                             Vector2(0.02, -0.085), Vector2(0.08, -0.085));
  ObstacleSet objects;
  objects.add("wall box", ObstacleKind::kObject,
              model::Polygon2::rectangle(-0.04, -0.10, -0.02, -0.04, "wall box"));
  pr.objects = &objects;
  PlannerOptions options;
  options.mode = OrderingMode::kPaper;
  options.path.policy = ObstaclePolicy::kPenalize;
  InHandWorkspace ws;
  const InHandPlan plan = find_in_hand_paths(dmg, pr, options, ws);
  EXPECT_EQ(plan.status, Status::kNoPath) << plan.message;
  EXPECT_EQ(plan.chosen, -1);
  EXPECT_NE(plan.message.find("arm 1's path crosses an obstacle"), std::string::npos)
      << plan.message;
  // The crossing paths were found (penalised), so the refusal is Algorithm 1's, not the search's.
  bool found_crossing = false;
  for (const InHandCandidate& c : plan.candidates) {
    found_crossing = found_crossing || (c.paths[0].ok() && c.paths[0].obstacle_crossings > 0);
  }
  EXPECT_TRUE(found_crossing);
}

TEST(InHandPlanner, ABlockedSlideToTheExactTargetEndsAtTheGoalNode) {
  // p1* lies 4 mm deeper than its nearest DMG nodes (10 mm grid: x = -0.125), and a box stands
  // 4 mm beyond where the fingertips are at those nodes. The node's pose is clear; sliding on to
  // p1* would push the tips (6 mm beyond the contact) 2 mm into the box.
  const Dmg& dmg = paper_dmg();
  InHandProblem pr = problem({Vector2(-0.135, -0.005), 0.0}, {Vector2(0.135, -0.005), kPi},
                             Vector2(-0.121, 0.0), Vector2(0.135, -0.005));
  const double box_x0 = -0.125 + 0.006 + 0.002;  // 2 mm beyond the tips at x = -0.125
  ObstacleSet objects;
  objects.add("box", ObstacleKind::kObject,
              model::Polygon2::rectangle(box_x0, -0.03, box_x0 + 0.02, 0.03, "box"));
  pr.objects = &objects;
  PlannerOptions options;
  options.mode = OrderingMode::kPaper;
  InHandWorkspace ws;
  const InHandPlan plan = find_in_hand_paths(dmg, pr, options, ws);
  ASSERT_EQ(plan.status, Status::kOk) << plan.message;
  const ContactWaypoint& end = plan.contact_paths[0].back();
  EXPECT_GT((end.p_T - pr.targets[0]).norm(), 1e-3) << "the path ended at p1*";
  EXPECT_LT((end.p_T - pr.targets[0]).norm(), 1.5 * dmg.options().resolution);
  // Truth: at theta = 0 the finger body spans x in [p.x - 0.046, p.x + 0.006], y in p.y +- 0.01.
  for (const ContactWaypoint& w : plan.contact_paths[0]) {
    ASSERT_NEAR(angular_distance(w.theta, 0.0), 0.0, 1e-9);
    const bool overlaps_x = w.p_T.x() + 0.006 >= box_x0;
    const bool overlaps_y = std::abs(w.p_T.y()) <= 0.03 + 0.01;
    EXPECT_FALSE(overlaps_x && overlaps_y) << w.p_T.transpose();
  }
}

TEST(InHandPlanner, ATargetWhereNoGripperFitsBesideAnObjectMovesToANodeWhereOneDoes) {
  // Problem 1 does not know the objects: p1* = (-0.124, -0.004) next to a box whose left side is
  // at x = -0.121. At its nearest grid points (x = -0.125) the fingertips (6 mm beyond the
  // contact) reach into the box at every angle; one column out (x = -0.135), 11 mm away, they
  // clear it by 8 mm.
  const Dmg& dmg = paper_dmg();
  InHandProblem pr = problem({Vector2(-0.135, 0.045), 0.0}, {Vector2(0.135, -0.005), kPi},
                             Vector2(-0.124, -0.004), Vector2(0.135, -0.005));
  const double box_x0 = -0.121;
  ObstacleSet objects;
  objects.add("box", ObstacleKind::kObject,
              model::Polygon2::rectangle(box_x0, -0.03, -0.08, 0.02, "box"));
  pr.objects = &objects;
  PlannerOptions options;
  options.mode = OrderingMode::kPaper;
  InHandWorkspace ws;
  const InHandPlan plan = find_in_hand_paths(dmg, pr, options, ws);
  ASSERT_EQ(plan.status, Status::kOk) << plan.message;
  const ContactWaypoint& end = plan.contact_paths[0].back();
  EXPECT_LE((end.p_T - pr.targets[0]).norm(), 1.5 * dmg.options().resolution);
  // Truth: the finger body's rectangle (tips 6 mm beyond the contact, joint 46 mm behind it,
  // 20 mm wide) at every contact is clear of the box.
  for (const ContactWaypoint& w : plan.contact_paths[0]) {
    const Vector2 u(std::cos(w.theta), std::sin(w.theta)), side(-u.y(), u.x());
    double x_max = -1.0, y_min = 1.0, y_max = -1.0;
    for (double along : {-0.046, 0.006}) {
      for (double across : {-0.01, 0.01}) {
        const Vector2 c = w.p_T + along * u + across * side;
        x_max = std::max(x_max, c.x());
        y_min = std::min(y_min, c.y());
        y_max = std::max(y_max, c.y());
      }
    }
    EXPECT_FALSE(x_max >= box_x0 && y_max >= -0.03 && y_min <= 0.02) << w.p_T.transpose();
  }
}

TEST(InHandPlanner, UngraspableStartOrTargetIsInfeasible) {
  const Dmg& dmg = paper_dmg();
  InHandWorkspace ws;
  InHandProblem pr = problem({Vector2(-0.145, 0.0), 0.0}, {Vector2(0.145, 0.0), kPi},
                             Vector2(0.0, 0.0), Vector2(0.1, 0.095));
  InHandPlan plan = find_in_hand_paths(dmg, pr, PlannerOptions{}, ws);
  EXPECT_EQ(plan.status, Status::kInfeasible);
  EXPECT_NE(plan.message.find("target p1*"), std::string::npos) << plan.message;
  pr = problem({Vector2(-0.145, 0.0), kPi}, {Vector2(0.145, 0.0), kPi}, Vector2(-0.1, -0.095),
               Vector2(0.1, 0.095));  // arm 1 pointing out of the tray
  plan = find_in_hand_paths(dmg, pr, PlannerOptions{}, ws);
  EXPECT_EQ(plan.status, Status::kInfeasible);
  EXPECT_NE(plan.message.find("arm 1 start grasp"), std::string::npos) << plan.message;
  pr.start[0].theta = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(find_in_hand_paths(dmg, pr, PlannerOptions{}, ws).status, Status::kInvalidInput);
  PlannerOptions bad;
  bad.limits.max_force[1] = 0.0;
  try {
    find_in_hand_paths(dmg, pr, bad, ws);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("limits.max_force[1] = 0"), std::string::npos) << e.what();
  }
}

// Independent recomputation of the peak loads of a candidate: lever rule along the sequence.
std::array<double, 2> lever_rule_peaks(const InHandProblem& pr, const InHandCandidate& c) {
  std::array<Vector2, 2> p{pr.start[0].p, pr.start[1].p};
  std::array<double, 2> peak{0.0, 0.0};
  const double weight = pr.f_com.norm();
  const Vector2 com = pr.p_com.head<2>();
  auto check = [&] {
    // f1 = (1 - r1') f_com with r1' the projection of (com - p1) on p2 - p1, eq. (2)-(3).
    const Vector2 pr12 = p[1] - p[0];
    const double r1 = (com - p[0]).dot(pr12) / pr12.squaredNorm();
    const double r2 = (p[1] - com).dot(pr12) / pr12.squaredNorm();
    peak[0] = std::max(peak[0], std::abs(1.0 - r1) * weight);
    peak[1] = std::max(peak[1], std::abs(1.0 - r2) * weight);
  };
  check();
  for (Arm a : c.order) {
    const auto i = static_cast<std::size_t>(detail::arm_index(a));
    for (const ContactWaypoint& w : c.paths[i].waypoints) {
      p[i] = w.p_T;
      check();
    }
  }
  return peak;
}

TEST(InHandPlanner, LoadAwareOrderingRejectsOverloadingSequences) {
  const Dmg& dmg = paper_dmg();
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> x(-0.13, 0.13);
  InHandWorkspace ws;
  int decisive = 0;
  for (int trial = 0; trial < 40 && decisive < 2; ++trial) {
    // A heavy load off-centre; the grasps start on the short edges.
    InHandProblem pr = problem({Vector2(-0.145, 0.0), 0.0}, {Vector2(0.145, 0.0), kPi},
                               Vector2(x(rng), -0.095), Vector2(x(rng), 0.095));
    pr.p_com = Vector3(x(rng) * 0.5, -0.03, 0.0);
    pr.f_com = Vector3(0.0, 0.0, -0.6 * kStandardGravity);
    PlannerOptions paper;
    paper.mode = OrderingMode::kPaper;
    const InHandPlan p = find_in_hand_paths(dmg, pr, paper, ws);
    if (!p.ok()) continue;
    // Independent check of the predicted loads.
    for (const InHandCandidate& c : p.candidates) {
      if (!c.paths_valid) continue;
      const auto peaks = lever_rule_peaks(pr, c);
      EXPECT_NEAR(c.peak_force[0], peaks[0], 1e-9);
      EXPECT_NEAR(c.peak_force[1], peaks[1], 1e-9);
    }
    // A limit between the paper choice's peak and the best candidate's peak.
    const InHandCandidate& paper_choice = p.candidates[static_cast<std::size_t>(p.chosen)];
    const double paper_peak = std::max(paper_choice.peak_force[0], paper_choice.peak_force[1]);
    double best_peak = std::numeric_limits<double>::infinity();
    for (const InHandCandidate& c : p.candidates) {
      if (c.paths_valid) {
        best_peak = std::min(best_peak, std::max(c.peak_force[0], c.peak_force[1]));
      }
    }
    if (paper_peak < best_peak + 0.05) continue;
    PlannerOptions aware;
    aware.limits.max_force = {0.5 * (paper_peak + best_peak), 0.5 * (paper_peak + best_peak)};
    const InHandPlan a = find_in_hand_paths(dmg, pr, aware, ws);
    ASSERT_EQ(a.status, Status::kOk) << a.message;
    EXPECT_NE(a.chosen, p.chosen);
    EXPECT_LE(std::max(a.peak_force[0], a.peak_force[1]), aware.limits.max_force[0]);
    EXPECT_NEAR(std::max(a.peak_force[0], a.peak_force[1]), best_peak, 1e-12);
    // Below every candidate's peak nothing is acceptable.
    aware.limits.max_force = {0.9 * best_peak, 0.9 * best_peak};
    const InHandPlan none = find_in_hand_paths(dmg, pr, aware, ws);
    EXPECT_EQ(none.status, Status::kLimitViolation);
    EXPECT_NE(none.message.find("exceeds the limits"), std::string::npos) << none.message;
    ++decisive;
  }
  EXPECT_EQ(decisive, 2);  // the seeded cases include ones where the orders differ in load
}

}  // namespace
}  // namespace wrench_balancing::planning
