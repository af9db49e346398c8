#pragma once
/// @file
/// The paper's planning pipeline (Section III-C) as a BalancePlanner:
///   0. (beyond the paper) each arm's reach over the DMG at the request's tray pose, by IK
///      (motion/reach_map.hpp): when Problem 1's optimum is out of an arm's reach, Problem 1 is
///      solved again on its regions cut to the reachable parts; Algorithm 1 never enters a node
///      the arm cannot reach; a path the IK still refuses part-way is replanned without the
///      nodes where it failed;
///   1. Problem 1 (eq. 10-11) by multi-start SLSQP from the current grasps -> p1*, p2*;
///   2. target nodes and angles on the DMG, Algorithm 1 (load-aware by default) -> contact
///      paths and the arm order;
///   3. for each arm, contact path -> gripper poses -> IK -> a time-parameterised trajectory;
///   4. the execution plan (loosen, slide, grip; one arm at a time).
/// Beyond the paper, the loads are predicted with the wrench model at every interpolated
/// configuration of the whole sequence (not only at the end), for the Balancer's checks.
/// The DMG is built once, in the constructor.

#include <memory>
#include <string>
#include <vector>

#include <wrench_balancing/model/gripper.hpp>
#include <wrench_balancing/model/tray.hpp>
#include <wrench_balancing/motion/execution_plan.hpp>
#include <wrench_balancing/motion/reach_map.hpp>
#include <wrench_balancing/motion/sliding_motion.hpp>
#include <wrench_balancing/optimization/balancing_solver.hpp>
#include <wrench_balancing/optimization/grasp_region.hpp>
#include <wrench_balancing/pipeline/balance_planner.hpp>
#include <wrench_balancing/planning/dmg.hpp>
#include <wrench_balancing/planning/in_hand_planner.hpp>

namespace wrench_balancing::pipeline {

struct StandardPlannerConfig {
  model::TrayModel tray = model::TrayModel::paper_tray();
  model::GripperModel gripper = model::GripperModel::yumi_smart_gripper();
  /// Objects the planner knows about (e.g. seen by the camera): DMG obstacles.
  std::vector<model::PlacedObject> known_objects;
  /// How far the planned finger and palm stay from every known object [m] (their footprints
  /// grown by it, planning::grown_hull). Executed contacts follow the planned ones only within
  /// the arm's tracking (joint-space interpolation between IK waypoints): with 0, paths that the
  /// planner keeps 0.03-0.07 mm clear touched the objects in 3 of 200 sweep episodes. A gripper
  /// that already stands closer to an object than this gets, for that object and request, its
  /// current gap less 0.1 mm, so that it can move away at all.
  double object_clearance = 0.002;
  optimization::BalancingWeights weights;
  /// With beta = 0, Problem 1 is solved with beta = torque_tie_break * alpha
  /// (optimization::with_torque_tie_break); 0 (default) solves `weights` exactly.
  double torque_tie_break = 0.0;
  /// With alpha = 0, Problem 1 is solved with alpha = force_tie_break * beta
  /// (optimization::with_force_tie_break); 0 (default) solves `weights` exactly.
  double force_tie_break = 0.0;
  /// The grasp regions g_i(p_i) <= 0; default: each grasp on its side, in the graspable band,
  /// without the outline edges in `unreachable_edges`. With `use_reach`, each request cuts them
  /// to the parts the arm reaches.
  optimization::GraspRegions regions;
  bool regions_set = false;  ///< false: side_regions(tray, gripper, ..., unreachable_edges)
  /// Outline edges left out of the default regions (edge i joins vertex i to i+1): a user
  /// override. Reach itself comes from IK (`use_reach`); default none.
  std::vector<std::size_t> unreachable_edges;
  /// Restrict planning to what each arm reaches at the request's tray pose (when the request
  /// asks for motion). Off: the planner finds out in the motion step, as the paper's does.
  bool use_reach = true;
  motion::ReachOptions reach;
  /// With reach: how many times a path the IK refuses part-way is replanned without the nodes
  /// near where it failed (BalancePlan::reach_retries counts them). Also how many times
  /// Algorithm 1 is run again without the nodes where a candidate's turn in place touched an
  /// obstacle (BalancePlan::turn_retries).
  int reach_retries = 8;
  optimization::MultiStartOptions multistart;
  optimization::SolverOptions solver;
  planning::DmgOptions dmg;
  planning::PlannerOptions in_hand;
  /// The cell's arms, for reach and the motion layer's IK and trajectories. Required (the
  /// constructor refuses an empty one): e.g. motion::yumi_kinematics() for the YuMi,
  /// urdf::load_cell_kinematics() for any robot with a URDF.
  motion::CellKinematics kinematics;
  motion::MotionOptions motion;
  motion::GripOptions grip;
};

class StandardPlanner final : public BalancePlanner {
 public:
  /// Builds the DMG of the tray. Throws std::invalid_argument for invalid models or options.
  explicit StandardPlanner(const StandardPlannerConfig& config);
  // The reach cache points into the planner's own DMG and robot model.
  StandardPlanner(const StandardPlanner&) = delete;
  StandardPlanner& operator=(const StandardPlanner&) = delete;

