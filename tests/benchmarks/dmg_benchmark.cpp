// DMG benchmarks: construction of the paper tray's graph at the default resolution; Dijkstra on a
// graph of about 10k nodes / 40k edges (84k arcs), ours against Boost Graph's
// dijkstra_shortest_paths on the same CSR graph; and Algorithm 1 on that graph and on the paper
// tray at the default resolution, beside the straightforward reference implementation
// (tests/planning/reference_planner.hpp: one A* search per leg with the straight-line bound).

#include <benchmark/benchmark.h>

#include <cstdint>
#include <utility>
#include <vector>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/planning/dmg.hpp>
#include <wrench_balancing/planning/in_hand_planner.hpp>
#include <wrench_balancing/planning/shortest_path.hpp>

#include "../planning/reference_planner.hpp"

#ifdef WRENCH_BALANCING_HAVE_BOOST_GRAPH
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#endif

namespace {

using namespace wrench_balancing;

// About 10.9k nodes, 42k edges: the paper tray at 2 mm.
const planning::Dmg& large_dmg() {
  static const planning::Dmg dmg = [] {
    planning::DmgOptions options;
    options.resolution = 0.002;
    return planning::Dmg::build(model::TrayModel::paper_tray(),
                                model::GripperModel::yumi_smart_gripper(), options);
  }();
  return dmg;
}

void BM_DmgBuildPaperTrayDefault(benchmark::State& state) {
  const model::TrayModel tray = model::TrayModel::paper_tray();
  const model::GripperModel gripper = model::GripperModel::yumi_smart_gripper();
  std::size_t nodes = 0, edges = 0;
  for (auto _ : state) {
    const planning::Dmg dmg = planning::Dmg::build(tray, gripper);
    nodes = dmg.num_nodes();
    edges = dmg.num_edges();
    benchmark::DoNotOptimize(nodes);
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["edges"] = static_cast<double>(edges);
}
BENCHMARK(BM_DmgBuildPaperTrayDefault)->Unit(benchmark::kMillisecond);

void BM_DijkstraOurs(benchmark::State& state) {
  const planning::Dmg& dmg = large_dmg();
  planning::DijkstraWorkspace ws(dmg);
  std::uint32_t source = 0;
  for (auto _ : state) {
    planning::shortest_distances(dmg, source, ws);
    benchmark::DoNotOptimize(ws.distance(static_cast<std::uint32_t>(dmg.num_nodes() / 2)));
    source = (source + 997) % static_cast<std::uint32_t>(dmg.num_nodes());
  }
  state.counters["nodes"] = static_cast<double>(dmg.num_nodes());
  state.counters["arcs"] = static_cast<double>(dmg.num_arcs());
  state.counters["arcs_per_s"] = benchmark::Counter(static_cast<double>(dmg.num_arcs()),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DijkstraOurs)->Unit(benchmark::kMicrosecond);

#ifdef WRENCH_BALANCING_HAVE_BOOST_GRAPH
void BM_DijkstraBoostCsr(benchmark::State& state) {
  const planning::Dmg& dmg = large_dmg();
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property,
                                                   boost::property<boost::edge_weight_t, double>>;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
  std::vector<double> weights;
  for (std::uint32_t n = 0; n < dmg.num_nodes(); ++n) {
    for (std::uint32_t a = dmg.arc_begin(n); a < dmg.arc_begin(n + 1); ++a) {
      arcs.emplace_back(n, dmg.arc_head(a));
      weights.push_back(dmg.arc_weight(a));
    }
  }
  const Graph g(boost::edges_are_sorted, arcs.begin(), arcs.end(), weights.begin(),
                dmg.num_nodes());
  std::vector<double> dist(dmg.num_nodes());
  std::vector<Graph::vertex_descriptor> pred(dmg.num_nodes());
  std::size_t source = 0;
  for (auto _ : state) {
    boost::dijkstra_shortest_paths(
        g, source,
        boost::predecessor_map(
            boost::make_iterator_property_map(pred.begin(), boost::get(boost::vertex_index, g)))
            .distance_map(boost::make_iterator_property_map(dist.begin(),
                                                            boost::get(boost::vertex_index, g))));
    benchmark::DoNotOptimize(dist[dmg.num_nodes() / 2]);
    source = (source + 997) % dmg.num_nodes();
  }
  state.counters["arcs_per_s"] = benchmark::Counter(static_cast<double>(dmg.num_arcs()),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DijkstraBoostCsr)->Unit(benchmark::kMicrosecond);
#endif

const planning::Dmg& default_dmg() {
  static const planning::Dmg dmg = planning::Dmg::build(model::TrayModel::paper_tray(),
                                                        model::GripperModel::yumi_smart_gripper());
  return dmg;
}

// Arms on the short edges; targets on the long edges (the swapped assignment goes half round).
template <typename Problem>
Problem benchmark_problem() {
  Problem problem;
  problem.start = {planning::Grasp{Vector2(-0.145, 0.0), 0.0},
                   planning::Grasp{Vector2(0.145, 0.0), kPi}};
  problem.targets = {Vector2(-0.05, -0.095), Vector2(0.05, 0.095)};
  problem.f_com = Vector3(0.0, 0.0, -0.186 * kStandardGravity);
  return problem;
}

// Arg 0: graph (1 = 2 mm, 10.9k nodes; 0 = default 5 mm, 1668 nodes); arg 1: goal-directed.
void BM_Algorithm1(benchmark::State& state) {
  const planning::Dmg& dmg = state.range(0) != 0 ? large_dmg() : default_dmg();
  const auto problem = benchmark_problem<planning::InHandProblem>();
  planning::PlannerOptions options;
  options.path.goal_directed = state.range(1) != 0;
  planning::InHandWorkspace ws;
  for (auto _ : state) {
    const planning::InHandPlan plan = planning::find_in_hand_paths(dmg, problem, options, ws);
    benchmark::DoNotOptimize(plan.chosen);
  }
  state.counters["nodes"] = static_cast<double>(dmg.num_nodes());
  state.SetLabel(options.path.goal_directed ? "A* landmarks (default)" : "plain Dijkstra");
}
BENCHMARK(BM_Algorithm1)->Args({1, 1})->Args({1, 0})->Args({0, 1})->Unit(benchmark::kMillisecond);

// The reference implementation (before the speed work) on the same problems.
void BM_Algorithm1Reference(benchmark::State& state) {
  const planning::Dmg& dmg = state.range(0) != 0 ? large_dmg() : default_dmg();
  const auto problem = benchmark_problem<planning::reference::InHandProblem>();
  planning::reference::PlannerOptions options;
  planning::reference::InHandWorkspace ws;
  for (auto _ : state) {
    const planning::reference::InHandPlan plan =
        planning::reference::find_in_hand_paths(dmg, problem, options, ws);
    benchmark::DoNotOptimize(plan.chosen);
  }
  state.counters["nodes"] = static_cast<double>(dmg.num_nodes());
  state.SetLabel("reference: A* straight-line bound, 8 searches");
}
BENCHMARK(BM_Algorithm1Reference)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace
