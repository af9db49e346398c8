// `wrench_balancing plan`: builds the tray's Dexterous Manipulation Graph, takes the target grasps
// (from --target1/--target2, or by solving Problem 1 for the scenario's load), runs Algorithm 1
// and prints the plan as one JSON object (tray frame T, SI units). Optionally writes an SVG top
// view (--svg) and the DMG itself as JSON (--export-dmg). Unless --no-motion, each arm's path
// also becomes a YuMi joint trajectory (IK + timing, docs/motion.md): the JSON reports each arm's
// duration, peak joint speeds and IK status, and --trajectory-csv writes the whole timed move.

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/io/dmg_svg.hpp>
#include <wrench_balancing/motion/execution_plan.hpp>
#include <wrench_balancing/motion/sliding_motion.hpp>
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
  bool no_motion = false;
  std::string trajectory_csv;
  double sample_period = 0.004;  // EGM's 250 Hz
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

/// The joint-space half of a plan: each arm's joints now, its timed slide, the execution plan.
/// Not copyable: the execution plan's steps point into `motions`.
struct PlanMotion {
  PlanMotion() = default;
  PlanMotion(const PlanMotion&) = delete;
  PlanMotion& operator=(const PlanMotion&) = delete;

  RigidTransform X_BT = RigidTransform::Identity();
  std::array<motion::JointVector, 2> q_start{};
  std::array<motion::ArmMotionResult, 2> motions{};
  std::array<bool, 2> moves{false, false};  ///< the arm has a path of more than one contact
  motion::ExecutionPlan execution;          ///< status kOk only when every motion succeeded
  Status status = Status::kOk;              ///< of the first arm whose motion failed
  std::string message;                      ///< why there is no execution plan
  double time_ms = 0.0;
};

