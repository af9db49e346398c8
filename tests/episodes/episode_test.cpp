// Episodes from scenario files: automatic re-balancing when the COM moves mid-run.
#include <wrench_balancing/sim/episode.hpp>

#include <gtest/gtest.h>

namespace wrench_balancing::sim {
namespace {

using pipeline::BalanceOutcome;
using pipeline::EventKind;

constexpr const char* kScenario = R"(
tray: {size: [0.30, 0.20], thickness: 0.002, mass: 0.186}
objects:
  - {name: mug, mass: 0.150, height: 0.09, box: {centre: [0.06, 0.055], size: [0.08, 0.08]}}
balancing: {alpha: 10, beta: 100, regions: {preset: sides, exclude_edges: [0]}}
estimation: {observation_noise: 0.0001, process_noise: 0.00000001}
simulation:
  seed: 3
  duration_s: 22
  force_noise: 0.02
  torque_noise: 0.002
  events:
    - {t: 10.0, add: {name: apple, mass: 0.060, height: 0.07, box: {centre: [0.04, -0.05], size: [0.07, 0.07]}}}
)";

TEST(Episode, AComChangeMidRunTriggersRebalancingByItself) {
  const scenario::Scenario s = scenario::load_scenario_string(kScenario, "<test>");
  const EpisodeResult ep = run_episode(s);
  ASSERT_FALSE(ep.dropped) << ep.final_truth.failure;
  ASSERT_EQ(ep.requests.size(), 2u) << to_string(ep.outcome);
  // The second request was not asked for: it follows the detected COM change.
  std::size_t changes_after_event = 0;
  for (const auto& e : ep.events) {
    if (e.kind == EventKind::kComChange && e.t >= 10.0) ++changes_after_event;
  }
  EXPECT_GE(changes_after_event, 1u);
  EXPECT_GT(ep.requests[1].report.request_time, 10.0);
  EXPECT_LT(ep.requests[1].report.request_time, 11.0);  // detected within a second
  EXPECT_EQ(ep.requests[0].report.outcome, BalanceOutcome::kBalanced);
  EXPECT_EQ(ep.requests[1].report.outcome, BalanceOutcome::kBalanced)
      << ep.requests[1].report.reason << " " << ep.requests[1].plan_message;
  // Both moves lowered the true torque about the grasp line.
  EXPECT_LT(ep.final_truth.wrenches.tau_e.norm(), 0.01);
}

}  // namespace
}  // namespace wrench_balancing::sim
