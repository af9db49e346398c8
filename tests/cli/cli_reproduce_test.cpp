// `wrench_balancing reproduce` on the mock (issue 13's done-when): every run of the paper's three
// series is executed and ends balanced, nothing collides or drops, and a random start that the
// planner may not plan from is drawn again and counted rather than reported as a run.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "cli/cli_runner.hpp"

namespace wrench_balancing {
namespace {

using testing::run_cli;

TEST(CliReproduce, EveryRunOfThePapersSeriesIsExecutedOnTheMock) {
  const auto run = run_cli({"reproduce", "--json", "--no-files"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto series = nlohmann::json::parse(run.out);
  ASSERT_EQ(series.size(), 3u);
  int redrawn = 0;
  for (const auto& s : series) {
    SCOPED_TRACE(s["series"].get<std::string>());
    EXPECT_EQ(s["failures"].get<int>(), 0);
    EXPECT_EQ(s["not_executed"].get<int>(), 0) << s["runs_not_balanced"];
    EXPECT_EQ(s["balanced"].get<int>(), s["runs"].get<int>());
    EXPECT_EQ(s["collisions"].get<int>(), 0);
    EXPECT_EQ(s["dropped"].get<int>(), 0);
    redrawn += s["redrawn"].get<int>();
  }
  // The series' errors fall as the paper's do (Sec. IV): force, torque, and both.
  EXPECT_LT(series[0]["mean_final_force_error_n"].get<double>(),
            0.1 * series[0]["mean_initial_force_error_n"].get<double>());
  EXPECT_LE(series[1]["mean_final_torque_error_nm"].get<double>(), 0.025);
  EXPECT_LT(series[2]["mean_final_force_error_n"].get<double>(),
            series[2]["mean_initial_force_error_n"].get<double>());
  EXPECT_LT(series[2]["mean_final_torque_error_nm"].get<double>(),
            series[2]["mean_initial_torque_error_nm"].get<double>());
  // Seed 2017 of the "both" series starts with arm 1 at 2.57 N of its 2.65 N limit, beyond the
  // planner's 95 %: it is drawn again.
  EXPECT_GE(redrawn, 1);
}

}  // namespace
}  // namespace wrench_balancing
