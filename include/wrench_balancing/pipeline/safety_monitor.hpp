#pragma once
/// @file
/// The safety monitor the Balancer runs on every control tick: per-arm force and torque limits
/// on the load each arm carries, data freshness and finiteness. Real-time: noexcept, no
/// allocation. It judges; the Balancer acts (stops the moving arm and holds). It fails closed:
/// its limits are validated when it is built, and every rule is written so that a NaN reading
/// or limit breaks it (`!(value <= limit)`), never passes it.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include <wrench_balancing/core/wrench.hpp>
#include <wrench_balancing/model/payload.hpp>
#include <wrench_balancing/robot/interfaces.hpp>

namespace wrench_balancing::pipeline {

struct SafetyLimits {
  std::array<model::ArmLoadLimits, 2> arms{};
  double max_wrench_age = 0.050;       ///< a wrench older than this is stale [s]
  double max_pose_age = 1.0;           ///< a tray pose older than this is stale [s]
  double max_joint_state_age = 0.050;  ///< [s]

  /// Throws std::invalid_argument naming the field unless every limit is positive and finite.
  void validate() const {
    for (std::size_t i = 0; i < 2; ++i) {
      arms[i].validate("SafetyLimits.arms[" + std::to_string(i) + "]");
    }
    const std::pair<const char*, double> ages[] = {{"max_wrench_age", max_wrench_age},
                                                   {"max_pose_age", max_pose_age},
                                                   {"max_joint_state_age", max_joint_state_age}};
    for (const auto& [field, value] : ages) {
      if (!(value > 0.0) || !std::isfinite(value)) {
        throw_invalid_argument("SafetyLimits", field, value, "must be positive and finite [s]");
      }
    }
  }
};

enum class SafetyRule : std::uint8_t {
  kNone = 0,
  kForceLimit,
  kTorqueLimit,
  kStaleWrench,
  kStaleJointState,
  kStaleTrayPose,
  kNonFinite,
  kSensorFault,
};

constexpr std::string_view to_string(SafetyRule r) noexcept {
  switch (r) {
    case SafetyRule::kNone:
      return "none";
    case SafetyRule::kForceLimit:
      return "force_limit";
    case SafetyRule::kTorqueLimit:
      return "torque_limit";
    case SafetyRule::kStaleWrench:
      return "stale_wrench";
    case SafetyRule::kStaleJointState:
      return "stale_joint_state";
    case SafetyRule::kStaleTrayPose:
      return "stale_tray_pose";
    case SafetyRule::kNonFinite:
      return "non_finite";
    case SafetyRule::kSensorFault:
      return "sensor_fault";
  }
  return "unknown";
}

/// The first rule broken, the arm concerned (-1 for the tray pose), the value and the limit.
struct SafetyVerdict {
  SafetyRule rule = SafetyRule::kNone;
  int arm = -1;
  double value = 0.0;
  double limit = 0.0;
  bool ok() const noexcept { return rule == SafetyRule::kNone; }
};

/// What the monitor looks at in one tick.
struct SafetyInputs {
  robot::Time now = 0.0;
  /// The load on each gripper: the tray's wrench at the grasp point (after preprocessing).
  std::array<Wrench, 2> load{};
  std::array<robot::Time, 2> wrench_stamp{};
  std::array<robot::SampleStatus, 2> wrench_status{robot::SampleStatus::kOk,
                                                   robot::SampleStatus::kOk};
  std::array<robot::Time, 2> joint_stamp{};
  robot::Time tray_pose_stamp = 0.0;
  bool tray_pose_valid = true;
};

class SafetyMonitor {
 public:
  /// Throws std::invalid_argument for invalid limits (SafetyLimits::validate).
  explicit SafetyMonitor(const SafetyLimits& limits = {}) : limits_(limits) { limits_.validate(); }

  const SafetyLimits& limits() const noexcept { return limits_; }

  /// Checks every rule, in order: sensor fault, non-finite data, staleness, load limits.
  SafetyVerdict check(const SafetyInputs& in) const noexcept {
    for (int i = 0; i < 2; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (in.wrench_status[k] == robot::SampleStatus::kFault) {
        return {SafetyRule::kSensorFault, i, 0.0, 0.0};
      }
      if (!in.load[k].all_finite() || !std::isfinite(in.wrench_stamp[k])) {
        return {SafetyRule::kNonFinite, i, 0.0, 0.0};
      }
      const double wrench_age = in.now - in.wrench_stamp[k];
      if (in.wrench_status[k] == robot::SampleStatus::kMissing ||
          !(wrench_age <= limits_.max_wrench_age)) {
        return {SafetyRule::kStaleWrench, i, wrench_age, limits_.max_wrench_age};
      }
      const double joint_age = in.now - in.joint_stamp[k];
      if (!std::isfinite(joint_age) || !(joint_age <= limits_.max_joint_state_age)) {
        return {SafetyRule::kStaleJointState, i, joint_age, limits_.max_joint_state_age};
      }
    }
    const double pose_age = in.now - in.tray_pose_stamp;
    if (!in.tray_pose_valid || !std::isfinite(pose_age) || !(pose_age <= limits_.max_pose_age)) {
      return {SafetyRule::kStaleTrayPose, -1, pose_age, limits_.max_pose_age};
    }
    for (int i = 0; i < 2; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double f = in.load[k].force().norm();
      if (!(f <= limits_.arms[k].max_force)) {
        return {SafetyRule::kForceLimit, i, f, limits_.arms[k].max_force};
      }
      const double tau = in.load[k].torque().norm();
      if (!(tau <= limits_.arms[k].max_torque)) {
        return {SafetyRule::kTorqueLimit, i, tau, limits_.arms[k].max_torque};
      }
    }
    return {};
  }

 private:
  SafetyLimits limits_;
};

}  // namespace wrench_balancing::pipeline
