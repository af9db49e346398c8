// Fuzzes scenario::load_scenario_string(), the reader of the user's YAML scenario files, and the
// derived problems every tool builds from a loaded scenario. Checks (docs/fuzzing.md):
// - a bad file raises scenario::ScenarioError, the documented error (the only exception caught
//   here: anything else escaping is a bug in the loader and ends the run);
// - a scenario that loads yields a valid Problem 1: balancing_problem() and its validate() do not
//   throw, the resolved load is finite, and dmg_options() and multistart_options() work.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <wrench_balancing/scenario/scenario.hpp>

#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace scenario = wrench_balancing::scenario;
  const std::string text(reinterpret_cast<const char*>(data), size);
  scenario::Scenario s;
  try {
    s = scenario::load_scenario_string(text, "fuzz.yaml");
  } catch (const scenario::ScenarioError& e) {
    WB_FUZZ_CHECK(std::string(e.what()).find("fuzz.yaml") != std::string::npos,
                  "a ScenarioError that does not name the source");
    return 0;
  }
  const wrench_balancing::optimization::BalancingProblem problem = s.balancing_problem();
  problem.validate();
  WB_FUZZ_CHECK(problem.p_com.allFinite() && problem.f_com.allFinite(),
                "a loaded scenario with a non-finite load");
  const wrench_balancing::planning::DmgOptions dmg = s.dmg_options();
  WB_FUZZ_CHECK(dmg.angle_samples >= 4, "fewer than 4 DMG angle samples");
  static_cast<void>(s.multistart_options());
  return 0;
}
