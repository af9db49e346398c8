// The wrench model, eq. (1)-(9), on random configurations.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <wrench_balancing/model/wrench_model.hpp>

namespace {

using wrench_balancing::Vector3;

void BM_WrenchModelEvaluate(benchmark::State& state) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  std::vector<Vector3> points(3 * 1024);
  for (auto& p : points) p = Vector3(u(rng), u(rng), 0.0);
  const Vector3 f_com(0, 0, -2.0);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = 3 * (i++ & 1023);
    auto r = wrench_balancing::model::evaluate(points[k], points[k + 1], points[k + 2], f_com);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_WrenchModelEvaluate);

}  // namespace
