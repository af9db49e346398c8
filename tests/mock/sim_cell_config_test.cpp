// SimCellConfig::validate(), which both simulated cells call before they build anything: each
// broken field is refused by name, NaN included (fail closed, never a silently disabled rule).
#include <wrench_balancing/mock/mock_cell.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace wrench_balancing::mock {
namespace {

using backend::SimCellConfig;

TEST(SimCellConfig, EveryBrokenFieldIsRefusedByName) {
  const double nan = std::nan("");
  using Edit = std::function<void(SimCellConfig&)>;
  const std::vector<std::pair<std::string, Edit>> cases{
      {"sensor_rate", [&](SimCellConfig& c) { c.sensor_rate = nan; }},
      {"vision_rate", [&](SimCellConfig& c) { c.vision_rate = 0.0; }},
      {"physics_dt", [&](SimCellConfig& c) { c.physics_dt = -0.004; }},
      {"max_reference_jump", [&](SimCellConfig& c) { c.max_reference_jump = nan; }},
      {"hold_force_min", [&](SimCellConfig& c) { c.hold_force_min = 6.0; }},  // below slide max
      {"slide_force_max", [&](SimCellConfig& c) { c.slide_force_max = nan; }},
      {"drag_tolerance", [&](SimCellConfig& c) { c.drag_tolerance = nan; }},
      {"contact_tolerance", [&](SimCellConfig& c) { c.contact_tolerance = 0.0; }},
      {"force_noise", [&](SimCellConfig& c) { c.force_noise = -0.1; }},
      {"torque_noise", [&](SimCellConfig& c) { c.torque_noise = nan; }},
      {"vision_position_noise", [&](SimCellConfig& c) { c.vision_position_noise = nan; }},
      {"vision_rotation_noise", [&](SimCellConfig& c) { c.vision_rotation_noise = INFINITY; }},
      {"arm_time_constant", [&](SimCellConfig& c) { c.arm_time_constant = nan; }},
      {"gripper_latency", [&](SimCellConfig& c) { c.gripper_latency = -1.0; }},
      {"tools[1].mass", [&](SimCellConfig& c) { c.tools[1].mass = nan; }},
      {"tools[0].p_SoC", [&](SimCellConfig& c) { c.tools[0].bias_S.force().x() = nan; }},
      {"initial_grasps[1]", [&](SimCellConfig& c) { c.initial_grasps[1].theta = nan; }},
      {"X_BT", [&](SimCellConfig& c) { c.X_BT.translation().z() = nan; }},
      {"payload[0]", [&](SimCellConfig& c) { c.payload[0].max_force = nan; }},
      {"faults[0].start",
       [&](SimCellConfig& c) {
         c.faults.push_back(backend::Fault::on_arm(backend::FaultKind::kSensorSpike, 2.0, 1.0, 0));
       }},
      {"faults[0].arm",
       [&](SimCellConfig& c) {
         c.faults.push_back(backend::Fault::on_arm(backend::FaultKind::kSensorSpike, 0.0, 1.0, 2));
       }},
      {"events[0].t",
       [&](SimCellConfig& c) {
         backend::ObjectEvent e;
         e.t = nan;
         c.events.push_back(e);
       }},
  };
  for (const auto& [field, edit] : cases) {
    SimCellConfig config = SimCellConfig::paper_cell();
    edit(config);
    try {
      MockCell cell(config);
      ADD_FAILURE() << field << ": accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << field << ": " << e.what();
    }
  }
  EXPECT_NO_THROW(SimCellConfig::paper_cell().validate());
}

}  // namespace
}  // namespace wrench_balancing::mock
