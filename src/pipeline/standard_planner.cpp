#include <wrench_balancing/pipeline/standard_planner.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/model/wrench_model.hpp>

namespace wrench_balancing::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

constexpr std::size_t k(int i) { return static_cast<std::size_t>(i); }

}  // namespace

void StandardPlanner::track_loads(const PlanRequest& request, const std::array<int, 2>& order,
                                  const std::array<const planning::ContactPath*, 2>& moves,
                                  BalancePlan& plan) {
  // The mover along its contacts, the other arm where it is (before its own move) or where it
  // ended (after).
  std::array<Vector2, 2> current{request.grasps[0].p_T, request.grasps[1].p_T};
  plan.peak_force = plan.before.arm_force;
  plan.peak_torque = plan.before.arm_torque;
  for (int n = 0; n < 2; ++n) {
    const int arm = order[k(n)];
    for (const planning::ContactWaypoint& w : *moves[k(n)]) {
      current[k(arm)] = w.p_T;
      const PredictedBalance b =
          predict_balance(current[0], current[1], request.p_com, request.f_com);
      for (int i = 0; i < 2; ++i) {
        plan.peak_force[k(i)] = std::max(plan.peak_force[k(i)], b.arm_force[k(i)]);
        plan.peak_torque[k(i)] = std::max(plan.peak_torque[k(i)], b.arm_torque[k(i)]);
      }
    }
  }
  plan.after = predict_balance(current[0], current[1], request.p_com, request.f_com);
}

PredictedBalance predict_balance(const Vector2& p1, const Vector2& p2, const Vector3& p_com,
                                 const Vector3& f_com) {
  PredictedBalance out;
  const auto r =
      model::evaluate(Vector3(p1.x(), p1.y(), 0), Vector3(p2.x(), p2.y(), 0), p_com, f_com);
  if (r.status != Status::kOk) return out;
  out.force_error = r.quantities.f_e.norm();
  out.torque_error = r.quantities.tau_e.norm();
  out.arm_force = {r.quantities.f1.norm(), r.quantities.f2.norm()};
  // eq. (6): each arm's torque bounded by the whole moment r_a x f_com (docs/conventions.md).
  out.arm_torque = {r.quantities.tau1.norm(), r.quantities.tau2.norm()};
  return out;
}

StandardPlanner::StandardPlanner(const StandardPlannerConfig& config)
    : config_(config),
      dmg_(planning::Dmg::build(config.tray, config.gripper, config.dmg)),
      reach_cache_(config_.kinematics, dmg_, config.tray.thickness, config.reach) {
  if (config_.kinematics.empty()) {
    throw_invalid_argument("StandardPlannerConfig", "kinematics", "empty",
                           "the cell's arm chains are required (e.g. motion::yumi_kinematics() or "
                           "urdf::load_cell_kinematics())");
  }
  config_.kinematics.validate();
  if (!config_.regions_set) {
    config_.regions = optimization::side_regions(config_.tray, config_.gripper, 0.005, 0.0,
                                                 config_.unreachable_edges);
    config_.regions_set = true;
  }
  config_.in_hand.validate();
  if (config_.reach_retries < 0) {
    throw_invalid_argument("StandardPlannerConfig", "reach_retries", config_.reach_retries,
                           "must be >= 0");
  }
  config_.multistart.validate();
  config_.solver.validate();
  if (!(config_.object_clearance >= 0.0) || !std::isfinite(config_.object_clearance)) {
    throw_invalid_argument("StandardPlannerConfig", "object_clearance", config_.object_clearance,
                           "must be non-negative and finite");
  }
  set_known_objects(config_.known_objects);
  reach_regions_ = config_.regions;
}

void StandardPlanner::set_known_objects(const std::vector<model::PlacedObject>& objects) {
  seen_objects_.reset();  // the next request's snapshot, if any, is taken again
  config_.known_objects = objects;
  object_clearances_.assign(objects.size(), config_.object_clearance);
  objects_ = planning::ObstacleSet{};
  objects_.add_objects(objects, config_.object_clearance);
}

double StandardPlanner::grasp_search_distance() const noexcept {
  // Algorithm 1's own rule (PlannerOptions::grasp_search_distance), so that reach and the
  // in-hand planner find the same nodes.
  return config_.in_hand.grasp_search_distance > 0.0 ? config_.in_hand.grasp_search_distance
                                                     : 1.5 * dmg_.options().resolution;
}

bool StandardPlanner::reachable_target(int arm, const Vector2& p) const {
  if (reach_[k(arm)] == nullptr) return true;
  const double search = grasp_search_distance();
  return planning::select_target(dmg_, p, search, &reach_[k(arm)]->forbidden, nullptr, &objects_)
             .status == Status::kOk;
}

