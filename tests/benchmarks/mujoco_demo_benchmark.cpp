// The built-in demo (`wrench_balancing simulate --backend mujoco`: the paper's tray, a mug and a
// box, an apple added at 12 s; 26 s simulated) on the MuJoCo cell, reported as its real-time
// factor (simulated seconds per wall second; goal >= 20, docs/mujoco.md), and where the time
// goes:
//  - MujocoDemoEpisode: the whole episode, its wall time split into the Balancer's ticks
//    (estimation, planning with IK and trajectories, safety, state machine) and the cell's
//    advance (MuJoCo's steps plus the cell's contacts, truth and sensor models);
//  - MujocoRawStep: mj_step alone on the generated model, tray held (the physics floor);
//  - MujocoCellHold: MujocoCell::advance_to while holding (mj_step plus the cell's bookkeeping).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <string>

#if WRENCH_BALANCING_HAVE_MUJOCO
#include <mujoco/mujoco.h>

#include <wrench_balancing/mujoco/mujoco_cell.hpp>
#include <wrench_balancing/sim/episode.hpp>
#endif

namespace {

#if WRENCH_BALANCING_HAVE_MUJOCO
using namespace wrench_balancing;
using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

void MujocoDemoEpisode(benchmark::State& state) {
  const scenario::Scenario s =
      scenario::load_scenario_string(scenario::demo_scenario_text(), "<demo>");
  const sim::RunConfiguration r = sim::configure(s);
  pipeline::StandardPlanner planner(r.planner);  // the DMG is built once, outside the timing
  double simulated = 0.0, wall = 0.0, cpu = 0.0, tick = 0.0, advance = 0.0, build = 0.0;
  double plan_ms = 0.0, requests = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    mujoco::MujocoCell cell(r.cell);  // MJCF, load, IK, 0.6 s of settling
    const auto t1 = Clock::now();
    pipeline::Balancer balancer(cell.cell(), planner, r.balancer);
    balancer.start();
    balancer.request_balance();
    int seen = 0;
    while (cell.now() < r.duration - 1e-9 && !cell.truth().dropped) {
      const auto a = Clock::now();
      balancer.tick();
      const auto b = Clock::now();
      cell.advance_to(cell.now() + r.balancer.control_period);
      const auto c = Clock::now();
      tick += seconds(b - a);
      advance += seconds(c - b);
      if (balancer.completed_requests() > seen) {
        seen = balancer.completed_requests();
        plan_ms += balancer.report().plan_time_ms;
      }
    }
    const auto t2 = Clock::now();
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    build += seconds(t1 - t0);
    wall += seconds(t2 - t0);
    simulated += cell.now();
    requests += seen;
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = simulated / wall;
  state.counters["real_time_factor_cpu"] = simulated / cpu;
  state.counters["real_time_factor_without_build"] = simulated / (wall - build);
  state.counters["build_s"] = build / n;
  state.counters["balancer_ticks_s"] = tick / n;
  state.counters["cell_advance_s"] = advance / n;
  state.counters["planning_ms"] = plan_ms / n;
  state.counters["requests"] = requests / n;
}
BENCHMARK(MujocoDemoEpisode)->Unit(benchmark::kMillisecond)->Iterations(3);

void MujocoRawStep(benchmark::State& state) {
  const mujoco::MujocoCell cell(backend::SimCellConfig::paper_cell());
  char error[1000] = "";
  mjVFS* vfs = new mjVFS;
  mj_defaultVFS(vfs);
  const std::string& xml = cell.mjcf();
  mj_makeEmptyFileVFS(vfs, "cell.xml", static_cast<int>(xml.size()));
  std::copy(xml.begin(), xml.end(),
            static_cast<char*>(vfs->filedata[mj_findFileVFS(vfs, "cell.xml")]));
  mjModel* m = mj_loadXML("cell.xml", vfs, error, sizeof(error));
  mj_deleteVFS(vfs);
  delete vfs;
  if (m == nullptr) {
    state.SkipWithError(error);
    return;
  }
  mjData* d = mj_makeData(m);
  for (int a = 0; a < m->nu; ++a) d->ctrl[a] = 20.0;  // both grippers hold at 20 N
  for (int k = 0; k < 500; ++k) mj_step(m, d);        // the tray settles into the pads
  for (auto _ : state) mj_step(m, d);
  state.counters["steps_per_s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts"] = d->ncon;
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(MujocoRawStep)->Unit(benchmark::kMicrosecond);

void MujocoCellHold(benchmark::State& state) {
  mujoco::MujocoCell cell(backend::SimCellConfig::paper_cell());
  const double dt = cell.config().physics_dt;
  const long steps0 = cell.physics_steps();
  for (auto _ : state) cell.advance_to(cell.now() + dt);
  state.counters["physics_steps_per_s"] = benchmark::Counter(
      static_cast<double>(cell.physics_steps() - steps0), benchmark::Counter::kIsRate);
}
BENCHMARK(MujocoCellHold)->Unit(benchmark::kMicrosecond);
#else
void MujocoDemoEpisode(benchmark::State& state) {
  for (auto _ : state) {
  }
  state.SkipWithError("this build has no MuJoCo backend");
}
BENCHMARK(MujocoDemoEpisode);
#endif

}  // namespace
