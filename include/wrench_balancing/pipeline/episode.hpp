#pragma once
/// @file
/// One simulated episode of the whole system on the mock backend, set up from a scenario file:
/// the cell (tray, objects, events, faults, noise), the StandardPlanner and the Balancer. Used by
/// `wrench_balancing simulate` and `reproduce`, by the tests, and as an example of wiring.

#include <string>
#include <vector>

#include <wrench_balancing/mock/mock_cell.hpp>
#include <wrench_balancing/pipeline/balancer.hpp>
#include <wrench_balancing/pipeline/standard_planner.hpp>
#include <wrench_balancing/scenario/scenario.hpp>

namespace wrench_balancing::pipeline {

/// The mock cell described by a scenario (tray, gripper, objects, events, grasps, tray pose,
/// sensor noise, seed, faults).
mock::MockCellConfig mock_config_from(const scenario::Scenario& s);
/// The planner described by a scenario (weights, regions, multi-start, DMG, ordering, limits).
StandardPlannerConfig planner_config_from(const scenario::Scenario& s);
/// The Balancer's options for a scenario run on `cell` (its tools are the "calibrated" ones).
BalancerOptions balancer_options_from(const scenario::Scenario& s,
                                      const mock::MockCellConfig& cell);

/// One row of an episode's trace, sampled every EpisodeOptions::trace_period.
struct TraceSample {
  double t = 0.0;
  BalancerState state = BalancerState::kIdle;
  int moving_arm = -1;
  double force_error = 0.0;                           ///< measured |f_e| [N]
  double torque_error = 0.0;                          ///< measured |tau_e| [N m]
  double true_force_error = 0.0;                      ///< simulation truth |f_e| [N]
  double true_torque_error = 0.0;                     ///< simulation truth |tau_e| [N m]
  std::array<double, 2> arm_force{};                  ///< truth |f_i| [N]
  std::array<double, 2> arm_torque{};                 ///< truth |tau_i| [N m]
  std::array<planning::ContactWaypoint, 2> grasps{};  ///< truth
  Vector2 p_com_estimate = Vector2::Zero();
  Vector2 p_com_true = Vector2::Zero();
};

struct EpisodeOptions {
  double duration = 0.0;         ///< simulated time [s]; <= 0: the scenario's duration
  double trace_period = 0.02;    ///< [s]
  bool request_at_start = true;  ///< ask for a balance at t = 0 (else only auto re-balancing)
  /// Stop as soon as the first request has finished and no re-balance is pending.
  bool stop_when_done = false;
  double settle_after_done = 0.5;  ///< with stop_when_done, run this long after [s]
};

/// A finished request, with the plan's key facts.
struct RequestRecord {
  BalanceReport report;
  std::array<planning::ContactPath, 2> paths{};  ///< empty when nothing moved
  std::array<int, 2> order{0, 1};
  std::string plan_message;
  double predicted_peak_force = 0.0;  ///< max over arms [N]
};

struct EpisodeResult {
  std::vector<RequestRecord> requests;  ///< every finished balancing request, in order
  std::vector<TraceSample> trace;
  std::vector<Event> events;
  mock::MockTruth initial_truth;
  mock::MockTruth final_truth;
  double simulated_time = 0.0;  ///< [s]
  double wall_time_ms = 0.0;    ///< [ms]
  double max_arm_force = 0.0;   ///< truth, over time and arms [N]
  double max_arm_torque = 0.0;  ///< truth [N m]
  bool dropped = false;         ///< the tray was dropped (episode failed)
  /// "balanced", "already_balanced", "plan_rejected", "estimation_failed", "aborted",
  /// "dropped" or "none".
  std::string outcome;
};

/// Runs one episode with a StandardPlanner configured from the scenario (planner_config_from).
/// Throws std::invalid_argument for an invalid scenario.
EpisodeResult run_episode(const scenario::Scenario& s, const EpisodeOptions& options = {});

/// Runs one episode with the caller's planner: a series of episodes on the same tray and gripper
/// can share one StandardPlanner (its DMG is built once), or a custom BalancePlanner can be
/// tried on the mock. The planner must describe the scenario's tray and gripper.
EpisodeResult run_episode(const scenario::Scenario& s, BalancePlanner& planner,
                          const EpisodeOptions& options = {});

}  // namespace wrench_balancing::pipeline
