// The tool's error tiers (src/cli/exit_code.hpp): bad input exits 2 with its message, an internal
// failure exits 1 with a message that says it is a bug and how to report it.
#include "cli/exit_code.hpp"

#include <gtest/gtest.h>

#include <exception>
#include <new>
#include <stdexcept>
#include <string>

#include <wrench_balancing/scenario/scenario.hpp>

#include "cli/cli_runner.hpp"

namespace wrench_balancing::cli {
namespace {

template <typename Exception>
ErrorReport report_of(const Exception& e) {
  return report_exception(std::make_exception_ptr(e));
}

bool says_bug(const ErrorReport& r) {
  return r.message.find("internal error") != std::string::npos &&
         r.message.find("bug") != std::string::npos &&
         r.message.find("report") != std::string::npos;
}

TEST(ExitCode, BadInputExitsTwoWithItsMessage) {
  for (const ErrorReport& r :
       {report_of(UsageError("--mass = -1: must be > 0")),
        report_of(std::invalid_argument("--mass = -1: must be > 0")),
        report_of(scenario::ScenarioError("--mass = -1: must be > 0", "load.mass", 3, 9))}) {
    EXPECT_EQ(r.exit_code, kExitBadInput);
    EXPECT_EQ(r.message, "error: --mass = -1: must be > 0\n");
    EXPECT_FALSE(says_bug(r)) << r.message;
  }
}

TEST(ExitCode, InternalFailuresExitOneAndSayItIsABug) {
  for (const ErrorReport& r :
       {report_of(std::logic_error("broken invariant")), report_of(std::out_of_range("index 7")),
        report_of(std::length_error("vector too long")),
        report_of(std::runtime_error("nlopt failure")), report_of(std::bad_alloc()),
        report_exception(std::make_exception_ptr(42))}) {
    EXPECT_EQ(r.exit_code, kExitInternalError) << r.message;
    EXPECT_TRUE(says_bug(r)) << r.message;
    EXPECT_EQ(r.message.rfind("internal error: ", 0), 0u) << r.message;
  }
  EXPECT_NE(report_of(std::out_of_range("index 7")).message.find("index 7"), std::string::npos);
  EXPECT_NE(report_of(std::bad_alloc()).message.find("out of memory"), std::string::npos);
}

TEST(ExitCode, TheToolAnswersBadInputWithTwo) {
  const testing::CliRun usage = testing::run_cli({"optimize", "--mass=-1", "--com", "0", "0", "0"});
  EXPECT_EQ(usage.exit_code, kExitBadInput) << usage.err;
  EXPECT_NE(usage.err.find("error: "), std::string::npos) << usage.err;
  EXPECT_EQ(usage.err.find("internal error"), std::string::npos) << usage.err;
  const testing::CliRun parse = testing::run_cli({"no-such-command"});
  EXPECT_EQ(parse.exit_code, kExitBadInput) << parse.err;
}

}  // namespace
}  // namespace wrench_balancing::cli
