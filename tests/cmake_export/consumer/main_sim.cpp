// Uses the installed simulation component: reads a scenario from YAML (yaml-cpp inside the
// component) and runs a short episode on the mock cell.
#include <cstdio>

#include <wrench_balancing/sim/sim.hpp>

int main() {
  namespace wb = wrench_balancing;
  const wb::scenario::Scenario s = wb::scenario::load_scenario_string(
      "tray: {size: [0.30, 0.20]}\n"
      "objects: [{name: mug, mass: 0.1, height: 0.08, box: {centre: [0.05, 0.03], size: [0.06, "
      "0.06]}}]\n"
      "grasps: {initial: [{p: [-0.13, 0], theta_deg: 0}, {p: [0.13, 0], theta_deg: 180}]}\n",
      "<consumer>");
  wb::sim::EpisodeOptions options;
  options.duration = 1.0;
  const wb::sim::EpisodeResult ep = wb::sim::run_episode(s, options);
  std::printf("consumer_sim: %.1f s simulated on the %s cell, dropped: %s\n", ep.simulated_time,
              ep.backend.c_str(), ep.dropped ? "yes" : "no");
  return !ep.dropped && ep.simulated_time > 0.99 ? 0 : 1;
}
