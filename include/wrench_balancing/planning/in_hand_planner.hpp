#pragma once
/// @file
/// Algorithm 1 of the paper ("Find In-Hand Paths"): given the two grippers' current grasps
/// n1, n2 and the optimiser's target points p1*, p2*, plan a DMG path per gripper, the order in
/// which the grippers move (one slides while the other holds), and which gripper goes to which
/// target. PATHSDMG plans the mover with the holder's start footprint as an obstacle, then the
/// second mover with the first mover's goal footprint as an obstacle; ORDEREDPATHS compares both
/// orders, and the outer step both assignments of targets to grippers, each by the sum of the
/// two paths' SIZE (node count; PathMeasure::kCost compares slide lengths plus penalties
/// instead). The paper omits null paths; here an ordering with a missing path is invalid and is
/// skipped, and when every ordering is invalid the status is kNoPath and `message` names each
/// failed leg. The eight legs are computed with four searches when the grippers are apart (a
/// second leg reuses the same (arm, target) first-leg search when no edge it evaluated comes near
/// the other gripper's footprints; exact, see find_in_hand_paths). InHandProblem::forbidden
/// gives per-arm nodes a gripper must not enter (arm reachability).
///
/// Load-aware ordering (beyond the paper; the default): for every candidate the wrench model
/// (eq. 2, 6) predicts each arm's load ||f_i|| (plus what the arm already carries) and torque
/// ||tau_i|| at every waypoint of the sequence (the mover at each waypoint, the holder fixed);
/// candidates whose load exceeds an arm's limit anywhere are rejected, and the one with the
/// lowest peak utilisation max_i load_i / limit_i wins (ties: the paper's rule).

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/core/status.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/model/wrench_model.hpp>
#include <wrench_balancing/planning/contact_path.hpp>
#include <wrench_balancing/planning/dmg.hpp>
#include <wrench_balancing/planning/footprint.hpp>
#include <wrench_balancing/planning/node_mask.hpp>
#include <wrench_balancing/planning/obstacles.hpp>
#include <wrench_balancing/planning/shortest_path.hpp>
#include <wrench_balancing/planning/targets.hpp>

namespace wrench_balancing::planning {

/// How Algorithm 1 chooses among the valid candidates.
enum class OrderingMode {
  kPaper,     ///< the paper: smallest total path measure
  kLoadAware  ///< reject candidates exceeding a load limit, then the lowest peak load
};

/// What the paper's path.SIZE measures.
enum class PathMeasure {
  kNodeCount,  ///< number of DMG nodes on the path (the paper's SIZE)
  kCost        ///< Dijkstra cost: slide length plus obstacle penalties [m]
};

/// Per-arm load limits for load-aware ordering. Index 0 is arm 1.
struct LoadLimits {
  /// Largest load an arm may carry [N]; default the YuMi payload 0.5 kg * g.
  std::array<double, 2> max_force{0.5 * kStandardGravity, 0.5 * kStandardGravity};
  /// Force the arm already carries besides its share of the tray load [N] (e.g. tool weight).
  std::array<double, 2> carried_force{0.0, 0.0};
  /// Largest torque about the grasp [N m]; +inf disables the check.
  std::array<double, 2> max_torque{std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::infinity()};
};

struct PlannerOptions {
  OrderingMode mode = OrderingMode::kLoadAware;
  PathMeasure measure = PathMeasure::kNodeCount;
  PathOptions path;                ///< obstacle policy and penalty of every query
  double gripper_clearance = 0.0;  ///< the holding gripper's footprint grows by this [m]
  /// How far from a grasp point its DMG node may be [m]; <= 0 means 1.5 x the DMG resolution.
  double grasp_search_distance = 0.0;
  /// Prepend the exact start grasp and append the exact target point p* to each contact path
  /// (the nodes lie on the grid, within resolution / sqrt(2) of them).
  bool exact_endpoints = true;
  LoadLimits limits;

