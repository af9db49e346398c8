// How a controller author wires a robot into the Balancer: here the mock backend stands in for
// the robot (implement robot::Arm, Gripper, WrenchSensor, TrayPoseSource and Clock for yours).
// A 150 g mug sits off-centre on the paper's tray; the Balancer estimates the COM, plans, and
// slides one gripper at a time until the load is balanced.

#include <cstdio>

#include <wrench_balancing/mock/mock_cell.hpp>
#include <wrench_balancing/pipeline/balancer.hpp>
#include <wrench_balancing/pipeline/standard_planner.hpp>

int main() {
  namespace wb = wrench_balancing;
  // 1. The robot: the mock cell of the paper (YuMi, SmartGrippers, wrist F/T sensors, camera).
  wb::backend::SimCellConfig cell = wb::backend::SimCellConfig::paper_cell();
  cell.objects.push_back(
      wb::model::PlacedObject::box("mug", wb::Vector2(0.06, 0.06), 0.08, 0.08, 0.09, 0.150));
  wb::mock::MockCell robot(cell);

  // 2. The planner: Problem 1 + DMG + motion, for the same tray and gripper.
  wb::pipeline::StandardPlannerConfig planner_config;
  planner_config.tray = cell.tray;
  planner_config.gripper = cell.gripper;
  planner_config.kinematics = cell.kinematics;  // the YuMi's, as the mock's
  wb::pipeline::StandardPlanner planner(planner_config);

  // 3. The Balancer on the robot's interfaces; tools from your calibration.
  wb::pipeline::BalancerOptions options;
  options.kinematics = cell.kinematics;
  options.tools = cell.tools;
  options.tray_thickness = cell.tray.thickness;
  wb::pipeline::Balancer balancer(robot.cell(), planner, options);
  if (balancer.start() != wb::robot::ReturnType::kOk) return 1;

  // 4. Ask for a balance and run the control loop (the mock's clock is simulated time).
  balancer.request_balance();
  while (balancer.completed_requests() == 0 && robot.now() < 30.0) {
    balancer.run_until(robot.now() + 0.5);
  }
  const wb::pipeline::BalanceReport& r = balancer.report();
  std::printf("outcome: %s (%s)\n", wb::pipeline::to_string(r.outcome).data(), r.reason.data());
  std::printf("COM estimate (%.1f, %.1f) mm; planning %.1f ms, execution %.2f s\n",
              1000 * r.p_com.x(), 1000 * r.p_com.y(), r.plan_time_ms, r.execution_time);
  std::printf("|tau_e| %.4f -> %.4f N m, |f_e| %.3f -> %.3f N (measured)\n", r.initial_torque_error,
              r.final_torque_error, r.initial_force_error, r.final_force_error);
  return r.outcome == wb::pipeline::BalanceOutcome::kBalanced ? 0 : 1;
}