planning::NodeMask& StandardPlanner::retry_mask(int arm) {
  planning::NodeMask& mask = retry_masks_[k(arm)];
  if (in_hand_problem_.forbidden[k(arm)] != &mask) {
    mask = reach_[k(arm)] != nullptr ? reach_[k(arm)]->forbidden
                                     : planning::NodeMask(dmg_.num_nodes());
    in_hand_problem_.forbidden[k(arm)] = &mask;
  }
  return mask;
}

bool StandardPlanner::forbid_blocked_turns() {
  bool any = false;
  for (const planning::InHandCandidate& c : last_in_hand_.candidates) {
    for (int i = 0; i < 2; ++i) {
      const std::uint32_t n = c.paths[k(i)].blocked_turn_node;
      if (!c.paths[k(i)].ok() || n == planning::DmgPath::kNoNode) continue;
      if (n == last_in_hand_.starts[k(i)].node) continue;  // the start node is never masked
      planning::NodeMask& mask = retry_mask(i);
      const auto [first, last] = dmg_.nodes_at_grid_point(dmg_.node(n).grid_point);
      for (std::uint32_t m = first; m < last; ++m) {
        if (!mask.forbidden(m)) {
          mask.forbid(m);
          any = true;
        }
      }
    }
  }
  return any;
}

bool StandardPlanner::forbid_near(int arm, const Vector2& p) {
  planning::NodeMask& mask = retry_mask(arm);
  const std::size_t before = mask.count();
  dmg_.visit_grid_points_near(p, dmg_.options().resolution, [&](std::size_t g) {
    const auto [first, last] = dmg_.nodes_at_grid_point(g);
    for (std::uint32_t n = first; n < last; ++n) mask.forbid(n);
    return false;  // every grid point within the distance
  });
  return mask.count() > before;
}

void StandardPlanner::update_objects(const PlanRequest& request) {
  std::vector<double> clearances(config_.known_objects.size(), config_.object_clearance);
  for (std::size_t o = 0; o < clearances.size(); ++o) {
    const model::Polygon2& footprint = config_.known_objects[o].footprint;
    for (int i = 0; i < 2; ++i) {
      const planning::ContactWaypoint& g = request.grasps[k(i)];
      const double gap = std::min(
          planning::distance(planning::finger_shape(config_.gripper, g.p_T, g.theta), footprint),
          planning::distance(planning::palm_shape(config_.gripper, g.p_T, g.theta), footprint));
      clearances[o] = std::min(clearances[o], std::max(0.0, gap - 1e-4));
    }
  }
  if (clearances == object_clearances_) return;
  object_clearances_ = clearances;
  objects_ = planning::ObstacleSet{};
  for (std::size_t o = 0; o < clearances.size(); ++o) {
    objects_.add_object(config_.known_objects[o], clearances[o]);
  }
}

bool StandardPlanner::holds_grasp(int arm, const PlanRequest& request) const {
  const RigidTransform X_BG =
      config_.kinematics.chain(static_cast<planning::Arm>(arm)).tip_pose(request.q[k(arm)]);
  for (motion::GraspFlip flip : {motion::GraspFlip::kUp, motion::GraspFlip::kDown}) {
    const Vector6 e =
        motion::pose_error(request.X_BT * motion::grasp_pose_in_tray(request.grasps[k(arm)],
                                                                     config_.tray.thickness, flip),
                           X_BG);
    // Far beyond the camera's noise and the IK's tolerance.
    if (e.head<3>().norm() <= 0.01 && e.tail<3>().norm() <= 0.1) return true;
  }
  return false;
}

bool StandardPlanner::update_reach(const PlanRequest& request, BalancePlan& plan,
                                   std::string& message) {
  reach_ = {nullptr, nullptr};
  if (!config_.use_reach || !request.plan_motion) {
    return true;
  }
  const auto t0 = Clock::now();
  const double search = grasp_search_distance();
  for (int i = 0; i < 2; ++i) {
    const planning::Grasp grasp{request.grasps[k(i)].p_T, request.grasps[k(i)].theta};
    const planning::NodeGrasp start = planning::locate_grasp(dmg_, grasp, search);
    // A start off the DMG is Algorithm 1's to report.
    if (start.status != Status::kOk) continue;
    const motion::ArmReach& r = reach_cache_.reach(static_cast<planning::Arm>(i), request.X_BT,
                                                   grasp, start.node, request.q[k(i)]);
    if (r.status == Status::kNoSolution && !holds_grasp(i, request)) {
      // The arm's TCP is nowhere near its grasp at this tray pose: no slide can start from
      // there, and the motion step would spend its whole IK budget finding that out.
      message = "reach: arm " + std::to_string(i + 1) +
                "'s joints do not hold its grasp at this tray pose (its TCP is more than 1 cm or "
                "0.1 rad from the grasp): the tray pose or the joints are off";
      plan.reach_ms = ms_since(t0);
      return false;
    }
    // Joints near the grasp whose start node has no IK solution near them (the node is up to
    // 1.5 resolutions away, at an angle of its own): this arm's reach is left to the motion
    // step, as without reach.
    if (!r.ok()) continue;
    reach_[k(i)] = &r;
    plan.reachable_nodes[k(i)] = r.reachable;
  }
  plan.reach_ms = ms_since(t0);
  return true;
}

