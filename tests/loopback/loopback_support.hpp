#pragma once
// Shared by the loopback tests: the paper cell with a cup off-centre (the fault episodes' cell,
// tests/episodes/fault_episodes_test.cpp), the Balancer options that match it, and one
// StandardPlanner per test process.

#include <memory>

#include <wrench_balancing/backend/simulated_cell.hpp>
#include <wrench_balancing/pipeline/balancer.hpp>
#include <wrench_balancing/pipeline/standard_planner.hpp>

namespace wrench_balancing::loopback::test {

inline backend::SimCellConfig cup_cell() {
  backend::SimCellConfig config = backend::SimCellConfig::paper_cell();
  config.objects.push_back(
      model::PlacedObject::box("cup", Vector2(0.06, 0.05), 0.05, 0.05, 0.08, 0.1));
  return config;
}

inline pipeline::BalancerOptions balancer_options(const backend::SimCellConfig& config) {
  pipeline::BalancerOptions options;
  options.tools = config.tools;
  options.tray_thickness = config.tray.thickness;
  return options;
}

/// The paper tray's planner, built once per test process (its DMG takes a while).
inline pipeline::StandardPlanner& shared_planner() {
  static pipeline::StandardPlanner planner{pipeline::StandardPlannerConfig{}};
  return planner;
}

}  // namespace wrench_balancing::loopback::test
