// `wrench_balancing simulate` (the README's main job) on an example scenario: the JSON summary,
// and the files it writes are well-formed (pictures) and consistent (trace).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/cli_runner.hpp"
#include "support/xml_check.hpp"

namespace wrench_balancing {
namespace {

using testing::run_cli;

std::string read_file(const std::string& path) {
  std::ifstream file(path);
  std::stringstream s;
  s << file.rdbuf();
  return s.str();
}

TEST(CliSimulate, RunsAnExampleScenarioAndWritesWellFormedPictures) {
  const std::string out_dir = ::testing::TempDir() + "simulate_out";
  const auto run = run_cli(
      {"simulate", "--scenario",
       std::string(WRENCH_BALANCING_SOURCE_DIR) + "/examples/scenarios/paper_force_balancing.yaml",
       "--out", out_dir, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("outcome"), "balanced") << run.out;
  for (const char* key :
       {"initial_force_error_n", "final_force_error_n", "initial_torque_error_nm",
        "final_torque_error_nm", "max_arm_load_n", "plan_time_ms", "execution_time_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_LT(j.at("final_torque_error_nm").get<double>(),
            j.at("initial_torque_error_nm").get<double>());
  EXPECT_LE(j.at("execution_time_s").get<double>(), 10.0);
  for (const char* picture : {"/top_view.svg", "/errors.svg"}) {
    const std::string svg = read_file(out_dir + picture);
    ASSERT_FALSE(svg.empty()) << picture;
    EXPECT_EQ(testing::xml_problem(svg), "") << picture;
  }
  const std::string trace = read_file(out_dir + "/trace.csv");
  EXPECT_EQ(trace.rfind("t_s,", 0), 0u) << trace.substr(0, 80);
}

}  // namespace
}  // namespace wrench_balancing
