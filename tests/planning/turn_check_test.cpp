// Turns in place against the query's obstacles: DmgPath::blocked_turns counts the turns during
// which the gripper touches an obstacle. Independent truth: the gripper's footprint polygons
// intersected with the obstacle polygons at every angle sample the turn passes.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/planning/shortest_path.hpp>

#include "planning/planning_fixtures.hpp"

namespace wrench_balancing::planning {
namespace {

using testing::kGripper;

// Turns of a path: maximal runs of waypoints at one contact point. For each, true when the
// footprint at an angle sample on the turn's arc meets an obstacle polygon.
std::vector<bool> brute_force_turns(const Dmg& dmg, const DmgPath& path,
                                    const std::vector<model::Polygon2>& obstacles) {
  std::vector<bool> turns;
  const auto K = static_cast<std::uint32_t>(dmg.options().angle_samples);
  const auto& w = path.waypoints;
  for (std::size_t i = 0; i + 1 < w.size();) {
    if ((w[i + 1].p_T - w[i].p_T).norm() > 0.0) {
      ++i;
      continue;
    }
    bool hit = false;
    std::size_t j = i;
    for (; j + 1 < w.size() && (w[j + 1].p_T - w[j].p_T).norm() == 0.0; ++j) {
      const double from = w[j].theta;
      const double step = angle_difference(w[j + 1].theta, from);  // each step is <= pi/2
      for (std::uint32_t k = 0; k < K && !hit; ++k) {
        const double a = dmg.sample_angle(k);
        double along = step > 0.0 ? wrap_angle_positive(a - from) : wrap_angle_positive(from - a);
        if (std::min(along, kTwoPi - along) <= 1e-9) along = 0.0;
        if (along > std::abs(step) + 1e-9) continue;
        for (const model::Polygon2& fp : gripper_footprint(kGripper, w[i].p_T, a)) {
          for (const model::Polygon2& o : obstacles) hit = hit || fp.intersects(o);
        }
      }
    }
    turns.push_back(hit);
    i = j;
  }
  return turns;
}

TEST(TurnCheck, BlockedTurnsMatchFootprintIntersections) {
  const Dmg& dmg = testing::paper_tray_dmg_1cm();
  std::mt19937 rng(404);
  std::uniform_int_distribution<std::uint32_t> pick(
      0, static_cast<std::uint32_t>(dmg.num_nodes() - 1));
  std::uniform_real_distribution<double> size(0.01, 0.05), yaw(0.0, kPi), offset(-0.08, 0.08);
  DijkstraWorkspace ws;
  DmgPath path;
  int turns = 0, blocked = 0;
  for (int trial = 0; trial < 150; ++trial) {
    PathQuery q;
    q.start = pick(rng);
    q.goal = pick(rng);
    q.start_theta = dmg.node(q.start).angles.middle();
    q.goal_theta = dmg.node(q.goal).angles.middle() + 1.0;  // forces a turn at the goal
    // A box near the path's end: turns there often sweep into it.
    const Vector2 c = dmg.node(q.goal).p + Vector2(offset(rng), offset(rng));
    const std::vector<model::Polygon2> boxes{
        model::Polygon2::oriented_rectangle(c, size(rng), size(rng), yaw(rng), "box")};
    ObstacleSet obstacles;
    obstacles.add("box", ObstacleKind::kObject, boxes[0]);
    q.obstacles = &obstacles;
    PathOptions options;
    options.policy = ObstaclePolicy::kPenalize;  // keep paths through the box: more turns near it
    if (shortest_path(dmg, q, options, ws, path) != Status::kOk) continue;
    const std::vector<bool> truth = brute_force_turns(dmg, path, boxes);
    std::size_t expected = 0;
    for (bool t : truth) expected += t ? 1u : 0u;
    EXPECT_EQ(path.blocked_turns, expected) << "trial " << trial;
    // The first blocked turn's node is named, for a replan without it.
    if (expected == 0) {
      EXPECT_EQ(path.blocked_turn_node, DmgPath::kNoNode);
    } else {
      ASSERT_NE(path.blocked_turn_node, DmgPath::kNoNode);
      const Vector2& p = dmg.node(path.blocked_turn_node).p;
      bool turns_there = false;
      for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
        turns_there = turns_there || ((path.waypoints[i].p_T - p).norm() < 1e-12 &&
                                      (path.waypoints[i - 1].p_T - p).norm() < 1e-12);
      }
      EXPECT_TRUE(turns_there) << "trial " << trial;
    }
    turns += static_cast<int>(truth.size());
    blocked += static_cast<int>(expected);
  }
  EXPECT_GT(blocked, 10);  // both outcomes occur: the comparison is not vacuous
  EXPECT_GT(turns - blocked, 10);
}

TEST(TurnCheck, NoObstaclesNoBlockedTurns) {
  const Dmg& dmg = testing::paper_tray_dmg_1cm();
  DijkstraWorkspace ws;
  DmgPath path;
  std::uint32_t start = 0, goal = 0;
  ASSERT_TRUE(dmg.find_node(Vector2(-0.145, 0.0), 0.0, 0.02, 0.05, start));
  ASSERT_TRUE(dmg.find_node(Vector2(0.0, -0.095), kPi / 2, 0.02, 0.05, goal));
  PathQuery q;
  q.start = start;
  q.goal = goal;
  q.start_theta = 0.0;
  q.goal_theta = kPi / 2;
  ASSERT_EQ(shortest_path(dmg, q, PathOptions{}, ws, path), Status::kOk);
  EXPECT_GT(path.rotation, 1.0);  // it turns about 90 degrees on the way
  EXPECT_EQ(path.blocked_turns, 0u);
}

}  // namespace
}  // namespace wrench_balancing::planning