  void validate() const {
    path.validate();
    if (!(gripper_clearance >= 0.0) || !std::isfinite(gripper_clearance)) {
      throw_invalid_argument("PlannerOptions", "gripper_clearance", gripper_clearance,
                             "must be non-negative and finite");
    }
    for (int i = 0; i < 2; ++i) {
      const auto idx = static_cast<std::size_t>(i);
      const std::string arm = "[" + std::to_string(i) + "]";
      if (!(limits.max_force[idx] > 0.0)) {
        throw_invalid_argument("PlannerOptions", "limits.max_force" + arm, limits.max_force[idx],
                               "must be positive");
      }
      if (!(limits.carried_force[idx] >= 0.0) || !std::isfinite(limits.carried_force[idx])) {
        throw_invalid_argument("PlannerOptions", "limits.carried_force" + arm,
                               limits.carried_force[idx], "must be non-negative and finite");
      }
      if (!(limits.max_torque[idx] > 0.0)) {
        throw_invalid_argument("PlannerOptions", "limits.max_torque" + arm, limits.max_torque[idx],
                               "must be positive");
      }
    }
  }
};

/// The input of Algorithm 1.
struct InHandProblem {
  std::array<Grasp, 2> start{};  ///< current grasps of arm 1 and arm 2
  std::array<Vector2, 2> targets{Vector2::Zero(), Vector2::Zero()};  ///< p1*, p2* [m]
  const ObstacleSet* objects = nullptr;  ///< objects on the tray (may be null)
  Vector3 p_com = Vector3::Zero();       ///< load COM on the tray surface [m] (load-aware)
  Vector3 f_com = Vector3::Zero();       ///< the load's force at p_com in T [N] (load-aware)
  /// Per arm (index 0 = arm 1): DMG nodes that arm's gripper must not enter, e.g. contact
  /// configurations its arm cannot reach (inverse kinematics); null allows every node. The start
  /// node is exempt; a leg whose goal is forbidden has no path. Size = the DMG's node count.
  std::array<const NodeMask*, 2> forbidden{nullptr, nullptr};
};

/// One of the four candidates of Algorithm 1.
struct InHandCandidate {
  bool swapped_targets = false;                              ///< arm 1 -> p2*, arm 2 -> p1*
  std::array<Arm, 2> order{Arm::kFirst, Arm::kSecond};       ///< order[0] moves first
  std::array<DmgPath, 2> paths;                              ///< per arm (index 0 = arm 1)
  std::array<NodeGrasp, 2> goals;                            ///< per arm
  bool paths_valid = false;                                  ///< both legs found
  double measure = std::numeric_limits<double>::infinity();  ///< SIZE or cost sum
  std::array<double, 2> peak_force{0.0, 0.0};   ///< max load per arm along the sequence [N]
  std::array<double, 2> peak_torque{0.0, 0.0};  ///< max ||tau_i|| along the sequence [N m]
  double peak_utilisation = std::numeric_limits<double>::infinity();  ///< max load / limit
  bool within_limits = false;
};

/// The output of Algorithm 1. Paths and order are meaningful only when status == kOk.
struct InHandPlan {
  /// kOk; kInvalidInput (NaN input); kInfeasible (a start grasp or target is not a DMG node);
  /// kNoPath (every candidate misses a leg); kLimitViolation (load-aware: every candidate with
  /// both legs overloads an arm somewhere).
  Status status = Status::kNoPath;
  std::string message;                                  ///< what failed, when status != kOk
  std::array<Arm, 2> order{Arm::kFirst, Arm::kSecond};  ///< path_1* / path_2* execution order
  std::array<DmgPath, 2> paths;                         ///< path_1*, path_2* (per arm)
  std::array<ContactPath, 2> contact_paths;  ///< the same with exact endpoints, for motion/
  std::array<NodeGrasp, 2> starts, goals;    ///< per arm
  bool swapped_targets = false;
  std::array<double, 2> peak_force{0.0, 0.0};   ///< [N], per arm
  std::array<double, 2> peak_torque{0.0, 0.0};  ///< [N m], per arm
  /// 0: targets as given, order 1-2; 1: as given, 2-1; 2: swapped, 1-2; 3: swapped, 2-1.
  std::array<InHandCandidate, 4> candidates;
  int chosen = -1;
};

/// Reusable buffers of Algorithm 1 (one per thread).
struct InHandWorkspace {
  DijkstraWorkspace dijkstra;
  ObstacleSet obstacles;
  /// Edges each first-leg search evaluated, per [arm][target].
  std::array<std::array<std::vector<std::uint32_t>, 2>, 2> evaluated;
};

namespace detail {

inline int arm_index(Arm a) noexcept { return a == Arm::kFirst ? 0 : 1; }

inline std::string describe_leg(int arm, std::uint32_t from, std::uint32_t to, Status s,
                                bool goal_forbidden = false) {
  std::ostringstream m;
  m << "arm " << arm + 1 << " node " << from << " -> " << to << ": " << to_string(s);
  if (goal_forbidden) m << " (goal node forbidden for this arm)";
  return m.str();
}

/// Loads along a candidate's sequence (mover slides, holder fixed), eq. (2) and (6).
inline void predict_loads(const InHandProblem& problem, const LoadLimits& limits,
                          InHandCandidate& c) {
  c.peak_force = {0.0, 0.0};
  c.peak_torque = {0.0, 0.0};
  c.within_limits = true;
  std::array<Vector2, 2> p{problem.start[0].p, problem.start[1].p};
  bool degenerate = false;
  auto check = [&]() {
    const model::WrenchModelResult r =
        model::evaluate(Vector3(p[0].x(), p[0].y(), 0.0), Vector3(p[1].x(), p[1].y(), 0.0),
                        problem.p_com, problem.f_com);
    if (r.status != Status::kOk) {
      degenerate = true;
      return;
    }
    const double f[2] = {r.quantities.f1.norm(), r.quantities.f2.norm()};      // eq. (2)
    const double t[2] = {r.quantities.tau1.norm(), r.quantities.tau2.norm()};  // eq. (6)
    for (std::size_t i = 0; i < 2; ++i) {
      c.peak_force[i] = std::max(c.peak_force[i], f[i] + limits.carried_force[i]);
      c.peak_torque[i] = std::max(c.peak_torque[i], t[i]);
    }
  };
  check();
  for (Arm mover : c.order) {
    const auto i = static_cast<std::size_t>(arm_index(mover));
    for (const ContactWaypoint& w : c.paths[i].waypoints) {
      p[i] = w.p_T;
      check();
    }
  }
  c.peak_utilisation = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    if (c.peak_force[i] > limits.max_force[i] || c.peak_torque[i] > limits.max_torque[i]) {
      c.within_limits = false;
    }
    c.peak_utilisation = std::max(c.peak_utilisation, c.peak_force[i] / limits.max_force[i]);
  }
  if (degenerate) {
    c.within_limits = false;
    c.peak_utilisation = std::numeric_limits<double>::infinity();
  }
}

}  // namespace detail

