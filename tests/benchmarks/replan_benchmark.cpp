// One whole replan of the paper's pipeline (Section III): estimate the COM from one second of
// wrist-sensor samples (eq. 12-14, 100 updates), solve Problem 1 (eq. 10-11, multi-start
// SLSQP), plan both sliding paths on the DMG (Algorithm 1, load-aware), IK along each path and
// time-optimal trajectories, and the execution plan. Goal (docs/performance.md):
// <= 5 ms median. The DMG is built once per tray and gripper (StandardPlanner's constructor),
// so it is not part of a replan; its build time is in dmg_benchmark.
//
// The requests come from the mock cell (the arms' real joints on the paper tray) with the COM
// cycled over eight places, so that consecutive replans are different problems.
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include <wrench_balancing/estimation/com_estimator.hpp>
#include <wrench_balancing/mock/mock_cell.hpp>
#include <wrench_balancing/model/wrench_model.hpp>
#include <wrench_balancing/pipeline/standard_planner.hpp>

namespace {

using namespace wrench_balancing;

struct ReplanSetup {
  pipeline::StandardPlanner planner{pipeline::StandardPlannerConfig{}};
  std::vector<pipeline::PlanRequest> requests;
  std::vector<std::vector<estimation::ComMeasurement>> samples;  ///< 1 s at 100 Hz per request

  ReplanSetup() {
    backend::SimCellConfig config = backend::SimCellConfig::paper_cell();
    mock::MockCell sim(config);
    pipeline::PlanRequest base;
    for (std::size_t i = 0; i < 2; ++i) {
      robot::JointState js;
      sim.cell().arms[i]->read(js);
      base.q[i] = js.position;
      base.grasps[i] = config.initial_grasps[i];
    }
    base.X_BT = config.X_BT;
    base.com_covariance = 1e-6 * Matrix2::Identity();
    const double mass = 0.186 + 0.15;  // the tray and a 150 g object
    base.f_com = Vector3(0.0, 0.0, -mass * kStandardGravity);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.02);
    const std::array<Vector2, 8> coms{
        Vector2(0.03, 0.02), Vector2(-0.03, 0.025), Vector2(0.02, -0.02), Vector2(-0.025, -0.015),
        Vector2(0.04, 0.0),  Vector2(0.0, 0.03),    Vector2(-0.04, 0.01), Vector2(0.015, 0.035)};
    for (const Vector2& c : coms) {
      pipeline::PlanRequest r = base;
      r.p_com = Vector3(c.x(), c.y(), 0.0);
      requests.push_back(r);
      const Vector3 p1(base.grasps[0].p_T.x(), base.grasps[0].p_T.y(), 0.0);
      const Vector3 p2(base.grasps[1].p_T.x(), base.grasps[1].p_T.y(), 0.0);
      const auto q = model::evaluate(p1, p2, r.p_com, r.f_com).quantities;
      std::vector<estimation::ComMeasurement> ms(100);
      for (auto& m : ms) {
        const Vector3 e1(noise(rng), noise(rng), noise(rng)),
            e2(noise(rng), noise(rng), noise(rng));
        m = estimation::ComMeasurement{
            q.f1 + e1, q.tau1 + 0.1 * e1, q.f2 + e2, q.tau2 + 0.1 * e2, p1, p2};
      }
      samples.push_back(std::move(ms));
    }
  }
};

ReplanSetup& setup() {
  static ReplanSetup s;
  return s;
}

/// Optimise -> DMG + Algorithm 1 -> IK and trajectories -> execution plan, from a known COM
/// (argument: which of the eight COM places). A failed plan is slow: IK spends its time budget
/// on an unreachable contact before it says so.
void BM_PlanFromEstimate(benchmark::State& state) {
  ReplanSetup& s = setup();
  const auto& request = s.requests[static_cast<std::size_t>(state.range(0))];
  std::size_t ok = 0, runs = 0;
  for (auto _ : state) {
    const auto plan = s.planner.plan(request);
    benchmark::DoNotOptimize(plan.get());
    ok += plan->status == Status::kOk ? 1 : 0;
    ++runs;
  }
  state.counters["plans_ok"] = static_cast<double>(ok) / static_cast<double>(runs);
}
BENCHMARK(BM_PlanFromEstimate)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);

/// The whole replan: 100 estimator updates (one second of samples), then the plan above.
void BM_WholeReplan(benchmark::State& state) {
  ReplanSetup& s = setup();
  std::size_t i = 0, ok = 0, runs = 0;
  double com_error = 0.0;
  for (auto _ : state) {
    const std::size_t k = i++ % s.requests.size();
    estimation::ComEstimator estimator{estimation::ComEstimatorOptions{}};
    double t = 0.0;
    for (const auto& m : s.samples[k]) {
      benchmark::DoNotOptimize(estimator.update(m, t));
      t += 0.01;
    }
    pipeline::PlanRequest request = s.requests[k];
    com_error = std::max(com_error,
                         (estimator.filter().in_plane_estimate() - request.p_com.head<2>()).norm());
    request.p_com.head<2>() = estimator.filter().in_plane_estimate();
    request.com_covariance = estimator.filter().covariance();
    const auto plan = s.planner.plan(request);
    benchmark::DoNotOptimize(plan.get());
    ok += plan->status == Status::kOk ? 1 : 0;
    ++runs;
  }
  state.counters["plans_ok"] = static_cast<double>(ok) / static_cast<double>(runs);
  state.counters["max_com_error_mm"] = 1e3 * com_error;
}
BENCHMARK(BM_WholeReplan)->Unit(benchmark::kMillisecond);

}  // namespace
