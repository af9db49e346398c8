// A few seeds of the robustness sweep (sim/sweep.hpp; `wrench_balancing sweep` runs 200): no
// collision, no payload violation, nothing dropped, and every request ends with an outcome and
// a reason.
#include <gtest/gtest.h>

#include <string>

#include <wrench_balancing/sim/sweep.hpp>

namespace wrench_balancing::sim {
namespace {

TEST(Sweep, EpisodesAreDrawnOnTheTrayAndReproducible) {
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const scenario::Scenario a = sweep_scenario(seed);
    const scenario::Scenario b = sweep_scenario(seed);
    ASSERT_GE(a.objects.size(), 1u);
    ASSERT_LE(a.objects.size(), 4u);
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      EXPECT_EQ(a.objects[i].com, b.objects[i].com);
      for (const Vector2& v : a.objects[i].footprint.vertices()) {
        EXPECT_LE(std::abs(v.x()), 0.15);
        EXPECT_LE(std::abs(v.y()), 0.10);
      }
    }
    ASSERT_TRUE(a.robot.X_BT.has_value());
    EXPECT_TRUE(a.robot.X_BT->isApprox(*b.robot.X_BT));
    // Each arm on its side of the tray.
    EXPECT_LE((*a.grasps.initial)[0].p.x(), 0.0);
    EXPECT_GE((*a.grasps.initial)[1].p.x(), 0.0);
  }
}

TEST(Sweep, AFewSeedsWithoutCollisionOrOverload) {
  const SweepSummary sum = run_sweep(1, 4);
  ASSERT_EQ(sum.episodes, 4);
  EXPECT_GE(sum.requests, 4);
  EXPECT_EQ(sum.collisions, 0);
  EXPECT_EQ(sum.payload_violations, 0);
  EXPECT_EQ(sum.dropped, 0);
  for (const SweepEpisode& e : sum.episodes_run) {
    SCOPED_TRACE("seed " + std::to_string(e.seed));
    EXPECT_EQ(e.collisions, 0) << e.last_collision;
    EXPECT_FALSE(e.dropped) << e.failure;
    EXPECT_FALSE(e.request_outcomes.empty());
    for (const std::string& o : e.request_outcomes) {
      EXPECT_EQ(o.find("none"), std::string::npos) << o;
      EXPECT_GT(o.size(), o.find(": ") + 2) << "no reason: " << o;
    }
  }
}

}  // namespace
}  // namespace wrench_balancing::sim