/// Algorithm 1. @throws std::invalid_argument for invalid options; every expected failure is a
/// status in the result.
inline InHandPlan find_in_hand_paths(const Dmg& dmg, const InHandProblem& problem,
                                     const PlannerOptions& options, InHandWorkspace& ws) {
  options.validate();
  InHandPlan plan;
  for (int i = 0; i < 2; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    if (!problem.start[idx].p.allFinite() || !std::isfinite(problem.start[idx].theta) ||
        !problem.targets[idx].allFinite()) {
      plan.status = Status::kInvalidInput;
      plan.message = "arm " + std::to_string(i + 1) + ": start grasp or target is NaN/Inf";
      return plan;
    }
  }
  if (options.mode == OrderingMode::kLoadAware &&
      (!problem.p_com.allFinite() || !problem.f_com.allFinite())) {
    plan.status = Status::kInvalidInput;
    plan.message = "load-aware ordering needs a finite p_com and f_com";
    return plan;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const NodeMask* mask = problem.forbidden[i];
    if (mask != nullptr && mask->size() != dmg.num_nodes()) {
      std::ostringstream m;
      m << "forbidden[" << i << "] covers " << mask->size() << " nodes, the DMG has "
        << dmg.num_nodes();
      plan.status = Status::kInvalidInput;
      plan.message = m.str();
      return plan;
    }
  }
  const double search = options.grasp_search_distance > 0.0 ? options.grasp_search_distance
                                                            : 1.5 * dmg.options().resolution;
  // n1, n2: the current grasps' nodes.
  for (std::size_t i = 0; i < 2; ++i) {
    plan.starts[i] = locate_grasp(dmg, problem.start[i], search);
    if (plan.starts[i].status != Status::kOk) {
      std::ostringstream m;
      m << "arm " << i + 1 << " start grasp p = (" << problem.start[i].p.x() << ", "
        << problem.start[i].p.y() << ") m, theta = " << rad_to_deg(problem.start[i].theta)
        << " deg is not a DMG node within " << search << " m";
      plan.status = Status::kInfeasible;
      plan.message = m.str();
      return plan;
    }
  }
  // n1*, n2*: target nodes and angles for p1*, p2*.
  std::array<NodeGrasp, 2> target_nodes;
  for (std::size_t i = 0; i < 2; ++i) {
    target_nodes[i] = select_target(dmg, problem.targets[i], search);
    if (target_nodes[i].status != Status::kOk) {
      std::ostringstream m;
      m << "target p" << i + 1 << "* = (" << problem.targets[i].x() << ", "
        << problem.targets[i].y() << ") m has no DMG node within " << search << " m";
      plan.status = Status::kInfeasible;
      plan.message = m.str();
      return plan;
    }
  }
  auto make_query = [&](std::size_t arm, const NodeGrasp& goal) {
    PathQuery q;
    q.start = plan.starts[arm].node;
    q.start_theta = plan.starts[arm].theta;
    q.goal = goal.node;
    q.goal_theta = goal.theta;
    q.obstacles = &ws.obstacles;
    q.forbidden = problem.forbidden[arm];
    return q;
  };
  ws.obstacles = ObstacleSet{};
  if (problem.objects != nullptr) {
    for (const Obstacle& o : problem.objects->obstacles()) {
      ws.obstacles.add(o.name, o.kind, o.footprint);
    }
  }
  // ORDEREDPATHS for both assignments (targets as given, then swapped), each in both orders.
  for (int k = 0; k < 4; ++k) {
    InHandCandidate& c = plan.candidates[static_cast<std::size_t>(k)];
    c.swapped_targets = k >= 2;
    c.order = (k % 2 == 0) ? std::array<Arm, 2>{Arm::kFirst, Arm::kSecond}
                           : std::array<Arm, 2>{Arm::kSecond, Arm::kFirst};
    c.goals[0] = target_nodes[c.swapped_targets ? 1 : 0];
    c.goals[1] = target_nodes[c.swapped_targets ? 0 : 1];
  }
  // PATHSDMG(n_start, n_goal, m_start, m_goal) for mover arm n and holder arm m.
  // The eight legs are four (arm, target) pairs, each searched under two obstacle sets: as the
  // first mover (the other gripper at its start) and as the second (the other gripper at its
  // goal). Each pair is searched once as a first leg. The search depends on the obstacles only
  // through the states of the edges it evaluated; when none of those edges' swept boxes meets
  // either footprint of the other gripper, both obstacle sets give them the same states, the
  // second-leg search would run identically, and its path is reused (exact, not approximate).
  // Otherwise the second leg is searched on its own.
  std::array<std::array<DmgPath, 2>, 2> first_leg;  // [arm][target index: 0 = p1*, 1 = p2*]
  std::array<std::array<Aabb, 2>, 2> start_boxes;   // footprint boxes at the start grasps
  for (std::size_t arm = 0; arm < 2; ++arm) {
    const auto shapes = gripper_footprint(dmg.gripper(), problem.start[arm].p,
                                          problem.start[arm].theta, options.gripper_clearance);
    start_boxes[arm] = {aabb_of(shapes[0]), aabb_of(shapes[1])};
  }
  for (std::size_t n = 0; n < 2; ++n) {
    const std::size_t m = 1 - n;
    ws.obstacles.add_gripper(dmg.gripper(), problem.start[m].p, problem.start[m].theta,
                             options.gripper_clearance);  // ADDGRIPPEROBSTACLE(m_start)
    for (std::size_t t = 0; t < 2; ++t) {
      shortest_path(dmg, make_query(n, target_nodes[t]), options.path, ws.dijkstra,
                    first_leg[n][t]);
      const auto& seen = ws.dijkstra.evaluated_edges();
      ws.evaluated[n][t].assign(seen.begin(), seen.end());
    }
    ws.obstacles.remove_grippers();  // REMOVEGRIPPEROBSTACLE()
  }
  for (std::size_t k = 0; k < 4; ++k) {
    InHandCandidate& c = plan.candidates[k];
    const auto n = static_cast<std::size_t>(detail::arm_index(c.order[0]));
    const auto m = static_cast<std::size_t>(detail::arm_index(c.order[1]));
    const std::size_t target_n = c.swapped_targets ? 1 - n : n;  // index of n's target p*
    const std::size_t target_m = 1 - target_n;
    c.paths[n] = first_leg[n][target_n];
    const Vector2 n_goal_p =
        options.exact_endpoints ? problem.targets[target_n] : dmg.node(c.goals[n].node).p;
    const auto shapes =
        gripper_footprint(dmg.gripper(), n_goal_p, c.goals[n].theta, options.gripper_clearance);
    const Aabb boxes[4] = {start_boxes[n][0], start_boxes[n][1], aabb_of(shapes[0]),
                           aabb_of(shapes[1])};
    bool independent = true;
    for (std::uint32_t e : ws.evaluated[m][target_m]) {
      const Aabb& eb = dmg.edge(e).bounds;
      for (const Aabb& box : boxes) independent = independent && !eb.overlaps(box);
      if (!independent) break;
    }
    if (independent) {
      c.paths[m] = first_leg[m][target_m];
      continue;
    }
    ws.obstacles.add(std::string("gripper finger"), ObstacleKind::kGripper, shapes[0]);
    ws.obstacles.add(std::string("gripper palm"), ObstacleKind::kGripper, shapes[1]);
    // ADDGRIPPEROBSTACLE(n_goal) above; now the second leg on its own.
    shortest_path(dmg, make_query(m, c.goals[m]), options.path, ws.dijkstra, c.paths[m]);
    ws.obstacles.remove_grippers();  // REMOVEGRIPPEROBSTACLE()
  }
  for (InHandCandidate& c : plan.candidates) {
    c.paths_valid = c.paths[0].ok() && c.paths[1].ok();
    if (!c.paths_valid) continue;
    c.measure = options.measure == PathMeasure::kNodeCount
                    ? static_cast<double>(c.paths[0].size() + c.paths[1].size())
                    : c.paths[0].cost + c.paths[1].cost;
    detail::predict_loads(problem, options.limits, c);
  }
  // The paper's comparison with null paths skipped: pick(x, y) returns x if x.SIZE < y.SIZE.
  auto eligible = [&](int k) {
    const InHandCandidate& c = plan.candidates[static_cast<std::size_t>(k)];
    return c.paths_valid && (options.mode == OrderingMode::kPaper || c.within_limits);
  };
  double best_peak = std::numeric_limits<double>::infinity();
  if (options.mode == OrderingMode::kLoadAware) {
    for (int k = 0; k < 4; ++k) {
      if (eligible(k)) {
        best_peak =
            std::min(best_peak, plan.candidates[static_cast<std::size_t>(k)].peak_utilisation);
      }
    }
  }
  auto in_play = [&](int k) {
    if (k < 0 || !eligible(k)) return false;
    return options.mode == OrderingMode::kPaper ||
           plan.candidates[static_cast<std::size_t>(k)].peak_utilisation <= best_peak + 1e-9;
  };
  // Costs of equally long paths differ by rounding only: measures within 1e-9 are a tie (y).
  auto pick = [&](int x, int y) {
    if (!in_play(x)) return in_play(y) ? y : -1;
    if (!in_play(y)) return x;
    return plan.candidates[static_cast<std::size_t>(x)].measure <
                   plan.candidates[static_cast<std::size_t>(y)].measure - 1e-9
               ? x
               : y;
  };
  const int ab = pick(0, 1);  // ORDEREDPATHS(n1, n2, n1*, n2*)
  const int cd = pick(2, 3);  // ORDEREDPATHS(n1, n2, n2*, n1*)
  plan.chosen = pick(ab, cd);
  if (plan.chosen < 0) {
    bool any_paths = false;
    std::ostringstream m;
    for (int k = 0; k < 4; ++k) {
      const InHandCandidate& c = plan.candidates[static_cast<std::size_t>(k)];
      any_paths = any_paths || c.paths_valid;
      m << (k > 0 ? "; " : "") << (c.swapped_targets ? "swapped" : "direct") << " targets, order "
        << detail::arm_index(c.order[0]) + 1 << "-" << detail::arm_index(c.order[1]) + 1 << ": ";
      if (!c.paths_valid) {
        bool first = true;
        for (Arm a : c.order) {
          const auto i = static_cast<std::size_t>(detail::arm_index(a));
          if (!c.paths[i].ok()) {
            m << (first ? "" : ", ")
              << detail::describe_leg(
                     static_cast<int>(i), plan.starts[i].node, c.goals[i].node, c.paths[i].status,
                     problem.forbidden[i] != nullptr && c.goals[i].node != plan.starts[i].node &&
                         problem.forbidden[i]->forbidden(c.goals[i].node));
            first = false;
          }
        }
      } else {
        m << "load " << c.peak_force[0] << " N / " << c.peak_force[1] << " N, torque "
          << c.peak_torque[0] << " / " << c.peak_torque[1] << " N m exceeds the limits";
      }
    }
    plan.status = any_paths ? Status::kLimitViolation : Status::kNoPath;
    plan.message = m.str();
    return plan;
  }
  const InHandCandidate& best = plan.candidates[static_cast<std::size_t>(plan.chosen)];
  plan.status = Status::kOk;
  plan.order = best.order;
  plan.paths = best.paths;
  plan.goals = best.goals;
  plan.swapped_targets = best.swapped_targets;
  plan.peak_force = best.peak_force;
  plan.peak_torque = best.peak_torque;
  for (std::size_t i = 0; i < 2; ++i) {
    ContactPath& cp = plan.contact_paths[i];
    cp.clear();
    if (options.exact_endpoints) {
      const ContactWaypoint& w0 = best.paths[i].waypoints.front();
      if ((w0.p_T - problem.start[i].p).norm() > 1e-12) {
        cp.push_back({problem.start[i].p, plan.starts[i].theta});
      }
    }
    cp.insert(cp.end(), best.paths[i].waypoints.begin(), best.paths[i].waypoints.end());
    if (options.exact_endpoints) {
      const Vector2 p_star = problem.targets[best.swapped_targets ? 1 - i : i];
      if ((cp.back().p_T - p_star).norm() > 1e-12) cp.push_back({p_star, cp.back().theta});
    }
  }
  return plan;
}

}  // namespace wrench_balancing::planning