/// Plans the YuMi motions of an Algorithm 1 plan: the arms start on the initial grasps (IK
/// nearest the middle of the joint ranges, as the mock cell places them), and move one at a time
/// in plan.order, each from its own start joints (the other arm holds, so the two are
/// independent).
/// Fills `out` in place: its execution plan points into its own motions, so it must not move.
void plan_motions(const scenario::Scenario& sc, const planning::InHandPlan& plan,
                  const std::array<planning::ContactWaypoint, 2>& start, PlanMotion& out) {
  const auto t0 = std::chrono::steady_clock::now();
  out.X_BT = sc.robot.X_BT ? *sc.robot.X_BT : motion::default_tray_pose();
  const motion::YumiModel yumi;
  std::vector<const motion::ArmMotionResult*> order;
  for (int n = 0; n < 2; ++n) {
    const planning::Arm arm = plan.order[static_cast<std::size_t>(n)];
    const auto i = static_cast<std::size_t>(arm);
    const auto& chain = yumi.chain(arm);
    const motion::JointVector seed = 0.5 * (chain.lower_limits() + chain.upper_limits());
    const motion::GraspIkResult g =
        motion::solve_grasp_ik(yumi, arm, start[i], out.X_BT, sc.tray.thickness, seed);
    motion::ArmMotionResult& m = out.motions[i];
    m.arm = arm;
    if (g.status != Status::kOk) {
      m.status = g.status;
      m.message = "the initial grasp is not reachable at this tray pose (no IK solution)";
      continue;
    }
    out.q_start[i] = g.q;
    out.moves[i] = plan.contact_paths[i].size() >= 2;
    if (!out.moves[i]) {  // this arm stays where it is
      m.status = Status::kOk;
      continue;
    }
    m = motion::plan_sliding_motion(yumi, arm, plan.contact_paths[i], out.X_BT, sc.tray.thickness,
                                    g.q);
    if (m.status == Status::kOk) order.push_back(&m);
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (out.motions[i].status != Status::kOk && out.message.empty()) {
      out.status = out.motions[i].status;
      out.message = "arm " + std::to_string(i + 1) + ": " + out.motions[i].message;
    }
  }
  if (out.message.empty()) out.execution = motion::build_execution_plan(order, sc.gripper);
  out.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Json arm_motion_json(const PlanMotion& pm, std::size_t i) {
  const motion::ArmMotionResult& m = pm.motions[i];
  Json j;
  j["status"] = std::string(to_string(m.status));
  if (m.status != Status::kOk) {
    j["message"] = m.message;
    if (m.ik_failure != motion::PathIkFailure::kNone) {
      j["ik_failure"] = std::string(to_string(m.ik_failure));
    }
    return j;
  }
  j["moves"] = pm.moves[i];
  j["q_start"] = to_json_array(pm.q_start[i]);
  if (!pm.moves[i]) return j;
  j["flip"] = m.flip == motion::GraspFlip::kUp ? "up" : "down";
  j["duration_s"] = m.duration;
  j["sliding_length_m"] = m.sliding_length;
  j["contacts"] = m.contacts.size();
  j["q_end"] = to_json_array(m.waypoints.back());
  j["peak_joint_speed_rad_s"] = to_json_array(m.peak_joint_speed);
  j["peak_speed_fraction_of_limit"] = m.check.max_velocity_ratio;
  j["peak_acceleration_fraction_of_limit"] = m.check.max_acceleration_ratio;
  j["peak_sliding_fraction_of_limit"] = m.check.max_sliding_ratio;
  j["min_joint_limit_margin_rad"] = m.check.min_position_margin;
  j["samples_checked"] = m.check.samples;
  j["ik"] = {{"status", "ok"},
             {"solves", m.ik_stats.solves},
             {"iterations", m.ik_stats.iterations},
             {"jump_retries", m.ik_stats.jump_retries},
             {"max_jump_rad", m.ik_stats.max_jump},
             {"max_position_error_m", m.ik_stats.max_position_error},
             {"max_rotation_error_rad", m.ik_stats.max_rotation_error}};
  return j;
}

/// The whole move as a 2-arm joint reference stream: one row every `period` seconds from 0 to
/// the execution plan's end (plus the final instant). Before its follow step an arm is at its
/// start joints, after it at the trajectory's end; grip forces are the commanded targets.
void write_trajectory_csv(const std::string& file_name, const PlanMotion& pm, double period) {
  std::ofstream file(file_name);
  if (!file) throw UsageError("--trajectory-csv: cannot write '" + file_name + "'");
  file << "t_s,moving_arm,grip_force_1_n,grip_force_2_n";
  for (const char* what : {"q", "qd"}) {
    for (int arm = 1; arm <= 2; ++arm) {
      for (int j = 1; j <= static_cast<int>(motion::JointVector::RowsAtCompileTime); ++j) {
        file << ",arm" << arm << "_" << what << j << (what[1] == 'd' ? "_rad_s" : "_rad");
      }
    }
  }
  file << ",sliding_speed_m_s\n";
  file.precision(9);
  const motion::ExecutionPlan& plan = pm.execution;
  const auto n = static_cast<std::size_t>(std::floor(plan.duration / period));
  for (std::size_t k = 0; k <= n + 1; ++k) {
    const double t = k <= n ? static_cast<double>(k) * period : plan.duration;
    if (k == n + 1 && t <= static_cast<double>(n) * period) break;  // the end is on the grid
    int moving = 0;
    std::array<double, 2> force{plan.hold_force, plan.hold_force};
    std::array<motion::JointState, 2> state;
    double sliding_speed = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
      state[i].q = pm.q_start[i];
      for (const motion::ExecutionStep& s : plan.steps) {
        if (static_cast<std::size_t>(s.arm) != i || t < s.start_time) continue;
        if (s.kind == motion::StepKind::kSetGripForce) {
          force[i] = s.grip_force;
        } else {
          state[i] = s.motion->trajectory.sample(t - s.start_time);
          if (t > s.start_time + s.duration) {
            state[i].qd.setZero();
            state[i].sliding_speed = 0.0;
          } else {
            moving = static_cast<int>(i) + 1;
            sliding_speed = state[i].sliding_speed;
          }
        }
      }
    }
    file << t << "," << moving << "," << force[0] << "," << force[1];
    for (int d = 0; d < 2; ++d) {
      for (std::size_t i = 0; i < 2; ++i) {
        const motion::JointVector& v = d == 0 ? state[i].q : state[i].qd;
        for (int j = 0; j < static_cast<int>(motion::JointVector::RowsAtCompileTime); ++j)
          file << "," << v[j];
      }
    }
    file << "," << sliding_speed << "\n";
  }
  if (!file) throw UsageError("--trajectory-csv: writing '" + file_name + "' failed");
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
  // Joint trajectories (issue 6): each arm's slide on the YuMi, then the execution plan.
  std::optional<PlanMotion> motions;
  if (plan.status == Status::kOk && !args.no_motion) {
    const std::array<planning::ContactWaypoint, 2> start{
        planning::ContactWaypoint{problem.start[0].p, problem.start[0].theta},
        planning::ContactWaypoint{problem.start[1].p, problem.start[1].theta}};
    plan_motions(sc, plan, start, motions.emplace());
    for (std::size_t i = 0; i < 2; ++i) {
      out["grippers"][i]["motion"] = arm_motion_json(*motions, i);
    }
    Json m;
    m["status"] = std::string(to_string(motions->status));
    if (!motions->message.empty()) m["message"] = motions->message;
    m["tray_pose"] = {{"source", sc.robot.X_BT ? "scenario" : "default"},
                      {"xyz", to_json_array(Vector3(motions->X_BT.translation()))}};
    if (motions->message.empty()) {
      m["execution_time_s"] = motions->execution.duration;
      m["steps"] = motions->execution.steps.size();
      m["one_arm_holds_throughout"] = motion::verify_one_arm_holds(motions->execution).ok;
    }
    m["time_ms"] = motions->time_ms;
    out["motion"] = std::move(m);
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

  if (!args.trajectory_csv.empty()) {
    if (!motions) {
      throw UsageError("--trajectory-csv: no trajectory to write (" +
                       std::string(plan.status != Status::kOk ? "no plan: " + plan.message
                                                              : "--no-motion was given") +
                       ")");
    }
    if (!motions->message.empty()) {
      throw UsageError("--trajectory-csv: no trajectory to write (" + motions->message + ")");
    }
    write_trajectory_csv(args.trajectory_csv, *motions, args.sample_period);
  }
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
  app.add_flag("--no-motion", args->no_motion,
               "skip the YuMi joint trajectories (IK and timing) of the plan");
  app.add_option("--trajectory-csv", args->trajectory_csv,
                 "write both arms' joint references over the whole move to this CSV file");
  app.add_option("--sample-period", args->sample_period,
                 "row spacing of --trajectory-csv [s] (default: EGM's 4 ms)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.callback([args] { run_plan(*args); });
}

const bool kRegistered = register_command(
    {"plan",
     "Plan each gripper's sliding path and the arm order with the DMG and Algorithm 1 (JSON out)",
     setup_plan});

}  // namespace
}  // namespace wrench_balancing::cli
