#include <wrench_balancing/backend/simulated_cell.hpp>

#include <wrench_balancing/core/angles.hpp>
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

}  // namespace wrench_balancing::backend
