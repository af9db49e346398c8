#include <wrench_balancing/backend/simulated_cell.hpp>

#include <cmath>
#include <string>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/motion/sliding_motion.hpp>

namespace wrench_balancing::backend {

SimCellConfig SimCellConfig::paper_cell() {
  SimCellConfig c;
  c.X_BT = motion::default_tray_pose();
  c.initial_grasps[0] = {Vector2(-0.13, 0.0), 0.0};  // right arm, approaching along +x
  c.initial_grasps[1] = {Vector2(0.13, 0.0), kPi};   // left arm, approaching along -x
  for (auto& tool : c.tools) {
    // The SmartGripper below the sensor: 0.23 kg, COM 8.2, 11.7, 52 mm in the gripper base,
    // which sits 7 mm below the sensor and turned by pi about z (docs/yumi_facts.md).
    tool.mass = c.gripper.mass;
    tool.p_SoC = Vector3(-0.0082, -0.0117, 0.007 + 0.052);
    tool.bias_S = Wrench(Vector3(0.3, -0.2, 0.5), Vector3(0.01, -0.02, 0.005));
  }
  return c;
}

void SimCellConfig::validate() const {
  constexpr const char* kWhere = "SimCellConfig";
  tray.validate();
  gripper.validate();
  kinematics.validate();
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string arm = "[" + std::to_string(i) + "]";
    grasp_stiffness[i].validate(("SimCellConfig.grasp_stiffness" + arm).c_str());
    payload[i].validate("SimCellConfig.payload" + arm);
    const estimation::ToolParameters& tool = tools[i];
    if (!(tool.mass >= 0.0) || !std::isfinite(tool.mass)) {
      throw_invalid_argument(kWhere, "tools" + arm + ".mass", tool.mass,
                             "must be finite and non-negative");
    }
    if (!tool.p_SoC.allFinite() || !tool.bias_S.all_finite()) {
      throw_invalid_argument(kWhere, "tools" + arm + ".p_SoC/bias_S", "non-finite",
                             "must be finite");
    }
    const planning::ContactWaypoint& g = initial_grasps[i];
    if (!g.p_T.allFinite() || !std::isfinite(g.theta)) {
      throw_invalid_argument(kWhere, "initial_grasps" + arm, "non-finite", "must be finite");
    }
  }
  if (!X_BT.matrix().allFinite()) {
    throw_invalid_argument(kWhere, "X_BT", "non-finite", "must be finite");
  }
  // Every comparison is written so that NaN fails it.
  const std::pair<const char*, double> positive[] = {
      {"sensor_rate", sensor_rate},       {"vision_rate", vision_rate},
      {"physics_dt", physics_dt},         {"max_reference_jump", max_reference_jump},
      {"hold_force_min", hold_force_min}, {"slide_force_max", slide_force_max},
      {"drag_tolerance", drag_tolerance}, {"contact_tolerance", contact_tolerance}};
  for (const auto& [field, value] : positive) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw_invalid_argument(kWhere, field, value, "must be positive and finite");
    }
  }
  const std::pair<const char*, double> non_negative[] = {
      {"force_noise", force_noise},
      {"torque_noise", torque_noise},
      {"vision_position_noise", vision_position_noise},
      {"vision_rotation_noise", vision_rotation_noise},
      {"arm_time_constant", arm_time_constant},
      {"gripper_latency", gripper_latency}};
  for (const auto& [field, value] : non_negative) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      throw_invalid_argument(kWhere, field, value, "must be finite and non-negative");
    }
  }
  if (!(hold_force_min > slide_force_max)) {
    throw_invalid_argument(kWhere, "hold_force_min", hold_force_min,
                           "must exceed slide_force_max (" + std::to_string(slide_force_max) +
                               " N): a grip cannot both hold and slide");
  }
  for (std::size_t k = 0; k < faults.size(); ++k) {
    const Fault& f = faults[k];
    const std::string field = "faults[" + std::to_string(k) + "]";
    if (!(f.start <= f.end) || !std::isfinite(f.start) || std::isnan(f.end)) {
      throw_invalid_argument(kWhere, field + ".start", f.start, "must be finite and <= end");
    }
    if (f.arm < 0 || f.arm > 1) throw_invalid_argument(kWhere, field + ".arm", f.arm, "0 or 1");
    if (!std::isfinite(f.magnitude)) {
      throw_invalid_argument(kWhere, field + ".magnitude", f.magnitude, "must be finite");
    }
  }
  for (std::size_t k = 0; k < events.size(); ++k) {
    if (!std::isfinite(events[k].t)) {
      throw_invalid_argument(kWhere, "events[" + std::to_string(k) + "].t", events[k].t,
                             "must be finite");
    }
  }
}

}  // namespace wrench_balancing::backend