bool StandardPlanner::cut_regions(std::string& message) {
  // Problem 1's regions cut to the reachable nodes (recut only when a flood was recomputed).
  const std::array<int, 2> floods = reach_cache_.floods();
  for (int i = 0; i < 2; ++i) {
    const int source = reach_[k(i)] != nullptr ? floods[k(i)] : -1;
    if (source == regions_floods_[k(i)]) continue;
    const optimization::GraspRegion& full =
        i == 0 ? config_.regions.region1 : config_.regions.region2;
    optimization::GraspRegion& cut = i == 0 ? reach_regions_.region1 : reach_regions_.region2;
    regions_floods_[k(i)] = -2;  // invalid until the cut below succeeds
    if (source < 0) {
      cut = full;
    } else {
      std::vector<Vector2> points;
      for (std::uint32_t n = 0; n < dmg_.num_nodes(); ++n) {
        if (!reach_[k(i)]->forbidden.forbidden(n)) points.push_back(dmg_.node(n).p);
      }
      const auto pieces = optimization::cut_to_points(full, points, dmg_.options().resolution);
      if (pieces.empty()) {
        message = "reach: arm " + std::to_string(i + 1) +
                  " can reach no point of its grasp region at this tray pose (" +
                  std::to_string(reach_[k(i)]->reachable) + " DMG nodes reachable)";
        return false;
      }
      cut = optimization::GraspRegion(pieces, "reachable region " + std::to_string(i + 1));
    }
    regions_floods_[k(i)] = source;
  }
  return true;
}

