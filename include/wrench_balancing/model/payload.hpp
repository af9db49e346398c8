#pragma once
/// @file
/// What one arm may carry: the payload limits on the load the tray puts on its gripper. Shared by
/// the safety monitor (pipeline/), the planners' load checks and the simulated backends, whose
/// physics drop the tray beyond them.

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
};

}  // namespace wrench_balancing::model
