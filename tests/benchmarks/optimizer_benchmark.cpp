// Problem 1 (eq. 10) solver timings: cost + gradient, one SLSQP start, the deterministic
// multi-start, and multi-start + dense-search certification, on the instances that
// scipy_slsqp_peer.py also solves (the peer runs in the same benchmark when python3-scipy is
// installed). Medians of per-call wall times are reported as counters (median_us).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <wrench_balancing/optimization/balancing_solver.hpp>

namespace {

using namespace wrench_balancing;
using namespace wrench_balancing::optimization;

double halton(int i, int base) {
  double f = 1.0, r = 0.0;
  while (i > 0) {
    f /= base;
    r += f * (i % base);
    i /= base;
  }
  return r;
}

// The peer's instances: Fig. 3 rectangles, Halton COMs, (alpha, beta) cycling.
std::vector<BalancingProblem> instances(int count) {
  const double weights[3][2] = {{10.0, 0.0}, {0.0, 100.0}, {10.0, 100.0}};
  std::vector<BalancingProblem> out;
  for (int i = 0; i < count; ++i) {
    BalancingProblem p;
    p.p_com = Vector3(-0.14 + 0.28 * halton(i + 1, 2), -0.09 + 0.18 * halton(i + 1, 3), 0.0);
    p.weights.alpha = weights[i % 3][0];
    p.weights.beta = weights[i % 3][1];
    p.weights.gamma = 1000.0;
    p.weights.d_min = 0.15;
    p.region1 = GraspRegion::rectangle(-0.145, -0.095, -0.05, 0.095);
    p.region2 = GraspRegion::rectangle(0.05, -0.095, 0.145, 0.095);
    out.push_back(std::move(p));
  }
  return out;
}

const GraspPair kStart{Vector2(-0.0975, 0.0), Vector2(0.0975, 0.0)};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

template <typename F>
void timed_loop(benchmark::State& state, F&& f) {
  std::vector<double> times;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    f(i++);
    times.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["median_us"] = median(times);
}

void BM_CostAndGradient(benchmark::State& state) {
  const auto problems = instances(90);
  const BalancingCost cost(problems[5].p_com, problems[5].f_com, problems[5].weights);
  Vector2 p1(-0.1, 0.02), p2(0.08, -0.01), g1, g2;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cost(p1, p2, &g1, &g2));
    p1.x() += 1e-9;
  }
}
BENCHMARK(BM_CostAndGradient);

void BM_SlsqpOneStart(benchmark::State& state) {
  const auto problems = instances(90);
  double evaluations = 0.0, calls = 0.0;
  timed_loop(state, [&](std::size_t i) {
    const BalancingResult r = solve_local(problems[i % problems.size()], kStart);
    evaluations += r.evaluations;
    calls += 1.0;
    benchmark::DoNotOptimize(r.cost);
  });
  state.counters["evals_per_start"] = evaluations / std::max(1.0, calls);
}
BENCHMARK(BM_SlsqpOneStart);

void BM_MultiStart(benchmark::State& state) {
  const auto problems = instances(90);
  MultiStartOptions ms;
  ms.initial = kStart;
  double starts = 0.0, calls = 0.0;
  timed_loop(state, [&](std::size_t i) {
    const BalancingResult r = solve_global(problems[i % problems.size()], ms);
    starts += r.starts;
    calls += 1.0;
    benchmark::DoNotOptimize(r.cost);
  });
  state.counters["starts"] = starts / std::max(1.0, calls);
}
BENCHMARK(BM_MultiStart);

// Multi-start plus the dense-search check at the given grid spacing [mm].
void BM_CertifiedGlobal(benchmark::State& state) {
  const auto problems = instances(90);
  MultiStartOptions ms;
  ms.initial = kStart;
  const CertificationOptions options{static_cast<double>(state.range(0)) * 1e-3};
  double worst_gap = -1e300;
  timed_loop(state, [&](std::size_t i) {
    const BalancingProblem& p = problems[i % problems.size()];
    const BalancingResult r = solve_global(p, ms);
    const Certification c = certify(p, r, options);
    worst_gap = std::max(worst_gap, c.gap);
    benchmark::DoNotOptimize(c.gap);
  });
  state.counters["worst_gap"] = worst_gap;
}
BENCHMARK(BM_CertifiedGlobal)->Arg(10)->Arg(20);

#ifdef WRENCH_BALANCING_SCIPY_PEER
// Runs scipy_slsqp_peer.py once on the same 90 instances and reports its per-start median, the
// ratio to ours, and the largest cost difference between the two solvers' answers.
void BM_ScipySlsqpPeer(benchmark::State& state) {
  const auto problems = instances(90);
  std::vector<double> ours_us, our_costs;
  for (const auto& p : problems) {
    for (int k = 0; k < 5; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const BalancingResult r = solve_local(p, kStart);
      ours_us.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      if (k == 0) our_costs.push_back(r.cost);
    }
  }
  std::string output;
  for (auto _ : state) {
    const std::string command =
        std::string(WRENCH_BALANCING_SCIPY_PYTHON) + " " + WRENCH_BALANCING_SCIPY_PEER + " 90 5";
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) {
      state.SkipWithError("cannot run the scipy peer");
      return;
    }
    char buffer[4096];
    std::size_t n = 0;
    output.clear();
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
    pclose(pipe);
  }
  const auto key = output.find("\"median_us\": ");
  if (key == std::string::npos) {
    state.SkipWithError("the scipy peer printed no median");
    return;
  }
  const double peer_us = std::stod(output.substr(key + 13));
  double max_diff = 0.0;
  std::size_t pos = 0, index = 0;
  while ((pos = output.find("\"cost\": ", pos)) != std::string::npos && index < our_costs.size()) {
    const double peer_cost = std::stod(output.substr(pos + 8));
    max_diff = std::max(max_diff, std::abs(peer_cost - our_costs[index++]));
    pos += 8;
  }
  state.counters["scipy_median_us"] = peer_us;
  state.counters["ours_median_us"] = median(ours_us);
  state.counters["ratio_scipy_over_ours"] = peer_us / median(ours_us);
  state.counters["max_cost_diff"] = max_diff;
  state.counters["instances_compared"] = static_cast<double>(index);
}
BENCHMARK(BM_ScipySlsqpPeer)->Iterations(1)->Unit(benchmark::kMillisecond);
#endif

}  // namespace
