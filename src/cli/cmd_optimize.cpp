// `wrench_balancing optimize`: solves Problem 1 (eq. 10-11) for a COM and two grasp regions,
// given on the command line or in a scenario file, and prints the answer as one JSON object
// (tray frame T, SI units). Command-line values override the scenario's.

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <wrench_balancing/optimization/balancing_solver.hpp>
#include <wrench_balancing/scenario/scenario.hpp>

#include "command_registry.hpp"
#include "json_util.hpp"

namespace wrench_balancing::cli {
namespace {

struct OptimizeArguments {
  std::string scenario;
  std::vector<double> com, f_com, region1, region2, start1, start2;
  std::optional<double> alpha, beta, gamma, d_min, mass;
  std::string penalty, cost;
  std::optional<int> starts;
  std::optional<unsigned> seed;
  bool certify = false;
  double grid_spacing = optimization::CertificationOptions{}.grid_spacing;
};

optimization::GraspRegion region_from(const std::vector<double>& v, const std::string& flag) {
  if (v.size() != 4) throw UsageError(flag + " needs XMIN YMIN XMAX YMAX");
  for (double x : v) {
    if (!std::isfinite(x)) throw UsageError(flag + " contains a NaN or Inf value");
  }
  if (!(v[2] > v[0]) || !(v[3] > v[1])) {
    throw UsageError(flag + " = " + format_number(v[0]) + " " + format_number(v[1]) + " " +
                     format_number(v[2]) + " " + format_number(v[3]) +
                     ": needs XMAX > XMIN and YMAX > YMIN");
  }
  return optimization::GraspRegion::rectangle(v[0], v[1], v[2], v[3], flag);
}

Vector2 point_from(const std::vector<double>& v, const std::string& flag) {
  if (v.size() != 2) throw UsageError(flag + " needs X Y");
  const Vector2 p(v[0], v[1]);
  if (!p.allFinite()) throw UsageError(flag + " contains a NaN or Inf value");
  return p;
}

Json vector_json(const Vector2& p) { return to_json_array(Vector3(p.x(), p.y(), 0.0)); }

void run_optimize(const OptimizeArguments& args) {
  scenario::Scenario sc;
  if (!args.scenario.empty()) {
    try {
      sc = scenario::load_scenario_file(args.scenario);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  } else {
    sc.tray = model::TrayModel::paper_tray();
    if (args.com.empty()) throw UsageError("--com X Y Z is required without --scenario");
  }
  if (!args.com.empty()) sc.load.com = to_vector3(args.com, "--com");
  if (!args.f_com.empty()) {
    if (args.mass) throw UsageError("give --mass or --f-com, not both");
    sc.load.f_com = to_vector3(args.f_com, "--f-com");
    sc.load.mass.reset();
  }
  if (args.mass) {
    if (!(*args.mass > 0.0))
      throw UsageError("--mass = " + format_number(*args.mass) + ": must be > 0");
    sc.load.mass = *args.mass;
    sc.load.f_com.reset();
  }
  auto& w = sc.balancing.weights;
  if (args.alpha) w.alpha = *args.alpha;
  if (args.beta) w.beta = *args.beta;
  if (args.gamma) w.gamma = *args.gamma;
  if (args.d_min) w.d_min = *args.d_min;
  if (!args.penalty.empty()) {
    w.penalty = args.penalty == "paper" ? optimization::DistancePenalty::kPaper
                                        : optimization::DistancePenalty::kSmooth;
  }
  if (!args.cost.empty()) {
    w.form = args.cost == "wrench" ? optimization::CostForm::kWrench
                                   : optimization::CostForm::kGeometric;
  }
  optimization::BalancingProblem problem = sc.balancing_problem();
  if (args.region1.empty() != args.region2.empty()) {
    throw UsageError("give both --region1 and --region2 (or neither)");
  }
  if (!args.region1.empty()) {
    problem.region1 = region_from(args.region1, "--region1");
    problem.region2 = region_from(args.region2, "--region2");
  }
  optimization::MultiStartOptions ms = sc.multistart_options();
  if (args.starts) ms.random_starts = *args.starts;
  if (args.seed) ms.seed = *args.seed;
  if (args.start1.empty() != args.start2.empty()) {
    throw UsageError("give both --start1 and --start2 (or neither)");
  }
  if (!args.start1.empty()) {
    ms.initial = optimization::GraspPair{point_from(args.start1, "--start1"),
                                         point_from(args.start2, "--start2")};
  }

  const optimization::BalancingResult r = optimization::solve_global(problem, ms);
  Json out;
  out["status"] = std::string(optimization::to_string(r.status));
  out["p1"] = vector_json(r.p1);
  out["p2"] = vector_json(r.p2);
  out["cost"] = r.cost;
  out["cost_terms"] = {
      {"force", r.terms.force}, {"torque", r.terms.torque}, {"distance", r.terms.distance}};
  const model::WrenchModelQuantities& q = r.wrench.quantities;
  const bool defined = r.wrench.ok();
  out["wrench_model"] = std::string(to_string(r.wrench.status));
  out["r1_prime"] = defined ? Json(q.r1_prime) : Json(nullptr);
  out["r2_prime"] = defined ? Json(q.r2_prime) : Json(nullptr);
  out["r_a"] = defined ? to_json_array(q.r_a) : Json(nullptr);
  out["f_e"] = defined ? to_json_array(q.f_e) : Json(nullptr);
  out["tau_e"] = defined ? to_json_array(q.tau_e) : Json(nullptr);
  out["f_e_norm"] = defined ? Json(q.f_e.norm()) : Json(nullptr);
  out["tau_e_norm"] = defined ? Json(q.tau_e.norm()) : Json(nullptr);
  out["weights"] = {{"alpha", problem.weights.alpha},
                    {"beta", problem.weights.beta},
                    {"gamma", problem.weights.gamma},
                    {"d_min", problem.weights.d_min},
                    {"torque_tie_break", sc.balancing.torque_tie_break},
                    {"force_tie_break", sc.balancing.force_tie_break}};
  out["p_com"] = to_json_array(problem.p_com);
  out["f_com"] = to_json_array(problem.f_com);
  out["max_violation"] = r.max_violation;
  out["evaluations"] = r.evaluations;
  out["starts"] = r.starts;
  out["time_us"] = r.time_us;
  if (args.certify) {
    const optimization::Certification c =
        optimization::certify(problem, r, optimization::CertificationOptions{args.grid_spacing});
    out["certification"] = {{"gap", c.gap},
                            {"best_search_cost", c.best_search_cost},
                            {"best_search_p1", vector_json(c.best_search.p1)},
                            {"best_search_p2", vector_json(c.best_search.p2)},
                            {"grid_spacing", args.grid_spacing},
                            {"candidates1", c.candidates1},
                            {"candidates2", c.candidates2},
                            {"time_us", c.time_us}};
  }
  print_json(std::cout, out);
}

void setup_optimize(CLI::App& app) {
  auto args = std::make_shared<OptimizeArguments>();
  app.add_option("--scenario", args->scenario, "scenario file (YAML, docs/scenario.md)")
      ->check(CLI::ExistingFile);
  add_vector3_option(app, "--com", args->com, "load COM on the tray surface, tray frame [m]");
  add_vector3_option(app, "--f-com", args->f_com, "load force at the COM, tray frame [N]");
  app.add_option("--mass", args->mass, "load mass [kg] (f_com = mass * (0, 0, -g))");
  app.add_option("--region1", args->region1, "grasp 1's rectangle (-x side) [m]")
      ->expected(4)
      ->type_name("XMIN YMIN XMAX YMAX");
  app.add_option("--region2", args->region2, "grasp 2's rectangle (+x side) [m]")
      ->expected(4)
      ->type_name("XMIN YMIN XMAX YMAX");
  app.add_option("--alpha", args->alpha, "force weight of eq. (10) (default 10)");
  app.add_option("--beta", args->beta, "torque weight of eq. (10) (default 100)");
  app.add_option("--gamma", args->gamma, "distance-cost weight of eq. (10) (default 1000)");
  app.add_option("--d-min", args->d_min, "grasps closer than this are penalised [m] (0.15)");
  app.add_option("--penalty", args->penalty, "distance cost: smooth (default) or paper (eq. 11)")
      ->check(CLI::IsMember({"smooth", "paper"}));
  app.add_option("--cost", args->cost, "geometric (eq. 10, default) or wrench (eq. 8)")
      ->check(CLI::IsMember({"geometric", "wrench"}));
  app.add_option("--start1", args->start1, "current grasp 1, an extra start [m]")
      ->expected(2)
      ->type_name("X Y");
  app.add_option("--start2", args->start2, "current grasp 2, an extra start [m]")
      ->expected(2)
      ->type_name("X Y");
  app.add_option("--starts", args->starts, "seeded random starts per pair of region pieces")
      ->check(CLI::Range(0, 1000));
  app.add_option("--seed", args->seed, "seed of the random starts");
  app.add_flag("--certify", args->certify, "compare with a dense search and report the gap");
  app.add_option("--grid-spacing", args->grid_spacing, "dense-search grid step [m]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.callback([args] { run_optimize(*args); });
}

const bool kOptimizeRegistered = register_command(
    {"optimize", "Solve Problem 1 (eq. 10-11): balancing grasp points for a COM (JSON out)",
     setup_optimize});

}  // namespace
}  // namespace wrench_balancing::cli
