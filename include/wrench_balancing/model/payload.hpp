#pragma once
/// @file
/// What one arm may carry: the payload limits on the load the tray puts on its gripper. Shared by
/// the safety monitor (pipeline/), the planners' load checks and the simulated backends, whose
/// physics drop the tray beyond them.

#include <cmath>
#include <string>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/types.hpp>

namespace wrench_balancing::model {

/// Limits of one arm on the load the tray puts on its gripper (tool weight already removed).
struct ArmLoadLimits {
  /// Force limit [N]: the YuMi's 0.5 kg payload less the 0.23 kg SmartGripper, times g
  /// (docs/yumi_facts.md).
  double max_force = (0.5 - 0.23) * kStandardGravity;
  /// Torque limit about the grasp point [N m]; not published by ABB, an assumption (see
  /// docs/pipeline.md): 0.5 kg at 6 cm.
  double max_torque = 0.5 * kStandardGravity * 0.06;

  /// Throws std::invalid_argument naming the field (`where`.max_force / .max_torque) unless
  /// both limits are positive and finite: a NaN limit would make every comparison false.
  void validate(const std::string& where = "ArmLoadLimits") const {
    if (!(max_force > 0.0) || !std::isfinite(max_force)) {
      throw_invalid_argument(where, "max_force", max_force, "must be positive and finite [N]");
    }
    if (!(max_torque > 0.0) || !std::isfinite(max_torque)) {
      throw_invalid_argument(where, "max_torque", max_torque, "must be positive and finite [N m]");
    }
  }
};

}  // namespace wrench_balancing::model