std::unique_ptr<BalancePlan> StandardPlanner::plan(const PlanRequest& request) {
  auto plan = std::make_unique<BalancePlan>();
  const auto t_start = Clock::now();
  auto fail = [&](Status status, std::string message) {
    plan->status = status;
    plan->message = std::move(message);
    plan->total_ms = ms_since(t_start);
    return std::move(plan);
  };
  if (!request.p_com.allFinite() || !request.f_com.allFinite() ||
      !request.X_BT.matrix().allFinite()) {
    return fail(Status::kInvalidInput, "the request holds a NaN or Inf");
  }
  plan->before =
      predict_balance(request.grasps[0].p_T, request.grasps[1].p_T, request.p_com, request.f_com);

  // 0. Each arm's reach at this tray pose (cached while the pose and the IK branch hold), and the
  // objects grown by their clearances.
  std::string reach_message;
  if (!update_reach(request, *plan, reach_message)) {
    return fail(Status::kNoSolution, reach_message);
  }
  if (request.objects != nullptr && request.objects != seen_objects_) {
    set_known_objects(*request.objects);  // the camera's view replaces what we were told
    seen_objects_ = request.objects;
  }
  update_objects(request);
  for (const model::PlacedObject& o : config_.known_objects)
    plan->avoided_objects.push_back(o.name);

  // 1. Problem 1 (eq. 10), started from the current grasps among the other starts; or the
  // caller's targets.
  auto t0 = Clock::now();
  std::array<Vector2, 2> targets;
  if (request.targets) {
    targets = *request.targets;
    last_opt_ = optimization::BalancingResult{};
  } else {
    optimization::BalancingProblem problem;
    problem.p_com = request.p_com;
    problem.f_com = request.f_com;
    problem.weights = solved_weights();
    problem.region1 = config_.regions.region1;
    problem.region2 = config_.regions.region2;
    optimization::MultiStartOptions multistart = config_.multistart;
    multistart.initial = optimization::GraspPair{request.grasps[0].p_T, request.grasps[1].p_T};
    try {
      last_opt_ = optimization::solve_global(problem, multistart, config_.solver);
      // An optimum an arm cannot reach: Problem 1 again on the regions cut to the arms' reach
      // (more, smaller pieces, so slower: only when needed).
      if (!reachable_target(0, last_opt_.p1) || !reachable_target(1, last_opt_.p2)) {
        std::string message;
        if (!cut_regions(message)) return fail(Status::kNoSolution, message);
        problem.region1 = reach_regions_.region1;
        problem.region2 = reach_regions_.region2;
        // Many small pieces: fewer starts per pair (the pairs already spread the starts).
        multistart.grid_starts = std::min(multistart.grid_starts, 1);
        multistart.random_starts = 0;
        last_opt_ = optimization::solve_global(problem, multistart, config_.solver);
        plan->regions_cut_to_reach = true;
      }
    } catch (const std::invalid_argument& e) {  // bad input only: other errors are bugs
      return fail(Status::kInvalidInput, std::string("optimiser: ") + e.what());
    }
    plan->optimize_ms = ms_since(t0);
    if (last_opt_.wrench.status != Status::kOk) {
      return fail(Status::kDegenerate, "optimiser: the best grasps coincide");
    }
    targets = {last_opt_.p1, last_opt_.p2};
  }

  // 2-3. Algorithm 1, then each arm's motion. The reach flood reached each node at one angle;
  // when the IK refuses a path part-way (it arrives at another angle, or by another route), the
  // nodes near where it failed are forbidden for that arm and Algorithm 1 runs again, at most
  // `reach_retries` times (lazy checking, as lazy PRMs check edges only on the found path).
  planning::InHandProblem& in_hand = in_hand_problem_;
  for (int i = 0; i < 2; ++i) {
    in_hand.start[k(i)] = {request.grasps[k(i)].p_T, request.grasps[k(i)].theta};
    in_hand.forbidden[k(i)] = reach_[k(i)] != nullptr ? &reach_[k(i)]->forbidden : nullptr;
    in_hand.reach_angles[k(i)] = nullptr;
    if (reach_[k(i)] == nullptr) continue;
    // The target angle at each target node: the one the paper's rule prefers (the palm farthest
    // from the edge) when the arm can turn to it there, else the angle the flood reached it at.
    std::vector<double>& angles = target_angles_[k(i)];
    angles = reach_[k(i)]->theta;
    const double search = grasp_search_distance();
    for (const Vector2& p : targets) {
      const planning::NodeGrasp g =
          planning::select_target(dmg_, p, search, &reach_[k(i)]->forbidden, nullptr, &objects_);
      if (g.status == Status::kOk &&
          motion::turn_reachable(config_.kinematics, static_cast<planning::Arm>(i), dmg_,
                                 *reach_[k(i)], config_.tray.thickness, g.node, g.theta,
                                 config_.reach)) {
        angles[g.node] = g.theta;
      }
    }
    in_hand.reach_angles[k(i)] = &angles;
  }
  in_hand.targets = targets;
  in_hand.objects = &objects_;
  in_hand.p_com = request.p_com;
  in_hand.f_com = request.f_com;
  std::vector<const motion::ArmMotionResult*> order;
  for (int attempt = 0;; ++attempt) {
    for (motion::ArmMotionResult& m : plan->motions) m = motion::ArmMotionResult{};
    t0 = Clock::now();
    last_in_hand_ = planning::find_in_hand_paths(dmg_, in_hand, config_.in_hand, workspace_);
    plan->dmg_ms += ms_since(t0);
    // A turn in place into an obstacle: the search has no angle state to route around it, so
    // Algorithm 1 runs again without the nodes where it happened (within the retry budget).
    if (last_in_hand_.status == Status::kNoPath &&
        plan->reach_retries + plan->turn_retries < config_.reach_retries &&
        forbid_blocked_turns()) {
      ++plan->turn_retries;
      continue;
    }
    if (last_in_hand_.status != Status::kOk) {
      std::string after;
      if (plan->reach_retries > 0) {
        after +=
            " (after " + std::to_string(plan->reach_retries) + " paths the IK refused part-way)";
      }
      if (plan->turn_retries > 0) {
        after += " (after " + std::to_string(plan->turn_retries) +
                 " replans without nodes where a turn in place touched an obstacle)";
      }
      return fail(last_in_hand_.status, "Algorithm 1: " + last_in_hand_.message + after);
    }
    plan->obstacle_crossings =
        last_in_hand_.paths[0].obstacle_crossings + last_in_hand_.paths[1].obstacle_crossings;
    plan->blocked_turns =
        last_in_hand_.paths[0].blocked_turns + last_in_hand_.paths[1].blocked_turns;
    for (int i = 0; i < 2; ++i) {
      plan->paths[k(i)] = last_in_hand_.contact_paths[k(i)];
      plan->targets[k(i)] =
          plan->paths[k(i)].empty() ? request.grasps[k(i)] : plan->paths[k(i)].back();
    }
    plan->order = {static_cast<int>(last_in_hand_.order[0]),
                   static_cast<int>(last_in_hand_.order[1])};

    if (!request.plan_motion) {
      std::array<const planning::ContactPath*, 2> moves{};
      for (int n = 0; n < 2; ++n) moves[k(n)] = &plan->paths[k(plan->order[k(n)])];
      track_loads(request, plan->order, moves, *plan);
      plan->status = Status::kOk;
      plan->total_ms = ms_since(t_start);
      return plan;
    }

    // 3. Motion of each arm (the other arm holds still, so each plans from the current joints).
    t0 = Clock::now();
    order.clear();
    for (int n = 0; n < 2; ++n) {
      const int arm = plan->order[k(n)];
      const planning::ContactPath& path = plan->paths[k(arm)];
      motion::ArmMotionResult& m = plan->motions[k(arm)];
      if (path.size() < 2) {  // this arm stays where it is
        m = motion::ArmMotionResult{};
        m.status = Status::kOk;
        m.arm = static_cast<planning::Arm>(arm);
        m.duration = 0.0;
        continue;
      }
      try {
        m = motion::plan_sliding_motion(config_.kinematics, static_cast<planning::Arm>(arm), path,
                                        request.X_BT, config_.tray.thickness, request.q[k(arm)],
                                        config_.motion);
      } catch (const std::invalid_argument& e) {  // bad input only: other errors are bugs
        return fail(Status::kInvalidInput, std::string("motion: ") + e.what());
      }
      if (m.ok()) order.push_back(&m);
    }
    plan->motion_ms += ms_since(t0);
    // Each arm's motion is planned even when the other's failed (they are independent: the
    // other arm holds), so that a report can say which arms can move.
    // An arm whose path the IK refused part-way, or whose timing broke a joint limit (then at
    // the step with the largest joint change, the likely culprit), to retry without its nodes
    // near `refused_at`.
    int refused = -1;
    Vector2 refused_at = Vector2::Zero();
    bool all_ok = true;
    for (int n = 0; n < 2; ++n) {
      const int arm = plan->order[k(n)];
      const motion::ArmMotionResult& m = plan->motions[k(arm)];
      if (m.ok()) continue;
      all_ok = false;
      if (refused >= 0 || reach_[k(arm)] == nullptr) continue;
      const bool part_way = m.ik_failure == motion::PathIkFailure::kUnreachable ||
                            m.ik_failure == motion::PathIkFailure::kJump;
      if (part_way && m.failed_contact < m.contacts.size()) {
        refused = arm;
        refused_at = m.contacts[m.failed_contact].p_T;
      } else if (m.status == Status::kLimitViolation && m.waypoints.size() == m.contacts.size() &&
                 m.waypoints.size() >= 2) {
        std::size_t worst = 1;
        for (std::size_t w = 2; w < m.waypoints.size(); ++w) {
          if (motion::max_joint_difference(m.waypoints[w], m.waypoints[w - 1]) >
              motion::max_joint_difference(m.waypoints[worst], m.waypoints[worst - 1])) {
            worst = w;
          }
        }
        refused = arm;
        refused_at = m.contacts[worst].p_T;
      }
    }
    if (all_ok) break;
    if (refused < 0 || attempt >= config_.reach_retries || !forbid_near(refused, refused_at)) {
      for (int n = 0; n < 2; ++n) {
        const int arm = plan->order[k(n)];
        const motion::ArmMotionResult& m = plan->motions[k(arm)];
        if (!m.ok()) {
          return fail(m.status, "motion of arm " + std::to_string(arm + 1) + ": " + m.message);
        }
      }
    }
    in_hand.forbidden[k(refused)] = &retry_masks_[k(refused)];
    ++plan->reach_retries;
  }

  // Loads at every interpolated configuration of the sequence.
  std::array<const planning::ContactPath*, 2> moves{};
  for (int n = 0; n < 2; ++n) moves[k(n)] = &plan->motions[k(plan->order[k(n)])].contacts;
  track_loads(request, plan->order, moves, *plan);

  // 4. Execution plan.
  try {
    plan->execution = motion::build_execution_plan(order, config_.gripper, config_.grip);
  } catch (const std::invalid_argument& e) {  // bad input only: other errors are bugs
    return fail(Status::kInvalidInput, std::string("execution plan: ") + e.what());
  }
  plan->status = Status::kOk;
  plan->total_ms = ms_since(t_start);
  return plan;
}

}  // namespace wrench_balancing::pipeline
