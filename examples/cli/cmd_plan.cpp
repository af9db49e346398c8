// `wrench_balancing plan`: builds the tray's Dexterous Manipulation Graph, takes the target grasps
// (from --target1/--target2, or by solving Problem 1 for the scenario's load), runs Algorithm 1
// and prints the plan as one JSON object (tray frame T, SI units). Optionally writes an SVG top
// view (--svg) and the DMG itself as JSON (--export-dmg).

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/io/dmg_svg.hpp>
#include <wrench_balancing/optimization/balancing_solver.hpp>
#include <wrench_balancing/planning/dmg.hpp>
#include <wrench_balancing/planning/in_hand_planner.hpp>
#include <wrench_balancing/scenario/scenario.hpp>

#include "command_registry.hpp"
#include "json_util.hpp"

namespace wrench_balancing::cli {
namespace {

struct PlanArguments {
  std::string scenario;
  std::string svg;
  std::string export_dmg;
  std::vector<double> target1, target2;
  std::string ordering;  // overrides planning.ordering
  std::string measure = "size";
  double carried_force = 0.0;
  double clearance = 0.0;
};

Json point_json(const Vector2& p) { return Json::array({p.x(), p.y()}); }

Json interval_json(const planning::AngleInterval& a) {
  return Json{{"start", a.start}, {"width", a.width}};
}

/// The DMG as JSON: units, discretisation, nodes, edges, components.
Json dmg_json(const planning::Dmg& dmg) {
  Json out;
  out["units"] = {{"length", "m"}, {"angle", "rad"}};
  out["resolution"] = dmg.options().resolution;
  out["angle_samples"] = dmg.options().angle_samples;
  out["angle_step"] = kTwoPi / static_cast<double>(dmg.options().angle_samples);
  Json nodes = Json::array();
  for (std::uint32_t n = 0; n < dmg.num_nodes(); ++n) {
    const planning::DmgNode& node = dmg.node(n);
    nodes.push_back({{"id", n},
                     {"p", point_json(node.p)},
                     {"angles", interval_json(node.angles)},
                     {"component", node.component}});
  }
  Json edges = Json::array();
  for (std::uint32_t e = 0; e < dmg.num_edges(); ++e) {
    const planning::DmgEdge& edge = dmg.edge(e);
    edges.push_back({{"id", e},
                     {"a", edge.a},
                     {"b", edge.b},
                     {"length", edge.length},
                     {"sweep", interval_json(edge.sweep)}});
  }
  Json components = Json::array();
  for (std::size_t c = 0; c < dmg.num_components(); ++c) {
    components.push_back({{"id", c}, {"nodes", dmg.component_sizes()[c]}});
  }
  out["nodes"] = std::move(nodes);
  out["edges"] = std::move(edges);
  out["components"] = std::move(components);
  return out;
}

Json path_json(const planning::DmgPath& path, const planning::ContactPath& contact) {
  Json positions = Json::array(), angles = Json::array();
  for (const auto& w : contact) {
    positions.push_back(point_json(w.p_T));
    angles.push_back(w.theta);
  }
  Json out;
  out["nodes"] = path.nodes;
  out["positions"] = std::move(positions);
  out["angles"] = std::move(angles);
  out["size"] = path.size();
  out["length"] = path.length;
  out["rotation"] = path.rotation;
  out["cost"] = path.cost;
  out["obstacle_crossings"] = path.obstacle_crossings;
  return out;
}

Vector2 point_option(const std::vector<double>& v, const std::string& flag) {
  if (v.size() != 2) throw UsageError(flag + " needs X Y");
  const Vector2 p(v[0], v[1]);
  if (!p.allFinite()) throw UsageError(flag + " contains a NaN or Inf value");
  return p;
}

void run_plan(const PlanArguments& args) {
  scenario::Scenario sc;
  try {
    sc = scenario::load_scenario_file(args.scenario);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  // DMG.
  planning::DmgOptions dmg_options;
  dmg_options.resolution = sc.planning.resolution;
  if (!(sc.planning.angle_resolution > 0.0)) {
    throw UsageError("planning.angle_resolution = " + format_number(sc.planning.angle_resolution) +
                     ": must be > 0");
  }
  dmg_options.angle_samples =
      static_cast<std::size_t>(std::lround(kTwoPi / sc.planning.angle_resolution));
  const auto t0 = std::chrono::steady_clock::now();
  const planning::Dmg dmg = planning::Dmg::build(sc.tray, sc.gripper, dmg_options);
  const auto t1 = std::chrono::steady_clock::now();

  // Planner options from the scenario and the command line.
  planning::PlannerOptions options;
  const std::string ordering = args.ordering.empty() ? sc.planning.ordering : args.ordering;
  if (ordering == "paper") {
    options.mode = planning::OrderingMode::kPaper;
  } else if (ordering == "load_aware") {
    options.mode = planning::OrderingMode::kLoadAware;
  } else {
    throw UsageError("planning.ordering = '" + ordering + "': expected 'paper' or 'load_aware'");
  }
  options.measure =
      args.measure == "cost" ? planning::PathMeasure::kCost : planning::PathMeasure::kNodeCount;
  options.path.policy = sc.planning.strict_obstacles ? planning::ObstaclePolicy::kRemove
                                                     : planning::ObstaclePolicy::kPenalize;
  options.path.penalty_factor = sc.planning.obstacle_cost;
  options.gripper_clearance = args.clearance;
  const double payload_force = sc.robot.payload * kStandardGravity;
  options.limits.max_force = {payload_force, payload_force};
  options.limits.carried_force = {args.carried_force, args.carried_force};

  // The problem: initial grasps, targets, objects, load.
  planning::InHandProblem problem;
  if (sc.grasps.initial) {
    for (std::size_t i = 0; i < 2; ++i) {
      problem.start[i] = {(*sc.grasps.initial)[i].p, (*sc.grasps.initial)[i].theta};
    }
  } else {
    throw UsageError(sc.source + ": grasps.initial is required by `plan` (the current grasps)");
  }
  const model::TrayLoad load = sc.resolved_load();
  problem.p_com = load.p_com;
  problem.f_com = load.f_com;
  std::string target_source;
  if (!args.target1.empty() || !args.target2.empty()) {
    if (args.target1.empty() || args.target2.empty()) {
      throw UsageError("give both --target1 and --target2 (or neither)");
    }
    problem.targets = {point_option(args.target1, "--target1"),
                       point_option(args.target2, "--target2")};
    target_source = "command line";
  } else {
    const optimization::BalancingResult r =
        optimization::solve_global(sc.balancing_problem(), sc.multistart_options());
    // Whatever the status the answer is feasible; only a solver failure leaves no usable pair.
    if (r.status == optimization::OptimizationStatus::kSolverFailure) {
      throw UsageError("the optimiser found no target grasps: " +
                       std::string(optimization::to_string(r.status)));
    }
    problem.targets = {r.p1, r.p2};
    target_source = "optimizer (" + std::string(optimization::to_string(r.status)) + ")";
  }
  planning::ObstacleSet objects;
  objects.add_objects(sc.objects);
  problem.objects = &objects;

  planning::InHandWorkspace ws;
  const auto t2 = std::chrono::steady_clock::now();
  const planning::InHandPlan plan = planning::find_in_hand_paths(dmg, problem, options, ws);
  const auto t3 = std::chrono::steady_clock::now();

  Json out;
  out["status"] = std::string(to_string(plan.status));
  if (plan.status != Status::kOk) out["message"] = plan.message;
  out["ordering"] = ordering;
  out["measure"] = options.measure == planning::PathMeasure::kCost ? "cost" : "size";
  out["targets"] = {{"source", target_source},
                    {"p1_star", point_json(problem.targets[0])},
                    {"p2_star", point_json(problem.targets[1])}};
  if (plan.status == Status::kOk) {
    out["order"] = Json::array({plan.order[0] == planning::Arm::kFirst ? 1 : 2,
                                plan.order[1] == planning::Arm::kFirst ? 1 : 2});
    out["swapped_targets"] = plan.swapped_targets;
    Json grippers = Json::array();
    for (std::size_t i = 0; i < 2; ++i) {
      Json g;
      g["arm"] = i + 1;
      g["start"] = {{"p", point_json(problem.start[i].p)}, {"theta", plan.starts[i].theta}};
      g["goal"] = {{"p", point_json(plan.contact_paths[i].back().p_T)},
                   {"theta", plan.goals[i].theta},
                   {"node", plan.goals[i].node}};
      g["path"] = path_json(plan.paths[i], plan.contact_paths[i]);
      if (options.mode == planning::OrderingMode::kLoadAware) {
        g["peak_load"] = plan.peak_force[i];
        g["peak_torque"] = plan.peak_torque[i];
        g["load_limit"] = options.limits.max_force[i];
      }
      grippers.push_back(std::move(g));
    }
    out["grippers"] = std::move(grippers);
  }
  Json candidates = Json::array();
  for (const planning::InHandCandidate& c : plan.candidates) {
    Json legs = Json::array();
    for (planning::Arm a : c.order) {
      const std::size_t i = a == planning::Arm::kFirst ? 0 : 1;
      legs.push_back({{"arm", i + 1},
                      {"status", std::string(to_string(c.paths[i].status))},
                      {"size", c.paths[i].size()},
                      {"cost", c.paths[i].cost}});
    }
    Json j;
    j["swapped_targets"] = c.swapped_targets;
    j["order"] = Json::array(
        {c.order[0] == planning::Arm::kFirst ? 1 : 2, c.order[1] == planning::Arm::kFirst ? 1 : 2});
    j["valid"] = c.paths_valid;
    j["measure"] = c.paths_valid ? Json(c.measure) : Json(nullptr);
    j["legs"] = std::move(legs);
    if (c.paths_valid) {
      j["peak_load"] = Json::array({c.peak_force[0], c.peak_force[1]});
      j["within_limits"] = c.within_limits;
    }
    candidates.push_back(std::move(j));
  }
  out["candidates"] = std::move(candidates);
  out["chosen"] = plan.chosen;
  out["dmg"] = {{"nodes", dmg.num_nodes()},
                {"edges", dmg.num_edges()},
                {"components", dmg.num_components()},
                {"resolution", dmg.options().resolution},
                {"angle_samples", dmg.options().angle_samples}};
  out["time_ms"] = {{"dmg_build", std::chrono::duration<double, std::milli>(t1 - t0).count()},
                    {"algorithm_1", std::chrono::duration<double, std::milli>(t3 - t2).count()}};

  if (!args.export_dmg.empty()) {
    std::ofstream file(args.export_dmg);
    if (!file) throw UsageError("--export-dmg: cannot write '" + args.export_dmg + "'");
    file << dmg_json(dmg).dump(1) << "\n";
  }
  if (!args.svg.empty()) {
    io::DmgSvgOptions svg_options;
    svg_options.title = (sc.name.empty() ? std::string("plan") : sc.name) + ": " +
                        std::string(to_string(plan.status));
    try {
      io::render_dmg_svg(dmg, &sc.objects, &problem, &plan, svg_options).save(args.svg);
    } catch (const std::runtime_error& e) {
      throw UsageError(std::string("--svg: ") + e.what());
    }
  }
  print_json(std::cout, out);
}

void setup_plan(CLI::App& app) {
  auto args = std::make_shared<PlanArguments>();
  app.add_option("--scenario", args->scenario, "scenario file (YAML, see docs/scenario.md)")
      ->required();
  app.add_option("--svg", args->svg, "write a top view of the DMG and the plan to this SVG file");
  app.add_option("--export-dmg", args->export_dmg, "write the DMG (nodes, edges) as JSON here");
  app.add_option("--target1", args->target1, "target grasp p1* X Y [m] (default: the optimiser)")
      ->expected(2);
  app.add_option("--target2", args->target2, "target grasp p2* X Y [m]")->expected(2);
  app.add_option("--ordering", args->ordering, "paper | load_aware (overrides planning.ordering)")
      ->check(CLI::IsMember({"paper", "load_aware"}));
  app.add_option("--measure", args->measure,
                 "what Algorithm 1 compares: size (node count, the paper) | cost (length [m])")
      ->check(CLI::IsMember({"size", "cost"}))
      ->capture_default_str();
  app.add_option("--carried-force", args->carried_force,
                 "force each arm carries besides the tray load (tool weight) [N]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--gripper-clearance", args->clearance,
                 "grow the holding gripper's footprint by this [m]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.callback([args] { run_plan(*args); });
}

const bool kRegistered = register_command(
    {"plan",
     "Plan each gripper's sliding path and the arm order with the DMG and Algorithm 1 (JSON out)",
     setup_plan});

}  // namespace
}  // namespace wrench_balancing::cli
