#pragma once
/// @file
/// The ordered steps of a balancing move, executed one arm at a time (the paper's "discrete"
/// bimanual manipulation): for each moving arm in turn, loosen its grip to the sliding force,
/// follow its trajectory, grip again with the hold force; the other arm holds with the hold
/// force throughout. verify_one_arm_holds() checks that at every instant one arm holds.

#include <algorithm>
#include <string>
#include <vector>

#include <wrench_balancing/model/gripper.hpp>
#include <wrench_balancing/motion/sliding_motion.hpp>

namespace wrench_balancing::motion {

/// Gripper forces and timing of the execution plan.
struct GripOptions {
  /// Force of a holding gripper [N]: the SmartGripper's full 20 N, so the static arm resists
  /// the drag of the sliding fingers with the largest friction it can give.
  double hold_force = 20.0;
  /// Force while sliding [N]. 5 N keeps both pads in contact (the pinch still carries the
  /// grasp's torque about the pads) while the drag on the tray, mu * 2 * 5 N ~ 3 N for
  /// aluminium on rubber (mu ~ 0.3), stays a quarter of what the holding arm resists
  /// (mu * 2 * 20 N ~ 12 N).
  double sliding_force = 5.0;
  /// Time for the gripper to settle at a new force [s] (the SmartGripper moves its fingers at
  /// 3..25 mm/s; a force change of a pinched plate needs well under a millimetre).
  double force_change_duration = 0.5;
};

/// What a step does.
enum class StepKind {
  kSetGripForce,      ///< the arm's gripper changes to grip_force
  kFollowTrajectory,  ///< the arm follows its joint trajectory at grip_force
};

/// Stable lower-case name of a StepKind.
constexpr std::string_view to_string(StepKind k) noexcept {
  return k == StepKind::kSetGripForce ? "set_grip_force" : "follow_trajectory";
}

/// One step of the plan.
struct ExecutionStep {
  StepKind kind = StepKind::kSetGripForce;
  planning::Arm arm = planning::Arm::kFirst;
  double start_time = 0.0;  ///< [s] from the plan's start
  double duration = 0.0;    ///< [s]
  double grip_force = 0.0;  ///< target force (set) or force during the step (follow) [N]
  const ArmMotionResult* motion = nullptr;  ///< the trajectory (follow steps); not owned
};

/// The whole move. Meaningful only when status == kOk.
struct ExecutionPlan {
  Status status = Status::kInvalidInput;
  std::vector<ExecutionStep> steps;
  double duration = 0.0;    ///< [s]
  double hold_force = 0.0;  ///< [N]

  /// True when `arm` is static with the hold force at time t (between or outside its steps).
  bool holding(planning::Arm arm, double t) const noexcept {
    double force = hold_force;  // both arms start holding
    for (const ExecutionStep& s : steps) {
      if (s.arm != arm) continue;
      if (t < s.start_time) break;
      if (t < s.start_time + s.duration) return false;  // changing force or moving
      force = s.grip_force;
    }
    return force >= hold_force;
  }
};

/// Builds the plan for the arms in `order` (each a successful ArmMotionResult of a different
/// arm; an arm whose motion has zero duration is skipped). The results must outlive the plan.
/// Throws std::invalid_argument for a failed motion, the same arm twice, or forces outside the
/// gripper's [min_grip_force, max_grip_force] or sliding_force >= hold_force.
inline ExecutionPlan build_execution_plan(const std::vector<const ArmMotionResult*>& order,
                                          const model::GripperModel& gripper = {},
                                          const GripOptions& grip = {}) {
  const char* where = "build_execution_plan";
  gripper.validate();
  const auto in_range = [&](const char* field, double f) {
    if (!(f >= gripper.min_grip_force && f <= gripper.max_grip_force)) {
      throw_invalid_argument(where, field, f,
                             "must be within the gripper's [" +
                                 std::to_string(gripper.min_grip_force) + ", " +
                                 std::to_string(gripper.max_grip_force) + "] N");
    }
  };
  in_range("grip.hold_force", grip.hold_force);
  in_range("grip.sliding_force", grip.sliding_force);
  if (!(grip.sliding_force < grip.hold_force)) {
    throw_invalid_argument(where, "grip.sliding_force", grip.sliding_force,
                           "must be below hold_force");
  }
  if (!(grip.force_change_duration >= 0.0) || !std::isfinite(grip.force_change_duration)) {
    throw_invalid_argument(where, "grip.force_change_duration", grip.force_change_duration,
                           "must be non-negative and finite");
  }
  if (order.size() > 2) throw_invalid_argument(where, "order.size()", order.size(), "must be <= 2");
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::string field = "order[" + std::to_string(i) + "]";
    if (order[i] == nullptr) throw_invalid_argument(where, field, "null", "must point to a motion");
    if (order[i]->status != Status::kOk) {
      throw_invalid_argument(where, field + ".status", to_string(order[i]->status),
                             "only successful motions can be executed");
    }
    if (i == 1 && order[0]->arm == order[1]->arm) {
      throw_invalid_argument(where, field + ".arm", static_cast<int>(order[1]->arm) + 1,
                             "each arm moves at most once per plan");
    }
  }
  ExecutionPlan plan;
  plan.hold_force = grip.hold_force;
  double t = 0.0;
  for (const ArmMotionResult* m : order) {
    if (!(m->duration > 0.0)) continue;
    plan.steps.push_back({StepKind::kSetGripForce, m->arm, t, grip.force_change_duration,
                          grip.sliding_force, nullptr});
    t += grip.force_change_duration;
    plan.steps.push_back(
        {StepKind::kFollowTrajectory, m->arm, t, m->duration, grip.sliding_force, m});
    t += m->duration;
    plan.steps.push_back(
        {StepKind::kSetGripForce, m->arm, t, grip.force_change_duration, grip.hold_force, nullptr});
    t += grip.force_change_duration;
  }
  plan.duration = t;
  plan.status = Status::kOk;
  return plan;
}

/// Result of verify_one_arm_holds().
struct HoldCheck {
  bool ok = true;
  double first_violation_time = -1.0;  ///< [s], -1 when none
};

/// Checks that at every instant of the plan at least one arm holds (static, hold force): at
/// every step boundary and at the middle of every interval between consecutive boundaries.
inline HoldCheck verify_one_arm_holds(const ExecutionPlan& plan) {
  std::vector<double> times{0.0, plan.duration};
  for (const ExecutionStep& s : plan.steps) {
    times.push_back(s.start_time);
    times.push_back(s.start_time + s.duration);
  }
  std::sort(times.begin(), times.end());
  std::vector<double> probes;
  for (std::size_t i = 0; i < times.size(); ++i) {
    probes.push_back(times[i]);
    if (i + 1 < times.size()) probes.push_back(0.5 * (times[i] + times[i + 1]));
  }
  HoldCheck c;
  for (double t : probes) {
    if (!plan.holding(planning::Arm::kFirst, t) && !plan.holding(planning::Arm::kSecond, t)) {
      c.ok = false;
      c.first_violation_time = t;
      return c;
    }
  }
  return c;
}

}  // namespace wrench_balancing::motion
