#pragma once
/// @file
/// A parallel-jaw gripper pinching the tray's edge. Gripper frame G (see docs/conventions.md):
/// z_G is the approach direction (from the palm toward the fingertips), x_G the closing direction
/// of the fingers, origin at the tool centre point (TCP): the middle of the finger pads at the
/// contact. In the tray plane, a grasp is a contact point p (where the TCP is) and an approach
/// angle theta: z_G = (cos theta, sin theta, 0) in T, pointing into the tray.
///
/// The one gripper geometry of the library. Along z_G, measured from the TCP [m]:
///   - the fingertips at +tip_beyond_tcp (the pads' far edge: the fingers reach that far into
///     the tray beyond the contact point);
///   - the finger joints at -max_grasp_depth() = tip_beyond_tcp - finger_length;
///   - the palm from the finger joints back to -(max_grasp_depth() + palm_length).
/// The DMG's footprint (planning/footprint.hpp), the motion layer's TCP (motion/yumi_model.hpp
/// puts the TCP on the contact) and the simulated cells' collision checks all use these numbers.
/// Defaults: the YuMi SmartGripper (docs/yumi_facts.md).

#include <cmath>
#include <string>

#include <wrench_balancing/core/assert.hpp>

namespace wrench_balancing::model {

struct GripperModel {
  double finger_length = 0.052;     ///< finger body from its joint to the tip [m]
  double finger_width = 0.020;      ///< across the approach direction, in the tray plane [m]
  double finger_thickness = 0.008;  ///< along the closing direction [m]
  double palm_length = 0.084;       ///< palm footprint behind the finger joints, along z_G [m]
  double palm_width = 0.060;        ///< palm footprint across z_G [m]
  double max_opening = 0.050;       ///< widest gap between the fingers [m]
  double max_grip_force = 20.0;     ///< hold force limit [N]
  double min_grip_force = 0.0;      ///< [N]
  double mass = 0.230;              ///< [kg]
  /// How far the fingertips reach beyond the TCP (the pads' contact centre) along z_G [m]
  /// (docs/motion.md).
  double tip_beyond_tcp = 0.006;

  /// The deepest a contact (the TCP) can sit behind the tray's edge: there the finger joints,
  /// and so the palm's front, meet the edge [m].
  double max_grasp_depth() const noexcept { return finger_length - tip_beyond_tcp; }

  /// The YuMi SmartGripper.
  static GripperModel yumi_smart_gripper() { return GripperModel{}; }

  /// Checks the dimensions; throws std::invalid_argument naming the bad field.
  void validate() const {
    auto positive = [](const char* field, double v) {
      if (!(v > 0.0) || !std::isfinite(v)) {
        throw_invalid_argument("GripperModel", field, v, "must be positive and finite");
      }
    };
    positive("finger_length", finger_length);
    positive("finger_width", finger_width);
    positive("finger_thickness", finger_thickness);
    positive("palm_length", palm_length);
    positive("palm_width", palm_width);
    positive("max_opening", max_opening);
    positive("max_grip_force", max_grip_force);
    if (!(tip_beyond_tcp >= 0.0) || !(tip_beyond_tcp < finger_length)) {
      throw_invalid_argument("GripperModel", "tip_beyond_tcp", tip_beyond_tcp,
                             "must be in [0, finger_length)");
    }
    if (!(min_grip_force >= 0.0) || min_grip_force > max_grip_force) {
      throw_invalid_argument("GripperModel", "min_grip_force", min_grip_force,
                             "must be in [0, max_grip_force]");
    }
  }
};

}  // namespace wrench_balancing::model
