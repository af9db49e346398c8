#include <wrench_balancing/pipeline/episode.hpp>

#include <algorithm>
#include <chrono>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/motion/sliding_motion.hpp>

namespace wrench_balancing::pipeline {
namespace {
constexpr std::size_t k(int i) { return static_cast<std::size_t>(i); }
}  // namespace

mock::MockCellConfig mock_config_from(const scenario::Scenario& s) {
  mock::MockCellConfig c = mock::MockCellConfig::paper_cell();
  c.tray = s.tray;
  c.gripper = s.gripper;
  c.objects = s.objects;
  if (s.robot.X_BT) c.X_BT = *s.robot.X_BT;
  if (s.grasps.initial) {
    for (int i = 0; i < 2; ++i) {
      c.initial_grasps[k(i)] = {(*s.grasps.initial)[k(i)].p, (*s.grasps.initial)[k(i)].theta};
    }
  }
  for (const auto& e : s.simulation.events) {
    mock::ObjectEvent event;
    event.t = e.t;
    if (e.add) {
      event.add = true;
      event.object = *e.add;
    } else if (e.remove) {
      event.add = false;
      event.name = *e.remove;
    }
    c.events.push_back(event);
  }
  c.force_noise = s.simulation.force_noise;
  c.torque_noise = s.simulation.torque_noise;
  c.seed = s.simulation.seed;
  const double payload_force = (s.robot.payload - s.gripper.mass) * kStandardGravity;
  for (auto& p : c.payload) p.max_force = payload_force;
  for (auto& tool : c.tools) tool.mass = s.gripper.mass;
  return c;
}

StandardPlannerConfig planner_config_from(const scenario::Scenario& s) {
  StandardPlannerConfig p;
  p.tray = s.tray;
  p.gripper = s.gripper;
  p.weights = s.balancing.weights;
  p.regions = s.grasp_regions();
  p.regions_set = true;
  p.multistart = s.balancing.multistart;
  p.dmg.resolution = s.planning.resolution;
  p.dmg.angle_samples =
      static_cast<std::size_t>(std::max(4.0, std::round(kTwoPi / s.planning.angle_resolution)));
  p.in_hand.path.policy = s.planning.strict_obstacles ? planning::ObstaclePolicy::kRemove
                                                      : planning::ObstaclePolicy::kPenalize;
  p.in_hand.path.penalty_factor = s.planning.obstacle_cost;
  p.in_hand.mode = s.planning.ordering == "paper" ? planning::OrderingMode::kPaper
                                                  : planning::OrderingMode::kLoadAware;
  const pipeline::ArmLoadLimits limits;
  const double payload_force = (s.robot.payload - s.gripper.mass) * kStandardGravity;
  p.in_hand.limits.max_force = {payload_force, payload_force};
  p.in_hand.limits.max_torque = {limits.max_torque, limits.max_torque};
  return p;
}

BalancerOptions balancer_options_from(const scenario::Scenario& s,
                                      const mock::MockCellConfig& cell) {
  BalancerOptions o;
  o.tools = cell.tools;
  o.tray_thickness = s.tray.thickness;
  o.estimator.filter.observation_covariance = s.estimation.observation_noise * Matrix3::Identity();
  o.estimator.filter.process_noise = s.estimation.process_noise * Matrix2::Identity();
  const double payload_force = (s.robot.payload - s.gripper.mass) * kStandardGravity;
  for (auto& a : o.safety.arms) a.max_force = payload_force;
  o.force_weight = s.balancing.weights.alpha > 0.0 ? 1.0 : 0.0;
  o.torque_weight = s.balancing.weights.beta > 0.0 ? 10.0 : 0.0;
  return o;
}

EpisodeResult run_episode(const scenario::Scenario& s, const EpisodeOptions& options) {
  StandardPlanner planner(planner_config_from(s));
  return run_episode(s, planner, options);
}

EpisodeResult run_episode(const scenario::Scenario& s, BalancePlanner& planner,
                          const EpisodeOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const mock::MockCellConfig cell_config = mock_config_from(s);
  mock::MockCell sim(cell_config);
  Balancer balancer(sim.cell(), planner, balancer_options_from(s, cell_config));
  EpisodeResult result;
  result.initial_truth = sim.truth();
  if (balancer.start() != robot::ReturnType::kOk) {
    throw std::runtime_error("run_episode: the mock cell did not start");
  }
  if (options.request_at_start) balancer.request_balance();
  const double duration = options.duration > 0.0 ? options.duration : s.simulation.duration;
  const double dt = balancer.options().control_period;
  double next_trace = 0.0;
  int seen_requests = 0;
  double done_at = -1.0;
  while (sim.now() < duration - 1e-9) {
    balancer.tick();
    const mock::MockTruth& truth = sim.truth();
    if (sim.now() + 1e-12 >= next_trace) {
      next_trace += options.trace_period;
      const BalancerTelemetry& tm = balancer.telemetry();
      TraceSample row;
      row.t = sim.now();
      row.state = balancer.state();
      row.moving_arm = tm.moving_arm;
      row.force_error = tm.f_e.norm();
      row.torque_error = tm.tau_e.norm();
      row.true_force_error = truth.wrenches.f_e.norm();
      row.true_torque_error = truth.wrenches.tau_e.norm();
      row.arm_force = truth.arm_force;
      row.arm_torque = truth.arm_torque;
      row.grasps = truth.contacts;
      row.p_com_estimate = tm.p_com.head<2>();
      row.p_com_true = truth.load.p_com.head<2>();
      result.trace.push_back(row);
    }
    result.max_arm_force = std::max({result.max_arm_force, truth.arm_force[0], truth.arm_force[1]});
    result.max_arm_torque =
        std::max({result.max_arm_torque, truth.arm_torque[0], truth.arm_torque[1]});
    if (balancer.completed_requests() > seen_requests) {
      seen_requests = balancer.completed_requests();
      RequestRecord record;
      record.report = balancer.report();
      if (const BalancePlan* plan = balancer.last_plan()) {
        record.plan_message = plan->message;
        if (plan->status == Status::kOk) {
          record.paths = plan->paths;
          record.order = plan->order;
          record.predicted_peak_force = std::max(plan->peak_force[0], plan->peak_force[1]);
        }
      }
      result.requests.push_back(record);
      done_at = sim.now();
    }
    if (truth.dropped) break;
    if (options.stop_when_done && done_at >= 0.0 && balancer.state() == BalancerState::kIdle &&
        sim.now() - done_at >= options.settle_after_done) {
      break;
    }
    if (balancer.state() == BalancerState::kAborted && done_at >= 0.0 &&
        sim.now() - done_at >= options.settle_after_done && options.stop_when_done) {
      break;
    }
    sim.advance_to(sim.now() + dt);
  }
  result.final_truth = sim.truth();
  result.events = balancer.log().events();
  result.simulated_time = sim.now();
  result.dropped = sim.truth().dropped;
  if (result.dropped) {
    result.outcome = "dropped";
  } else if (result.requests.empty()) {
    result.outcome = balancer.state() == BalancerState::kAborted ? "aborted" : "none";
  } else {
    result.outcome = std::string(to_string(result.requests.back().report.outcome));
  }
  result.wall_time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start)
          .count();
  return result;
}

}  // namespace wrench_balancing::pipeline
