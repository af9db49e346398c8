#include <wrench_balancing/planning/shortest_path.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include <wrench_balancing/core/angles.hpp>

#include "planning/planning_fixtures.hpp"

namespace wrench_balancing::planning {
namespace {

using testing::kGripper;

const Dmg& coarse_dmg() { return testing::paper_tray_dmg_1cm(); }

std::uint32_t node_near(const Dmg& dmg, const Vector2& p, double theta) {
  std::uint32_t n = 0;
  EXPECT_TRUE(dmg.find_node(p, theta, 0.02, 0.05, n)) << p.transpose();
  return n;
}

// Independent truth: Bellman-Ford over the edge list.
std::vector<double> bellman_ford(const Dmg& dmg, std::uint32_t source) {
  std::vector<double> d(dmg.num_nodes(), std::numeric_limits<double>::infinity());
  d[source] = 0.0;
  for (std::size_t round = 0; round < dmg.num_nodes(); ++round) {
    bool changed = false;
    for (const DmgEdge& e : dmg.edges()) {
      if (d[e.a] + e.length < d[e.b]) {
        d[e.b] = d[e.a] + e.length;
        changed = true;
      }
      if (d[e.b] + e.length < d[e.a]) {
        d[e.a] = d[e.b] + e.length;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return d;
}

// True when the gripper's finger or palm, anywhere along the path, touches the polygon.
bool path_collides(const DmgPath& path, const model::Polygon2& obstacle) {
  for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i) {
    const ContactWaypoint& a = path.waypoints[i];
    const ContactWaypoint& b = path.waypoints[i + 1];
    if ((b.p_T - a.p_T).norm() == 0.0) continue;  // a turn in place
    const Vector2 d = b.p_T - a.p_T;
    for (int s = 0; s <= 4; ++s) {
      const auto fp = gripper_footprint(kGripper, a.p_T + (s / 4.0) * d, a.theta);
      if (fp[0].intersects(obstacle) || fp[1].intersects(obstacle)) return true;
    }
  }
  return false;
}

TEST(ShortestPath, DistancesMatchBellmanFord) {
  const Dmg& dmg = coarse_dmg();
  DijkstraWorkspace ws;
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::uint32_t> pick(
      0, static_cast<std::uint32_t>(dmg.num_nodes() - 1));
  for (int trial = 0; trial < 3; ++trial) {
    const std::uint32_t s = pick(rng);
    shortest_distances(dmg, s, ws);
    const std::vector<double> truth = bellman_ford(dmg, s);
    for (std::uint32_t n = 0; n < dmg.num_nodes(); ++n) {
      ASSERT_NEAR(ws.distance(n), truth[n], 1e-12) << "source " << s << " node " << n;
    }
  }
}

TEST(ShortestPath, GoalDirectedAndPlainDijkstraAgree) {
  const Dmg& dmg = coarse_dmg();
  DijkstraWorkspace ws;
  DmgPath a, b;
  std::mt19937 rng(9);
  std::uniform_int_distribution<std::uint32_t> pick(
      0, static_cast<std::uint32_t>(dmg.num_nodes() - 1));
  PathOptions astar, dijkstra;
  dijkstra.goal_directed = false;
  for (int trial = 0; trial < 30; ++trial) {
    PathQuery q;
    q.start = pick(rng);
    q.goal = pick(rng);
    q.start_theta = dmg.node(q.start).angles.middle();
    q.goal_theta = dmg.node(q.goal).angles.middle();
    ASSERT_EQ(shortest_path(dmg, q, astar, ws, a), Status::kOk);
    ASSERT_EQ(shortest_path(dmg, q, dijkstra, ws, b), Status::kOk);
    EXPECT_NEAR(a.cost, b.cost, 1e-12);
    EXPECT_NEAR(a.length, a.cost, 1e-12);
    EXPECT_EQ(a.nodes.front(), q.start);
    EXPECT_EQ(a.nodes.back(), q.goal);
  }
}

TEST(ShortestPath, AnglesStayInsideEveryIntervalAndTurnTheLeast) {
  const Dmg& dmg = coarse_dmg();
  DijkstraWorkspace ws;
  DmgPath path;
  // Left edge (theta ~ 0) to the bottom edge (theta ~ 90 deg) around the corner.
  PathQuery q;
  q.start = node_near(dmg, Vector2(-0.145, 0.0), 0.0);
  q.goal = node_near(dmg, Vector2(0.0, -0.095), kPi / 2);
  q.start_theta = 0.0;
  q.goal_theta = kPi / 2;
  ASSERT_EQ(shortest_path(dmg, q, PathOptions{}, ws, path), Status::kOk);
  EXPECT_NEAR(path.waypoints.front().theta, 0.0, 1e-12);
  EXPECT_NEAR(path.waypoints.back().theta, kPi / 2, 1e-12);
  // Every waypoint is a configuration the gripper fits in, and consecutive turns are short.
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const ContactWaypoint& w = path.waypoints[i];
    EXPECT_TRUE(dmg.configuration_feasible(w.p_T, w.theta) ||
                dmg.configuration_feasible(w.p_T, w.theta + 1e-9))
        << i << ": " << w.p_T.transpose() << " " << rad_to_deg(w.theta);
    if (i > 0) {
      EXPECT_LE(angular_distance(w.theta, path.waypoints[i - 1].theta), kPi / 2 + 1e-12);
    }
  }
  // The total turn is the 90 deg the corner needs, no more (turn the least).
  EXPECT_NEAR(path.rotation, kPi / 2, 1e-9);
}

TEST(ShortestPath, DetoursAroundAnObject) {
  const Dmg& dmg = coarse_dmg();
  // A box near the middle of the bottom edge: deep fingers would lie across it.
  const model::PlacedObject box =
      model::PlacedObject::box("cup", Vector2(0.0012, -0.0713), 0.03, 0.02, 0.08, 0.2);
  ObstacleSet objects;
  objects.add_object(box);
  PathQuery q;
  q.start = node_near(dmg, Vector2(-0.085, -0.065), kPi / 2);
  q.goal = node_near(dmg, Vector2(0.085, -0.065), kPi / 2);
  q.start_theta = q.goal_theta = kPi / 2;
  DijkstraWorkspace ws;
  DmgPath free_path, detour;
  ASSERT_EQ(shortest_path(dmg, q, PathOptions{}, ws, free_path), Status::kOk);
  EXPECT_TRUE(path_collides(free_path, box.footprint));  // the direct slide would hit it
  q.obstacles = &objects;
  ASSERT_EQ(shortest_path(dmg, q, PathOptions{}, ws, detour), Status::kOk);
  EXPECT_FALSE(path_collides(detour, box.footprint));
  EXPECT_GT(detour.cost, free_path.cost + 0.01);
  EXPECT_EQ(detour.obstacle_crossings, 0u);
  // The workspace is reusable: the same query again gives the same answer.
  DmgPath again;
  ASSERT_EQ(shortest_path(dmg, q, PathOptions{}, ws, again), Status::kOk);
  EXPECT_EQ(again.nodes, detour.nodes);
}

TEST(ShortestPath, StrictModeRemovesAndPenaltyModeCrossesABlockingObstacle) {
  const Dmg& dmg = coarse_dmg();
  // A wide box across the whole bottom band: no slide along the bottom edge passes it.
  ObstacleSet objects;
  objects.add_object(
      model::PlacedObject::box("tray wall", Vector2(0.0, -0.07), 0.02, 0.061, 0.05, 0.1));
  PathQuery q;
  q.start = node_near(dmg, Vector2(-0.065, -0.095), kPi / 2);
  q.goal = node_near(dmg, Vector2(0.065, -0.095), kPi / 2);
  q.start_theta = q.goal_theta = kPi / 2;
  q.obstacles = &objects;
  DijkstraWorkspace ws;
  DmgPath strict, penalized;
  ASSERT_EQ(shortest_path(dmg, q, PathOptions{}, ws, strict), Status::kOk);
  EXPECT_GT(strict.length, 0.4);  // all the way round the tray
  EXPECT_EQ(strict.obstacle_crossings, 0u);
  PathOptions paper;
  paper.policy = ObstaclePolicy::kPenalize;
  paper.penalty_factor = 2.0;  // cheap enough that crossing beats the long way round
  ASSERT_EQ(shortest_path(dmg, q, paper, ws, penalized), Status::kOk);
  EXPECT_GT(penalized.obstacle_crossings, 0u);
  EXPECT_LT(penalized.length, 0.2);
  EXPECT_GT(penalized.cost, penalized.length);
}

TEST(ShortestPath, ReportsNoPathAndInvalidInput) {
  const model::TrayModel tray = testing::walled_paper_tray();
  DmgOptions options;
  options.resolution = 0.01;
  const Dmg dmg = Dmg::build(tray, kGripper, options);
  DijkstraWorkspace ws;
  DmgPath path;
  PathQuery q;
  q.start = node_near(dmg, Vector2(0.0, -0.095), kPi / 2);
  q.goal = node_near(dmg, Vector2(0.0, 0.095), -kPi / 2);
  EXPECT_EQ(shortest_path(dmg, q, PathOptions{}, ws, path), Status::kNoPath);
  EXPECT_EQ(path.status, Status::kNoPath);
  EXPECT_TRUE(path.nodes.empty());
  q.goal = static_cast<std::uint32_t>(dmg.num_nodes());
  EXPECT_EQ(shortest_path(dmg, q, PathOptions{}, ws, path), Status::kInvalidInput);
  q.goal = q.start;
  q.start_theta = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(shortest_path(dmg, q, PathOptions{}, ws, path), Status::kInvalidInput);
  PathOptions bad;
  bad.penalty_factor = 0.5;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(ShortestPath, TurnsWrapThroughZeroTheShortWay) {
  const Dmg& dmg = coarse_dmg();
  // At the left edge A_n straddles 0: from -30 deg to +30 deg the turn is 60 deg, not 300.
  const std::uint32_t n = node_near(dmg, Vector2(-0.145, 0.0), 0.0);
  ASSERT_TRUE(dmg.node(n).angles.contains(deg_to_rad(-30.0)));
  ASSERT_TRUE(dmg.node(n).angles.contains(deg_to_rad(30.0)));
  DijkstraWorkspace ws;
  DmgPath path;
  PathQuery q;
  q.start = q.goal = n;
  q.start_theta = deg_to_rad(-30.0);
  q.goal_theta = deg_to_rad(30.0);
  ASSERT_EQ(shortest_path(dmg, q, PathOptions{}, ws, path), Status::kOk);
  EXPECT_EQ(path.size(), 1u);
  EXPECT_NEAR(path.rotation, deg_to_rad(60.0), 1e-12);
  EXPECT_NEAR(path.waypoints.back().theta, deg_to_rad(30.0), 1e-12);
}

}  // namespace
}  // namespace wrench_balancing::planning
