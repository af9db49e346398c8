#include <gtest/gtest.h>

#include <random>

#include <nlohmann/json.hpp>

#include <wrench_balancing/model/wrench_model.hpp>

#include "cli/cli_runner.hpp"

namespace wrench_balancing {
namespace {

using testing::run_cli;

std::vector<std::string> model_args(const Vector3& p1, const Vector3& p2, const Vector3& c,
                                    const Vector3& f) {
  std::vector<std::string> args{"model"};
  auto add = [&args](const std::string& flag, const Vector3& v) {
    args.push_back(flag);
    for (int i = 0; i < 3; ++i) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", v(i));
      args.emplace_back(buf);
    }
  };
  add("--p1", p1);
  add("--p2", p2);
  add("--com", c);
  add("--f-com", f);
  return args;
}

double relative_error(const nlohmann::json& array, const Vector3& expected) {
  const Vector3 got(array.at(0).get<double>(), array.at(1).get<double>(),
                    array.at(2).get<double>());
  return (got - expected).norm() / std::max(1e-300, expected.norm());
}

TEST(CliModel, AgreesWithTheEquationsOnRandomInputs) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int i = 0; i < 20; ++i) {
    const Vector3 p1(u(rng), u(rng), 0), p2(u(rng) + 0.5, u(rng), 0), c(u(rng), u(rng), 0);
    const Vector3 f(u(rng), u(rng), -5.0);
    const auto run = run_cli(model_args(p1, p2, c, f));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    const model::WrenchModelQuantities q = model::evaluate(p1, p2, c, f).quantities;
    // Independent of the library: recompute from the paper's formulas here.
    const Vector3 p_r = p2 - p1;
    const double r1p = (c - p1).dot(p_r) / p_r.squaredNorm();
    const double r2p = (p2 - c).dot(p_r) / p_r.squaredNorm();
    const Vector3 r_a = c - (r1p * p2 + r2p * p1);
    EXPECT_NEAR(json["r1_prime"].get<double>(), r1p, 1e-12 * std::abs(r1p) + 1e-15);
    EXPECT_NEAR(json["r2_prime"].get<double>(), r2p, 1e-12 * std::abs(r2p) + 1e-15);
    EXPECT_LT(relative_error(json["r1"], c - p1), 1e-12);
    EXPECT_LT(relative_error(json["r2"], p2 - c), 1e-12);
    EXPECT_LT(relative_error(json["p_r"], p_r), 1e-12);
    EXPECT_LT(relative_error(json["f1"], (1 - r1p) * f), 1e-12);
    EXPECT_LT(relative_error(json["f2"], (1 - r2p) * f), 1e-12);
    EXPECT_LT(relative_error(json["r_a"], r_a), 1e-12);
    EXPECT_LT(relative_error(json["tau1"], r_a.cross(f)), 1e-12);
    EXPECT_LT(relative_error(json["tau2"], r_a.cross(f)), 1e-12);
    EXPECT_LT(relative_error(json["f_e"], (r1p - r2p) * f), 1e-12);
    EXPECT_LT(relative_error(json["tau_e"], q.tau_e), 1e-12);
    EXPECT_EQ(json["balanced"].get<bool>(), false);
  }
}

TEST(CliModel, ReportsBalancedConfiguration) {
  const auto run = run_cli(
      model_args(Vector3(-0.1, 0, 0), Vector3(0.1, 0, 0), Vector3::Zero(), Vector3(0, 0, -2)));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(nlohmann::json::parse(run.out)["balanced"].get<bool>());
}

TEST(CliModel, CoincidentGraspsExitWithCodeTwoAndExplain) {
  const auto run = run_cli(
      model_args(Vector3(0.1, 0, 0), Vector3(0.1, 0, 0), Vector3::Zero(), Vector3(0, 0, -2)));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(run.out.empty());
  EXPECT_NE(run.err.find("--p1 and --p2"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("p_r"), std::string::npos) << run.err;
}

TEST(CliModel, NanInputExitsWithCodeTwoNamingTheOption) {
  auto args =
      model_args(Vector3(-0.1, 0, 0), Vector3(0.1, 0, 0), Vector3::Zero(), Vector3(0, 0, -2));
  args[10] = "nan";  // --com X
  const auto run = run_cli(args);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--com"), std::string::npos) << run.err;
}

TEST(CliModel, MissingOrMalformedOptionExitsWithCodeTwo) {
  const auto missing = run_cli({"model", "--p1", "0", "0", "0"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("--p2"), std::string::npos) << missing.err;
  const auto malformed = run_cli({"model", "--p1", "0", "zero", "0", "--p2", "1", "0", "0", "--com",
                                  "0", "0", "0", "--f-com", "0", "0", "-1"});
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_NE(malformed.err.find("--p1"), std::string::npos) << malformed.err;
  const auto unknown = run_cli({"frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
}

TEST(CliModel, HelpAndVersionExitWithZero) {
  EXPECT_EQ(run_cli({"--help"}).exit_code, 0);
  const auto version = run_cli({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("0.1.0"), std::string::npos);
}

}  // namespace
}  // namespace wrench_balancing