  std::unique_ptr<BalancePlan> plan(const PlanRequest& request) override;

  const planning::Dmg& dmg() const noexcept { return dmg_; }
  const StandardPlannerConfig& config() const noexcept { return config_; }
  /// The weights Problem 1 is solved with (`weights` with the tie-break applied).
  optimization::BalancingWeights solved_weights() const noexcept {
    return optimization::with_tie_breaks(config_.weights, config_.torque_tie_break,
                                         config_.force_tie_break);
  }
  /// The optimiser's answer of the last plan() call (unset when the request gave targets).
  const optimization::BalancingResult& last_optimization() const noexcept { return last_opt_; }
  /// Algorithm 1's problem and answer of the last plan() call.
  const planning::InHandProblem& last_in_hand_problem() const noexcept { return in_hand_problem_; }
  const planning::InHandPlan& last_in_hand() const noexcept { return last_in_hand_; }
  /// The objects the planner avoids (StandardPlannerConfig::known_objects, grown by the last
  /// request's clearances).
  const planning::ObstacleSet& objects() const noexcept { return objects_; }
  /// Replaces StandardPlannerConfig::known_objects: the objects on the tray changed (another
  /// scenario on the same tray, or an object seen put down). The DMG does not depend on them, so
  /// this is cheap; reuse one planner rather than building a DMG per tray load. A request that
  /// carries objects (PlanRequest::objects, from the cell's camera) sets them this way. Not
  /// while plan() runs (e.g. in a Balancer's planning thread).
  void set_known_objects(const std::vector<model::PlacedObject>& objects);
  /// Reach floods computed so far per arm (the cache keeps them while the pose holds).
  std::array<int, 2> reach_floods() const noexcept { return reach_cache_.floods(); }

 private:
  /// Peak predicted loads over the whole sequence (the arms move in `order`, arm order[n] along
  /// *moves[n]) and the balance after it, into `plan`.
  /// Step 0: each arm's reach for `request` into reach_[] (null where reach is not used).
  // True when arm's TCP at its joints is at its grasp (within 1 cm and 0.1 rad, either flip).
  bool holds_grasp(int arm, const PlanRequest& request) const;
  // False (with `message`) when an arm's joints do not hold its grasp at the request's pose.
  bool update_reach(const PlanRequest& request, BalancePlan& plan, std::string& message);
  /// Problem 1's regions cut to reach_[] into reach_regions_ (recut only after a new flood).
  /// Returns false (and sets `message`) when an arm can reach no part of its region.
  bool cut_regions(std::string& message);
  /// How far from a point its DMG node may be [m] (Algorithm 1's grasp_search_distance rule).
  double grasp_search_distance() const noexcept;
  /// True when `arm` reaches a DMG node near p (or reach is not in use for it).
  bool reachable_target(int arm, const Vector2& p) const;
  /// Forbids `arm` the nodes within one DMG cell of p (into retry_masks_, copied from its reach
  /// mask on first use in a request). False when nothing new was forbidden.
  bool forbid_near(int arm, const Vector2& p);
  /// The arm's retry mask, started from its reach mask (or all allowed) on first use in a request.
  planning::NodeMask& retry_mask(int arm);
  /// After Algorithm 1 found no plan: forbids, per arm, the nodes at the grid point of every
  /// blocked turn of its candidates (not its start node). False when nothing new was forbidden.
  bool forbid_blocked_turns();
  /// objects_ for `request`: each known object grown by object_clearance, or by less where a
  /// gripper already stands closer to it (rebuilt only when a clearance changes).
  void update_objects(const PlanRequest& request);

  static void track_loads(const PlanRequest& request, const std::array<int, 2>& order,
                          const std::array<const planning::ContactPath*, 2>& moves,
                          BalancePlan& plan);

  StandardPlannerConfig config_;
  planning::Dmg dmg_;
  planning::InHandWorkspace workspace_;
  planning::ObstacleSet objects_;
  std::vector<double> object_clearances_;  ///< per known object, what objects_ was grown by
  motion::ReachCache reach_cache_;
  std::array<const motion::ArmReach*, 2> reach_{nullptr, nullptr};  ///< this request's, or null
  std::array<int, 2> regions_floods_{-1, -1};         ///< floods the cut regions were made from
  optimization::GraspRegions reach_regions_;          ///< config_.regions cut to the arms' reach
  std::array<planning::NodeMask, 2> retry_masks_;     ///< reach masks plus the refused nodes
  std::array<std::vector<double>, 2> target_angles_;  ///< per node: the angle to aim at
  optimization::BalancingResult last_opt_;
  /// The last request's objects snapshot (PlanRequest::objects) taken into known_objects.
  std::shared_ptr<const std::vector<model::PlacedObject>> seen_objects_;
  planning::InHandProblem in_hand_problem_;
  planning::InHandPlan last_in_hand_;
};

/// The predicted balance of one configuration (eq. 1-9); zeros when degenerate.
PredictedBalance predict_balance(const Vector2& p1, const Vector2& p2, const Vector3& p_com,
                                 const Vector3& f_com);

}  // namespace wrench_balancing::pipeline
