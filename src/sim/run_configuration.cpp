#include <wrench_balancing/sim/run_configuration.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/mock/mock_cell.hpp>
#if WRENCH_BALANCING_HAVE_MUJOCO
#include <wrench_balancing/mujoco/mujoco_cell.hpp>
#endif

namespace wrench_balancing::sim {
namespace {

constexpr std::size_t k(int i) { return static_cast<std::size_t>(i); }

backend::SimCellConfig cell_config_from(const scenario::Scenario& s,
                                        const model::ArmLoadLimits& limits) {
  backend::SimCellConfig c = backend::SimCellConfig::paper_cell();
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
    backend::ObjectEvent event;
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
  c.grasp_stiffness = s.simulation.grasp_stiffness;
  c.seed = s.simulation.seed;
  c.payload = {limits, limits};
  for (auto& tool : c.tools) tool.mass = s.gripper.mass;
  return c;
}

pipeline::StandardPlannerConfig planner_config_from(const scenario::Scenario& s,
                                                    const model::ArmLoadLimits& limits) {
  pipeline::StandardPlannerConfig p;
  p.tray = s.tray;
  p.gripper = s.gripper;
  // The objects on the tray at the start are DMG obstacles for every plan (objects put down
  // later by scripted events are not: the planner knows only what the scenario says is there).
  p.known_objects = s.objects;
  p.weights = s.balancing.weights;
  p.torque_tie_break = s.balancing.torque_tie_break;
  p.force_tie_break = s.balancing.force_tie_break;
  p.regions = s.grasp_regions();
  p.regions_set = true;
  p.multistart = s.balancing.multistart;
  p.dmg = s.dmg_options();
  p.in_hand.path.policy = s.planning.strict_obstacles ? planning::ObstaclePolicy::kRemove
                                                      : planning::ObstaclePolicy::kPenalize;
  p.in_hand.path.penalty_factor = s.planning.obstacle_cost;
  p.in_hand.mode = s.planning.ordering;
  // The Balancer refuses a plan whose predicted peak load passes load_margin x the limit, so
  // load-aware ordering chooses among the candidates within that same bound.
  const double margin = pipeline::BalancerOptions{}.load_margin;
  p.in_hand.limits.max_force = {margin * limits.max_force, margin * limits.max_force};
  p.in_hand.limits.max_torque = {margin * limits.max_torque, margin * limits.max_torque};
  return p;
}

pipeline::BalancerOptions balancer_options_from(const scenario::Scenario& s,
                                                const backend::SimCellConfig& cell,
                                                const model::ArmLoadLimits& limits) {
  pipeline::BalancerOptions o;
  o.tools = cell.tools;
  o.kinematics = cell.kinematics;
  o.tray_thickness = s.tray.thickness;
  o.estimator.filter.observation_covariance = s.estimation.observation_noise * Matrix3::Identity();
  o.estimator.filter.process_noise = s.estimation.process_noise * Matrix2::Identity();
  o.safety.arms = {limits, limits};
  // The Balancer judges a move by the errors the user balances for.
  o.force_weight = s.balancing.weights.alpha > 0.0 ? 1.0 : 0.0;
  o.torque_weight = s.balancing.weights.beta > 0.0 ? 10.0 : 0.0;
  return o;
}

}  // namespace

std::optional<Backend> parse_backend(std::string_view name) noexcept {
  if (name == "mock") return Backend::kMock;
  if (name == "mujoco") return Backend::kMujoco;
  return std::nullopt;
}

bool backend_available(Backend backend) noexcept {
  switch (backend) {
    case Backend::kMock:
      return true;
    case Backend::kMujoco:
      return WRENCH_BALANCING_HAVE_MUJOCO != 0;
  }
  return false;
}

model::ArmLoadLimits arm_load_limits(const scenario::Scenario& s) {
  model::ArmLoadLimits limits;
  limits.max_force = (s.robot.payload - s.gripper.mass) * kStandardGravity;
  if (!(limits.max_force > 0.0)) {
    throw_invalid_argument(s.source, "robot.payload_kg", s.robot.payload,
                           "must exceed the gripper's mass (" + std::to_string(s.gripper.mass) +
                               " kg): the payload counts the gripper");
  }
  return limits;
}

namespace {

// Refuses, before anything moves, a load that the two arms cannot carry at any grasp: together
// they carry at most twice one arm's force limit, whatever the split. Checked for the load at
// the start and after every scripted event.
void check_carriable(const scenario::Scenario& s, const model::ArmLoadLimits& limits) {
  const double capacity = 2.0 * limits.max_force;
  auto check = [&](const model::TrayLoad& load, const std::string& when) {
    const double weight = load.f_com.norm();
    if (weight > capacity) {
      std::ostringstream m;
      m << "the load " << when << " weighs " << weight << " N (" << load.mass
        << " kg); two arms carry at most 2 x " << limits.max_force << " N = " << capacity
        << " N at any grasp (robot.payload_kg less the gripper's mass, per arm)";
      throw_invalid_argument(s.source, m.str());
    }
  };
  check(s.resolved_load(), "at the start");
  if (s.load.com) return;  // an explicit load does not change with the events
  std::vector<model::PlacedObject> objects = s.objects;
  for (const scenario::SimulationEvent& e : s.simulation.events) {
    if (e.add) objects.push_back(*e.add);
    if (e.remove) {
      objects.erase(
          std::remove_if(objects.begin(), objects.end(),
                         [&](const model::PlacedObject& o) { return o.name == *e.remove; }),
          objects.end());
    }
    std::ostringstream when;
    when << "at t = " << e.t << " s";
    check(model::combined_load(s.tray, objects), when.str());
  }
}

}  // namespace

RunConfiguration configure(const scenario::Scenario& s) {
  const model::ArmLoadLimits limits = arm_load_limits(s);
  check_carriable(s, limits);
  RunConfiguration r;
  r.cell = cell_config_from(s, limits);
  r.planner = planner_config_from(s, limits);
  r.planner.kinematics = r.cell.kinematics;
  r.balancer = balancer_options_from(s, r.cell, limits);
  r.duration = s.simulation.duration;
  return r;
}

std::unique_ptr<backend::SimulatedCell> make_cell(Backend backend,
                                                  const backend::SimCellConfig& config) {
  switch (backend) {
    case Backend::kMock:
      return std::make_unique<mock::MockCell>(config);
    case Backend::kMujoco:
#if WRENCH_BALANCING_HAVE_MUJOCO
      return std::make_unique<mujoco::MujocoCell>(config);
#else
      throw_invalid_argument("make_cell", "backend", "mujoco",
                             "this build has no MuJoCo backend: install libmujoco-dev and "
                             "libqhull-dev and configure with WRENCH_BALANCING_WITH_MUJOCO=ON");
#endif
  }
  throw_invalid_argument("make_cell", "backend", static_cast<int>(backend), "unknown backend");
}

std::string mujoco_mjcf(const backend::SimCellConfig& config) {
#if WRENCH_BALANCING_HAVE_MUJOCO
  return mujoco::MujocoCell(config).mjcf();
#else
  (void)config;
  throw_invalid_argument("mujoco_mjcf", "backend", "mujoco",
                         "this build has no MuJoCo backend: install libmujoco-dev and "
                         "libqhull-dev and configure with WRENCH_BALANCING_WITH_MUJOCO=ON");
#endif
}

}  // namespace wrench_balancing::sim
