// `wrench_balancing optimize`: runs the real binary and checks its JSON against the paper's
// formulas recomputed here, the regions, and the error paths (exit code 2, message on stderr).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/cli_runner.hpp"

namespace wrench_balancing {
namespace {

using testing::run_cli;

const std::string kScenarios = std::string(WRENCH_BALANCING_SOURCE_DIR) + "/examples/scenarios/";

TEST(CliOptimize, BalancesAComBetweenTwoRectanglesAndCertifies) {
  const auto run = run_cli({"optimize", "--com", "0.03", "0.02", "0", "--region1", "-0.15", "-0.1",
                            "-0.05", "0.1", "--region2", "0.05", "-0.1", "0.15", "0.1", "--certify",
                            "--grid-spacing", "0.02"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  for (const char* key : {"status", "p1", "p2", "cost", "r1_prime", "r2_prime", "r_a", "f_e",
                          "tau_e", "f_e_norm", "tau_e_norm", "evaluations", "time_us"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["status"], "converged");
  const double x1 = j["p1"][0], y1 = j["p1"][1], x2 = j["p2"][0], y2 = j["p2"][1];
  EXPECT_TRUE(x1 >= -0.15 - 1e-9 && x1 <= -0.05 + 1e-9 && y1 >= -0.1 - 1e-9 && y1 <= 0.1 + 1e-9);
  EXPECT_TRUE(x2 >= 0.05 - 1e-9 && x2 <= 0.15 + 1e-9 && y2 >= -0.1 - 1e-9 && y2 <= 0.1 + 1e-9);
  // eq. (1), (3), (5) recomputed here: r'_1 = (c - p1).(p2 - p1) / |p2 - p1|^2.
  const double dx = x2 - x1, dy = y2 - y1, s = dx * dx + dy * dy;
  const double r1 = ((0.03 - x1) * dx + (0.02 - y1) * dy) / s;
  EXPECT_NEAR(j["r1_prime"].get<double>(), r1, 1e-12);
  EXPECT_NEAR(j["r1_prime"].get<double>() + j["r2_prime"].get<double>(), 1.0, 1e-12);
  const double rax = 0.03 - (r1 * x2 + (1 - r1) * x1), ray = 0.02 - (r1 * y2 + (1 - r1) * y1);
  EXPECT_NEAR(j["r_a"][0].get<double>(), rax, 1e-12);
  EXPECT_NEAR(j["r_a"][1].get<double>(), ray, 1e-12);
  EXPECT_LT(std::hypot(rax, ray), 1e-5);  // balanced: the COM is on the grasp line ...
  EXPECT_NEAR(r1, 0.5, 1e-5);             // ... half-way between the grasps
  EXPECT_GE(std::sqrt(s), 0.15 - 1e-6);   // and d_min apart
  ASSERT_TRUE(j.contains("certification"));
  EXPECT_LE(j["certification"]["gap"].get<double>(), 1e-9);
}

TEST(CliOptimize, SolvesEveryExampleScenario) {
  for (const char* name :
       {"paper_force_balancing.yaml", "paper_torque_balancing.yaml", "paper_both.yaml"}) {
    const auto run = run_cli({"optimize", "--scenario", kScenarios + name});
    ASSERT_EQ(run.exit_code, 0) << name << ": " << run.err;
    const auto j = nlohmann::json::parse(run.out);
    EXPECT_EQ(j["status"], "converged") << name;
  }
  // Force balancing (beta = 0): f_e vanishes; each grasp on its side of the tray.
  const auto run = run_cli({"optimize", "--scenario", kScenarios + "paper_force_balancing.yaml"});
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_LT(j["f_e_norm"].get<double>(), 1e-4);
  EXPECT_LE(j["p1"][0].get<double>(), 1e-9);
  EXPECT_GE(j["p2"][0].get<double>(), -1e-9);
}

TEST(CliOptimize, CommandLineOverridesTheScenario) {
  const auto run = run_cli({"optimize", "--scenario", kScenarios + "paper_both.yaml", "--com",
                            "-0.02", "0.01", "0", "--alpha", "0", "--beta", "100"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_DOUBLE_EQ(j["p_com"][0].get<double>(), -0.02);
  EXPECT_LT(j["tau_e_norm"].get<double>(), 1e-4);
  EXPECT_DOUBLE_EQ(j["cost_terms"]["force"].get<double>(), 0.0);  // alpha = 0
}

TEST(CliOptimize, BadInputExitsWithTwoAndNamesTheProblem) {
  struct Case {
    std::vector<std::string> args;
    std::string words;
  };
  const std::string bad_file = ::testing::TempDir() + "wb_bad_scenario.yaml";
  {
    std::ofstream f(bad_file);
    f << "tray: {}\nbalancing:\n  alhpa: 1\n";
  }
  const Case cases[] = {
      {{"optimize", "--com", "0", "0", "0", "--alpha", "0", "--beta", "0"}, "alpha + beta = 0"},
      {{"optimize", "--com", "0", "0", "0", "--gamma", "-1"}, "gamma = -1"},
      {{"optimize", "--com", "0", "0", "0", "--region1", "0", "0", "-1", "1", "--region2", "0.1",
        "0", "0.2", "1"},
       "--region1"},
      {{"optimize", "--com", "0", "0", "0", "--region1", "-0.1", "0", "0", "0.1"}, "--region2"},
      {{"optimize", "--alpha", "1"}, "--com"},
      {{"optimize", "--com", "nan", "0", "0"}, "--com"},
      {{"optimize", "--scenario", bad_file}, "balancing.alhpa (line 3"},
  };
  for (const Case& c : cases) {
    const auto run = run_cli(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.words << "\n" << run.out;
    EXPECT_NE(run.err.find(c.words), std::string::npos) << run.err;
  }
  std::remove(bad_file.c_str());
}

}  // namespace
}  // namespace wrench_balancing
