// harris_surf_constrained's global step at sequence lengths (issue 55): the sparse pose graph
// (algorithms/blocks/mapping/pose_graph.hpp) beside Open3D's GlobalOptimization, which it replaces, on the
// same planted graphs (a walk with drift, closures 10 and 20 nodes back from every 5th node, every 7th
// closure wrong; tests/planted_pose_graph.hpp). Open3D's dense normal equations take 3 x 8 (6n)^2 bytes, so
// its largest size is left to --benchmark_filter.
#include <benchmark/benchmark.h>

#include "tests/planted_pose_graph.hpp"

namespace {

using namespace rgbd;
using namespace rgbd::planted;

void BM_PoseGraphSparse(benchmark::State& state) {
  const PlantedGraph g = planted_graph(int(state.range(0)), 7, 4);
  const blocks::PoseGraphOptimiser opt;
  for (auto _ : state) benchmark::DoNotOptimize(opt.optimise(g.chained, g.edges));
  state.counters["nodes"] = double(state.range(0));
}

void BM_PoseGraphOpen3D(benchmark::State& state) {
  const PlantedGraph g = planted_graph(int(state.range(0)), 7, 4);
  const blocks::PoseGraphOptimiser opt;
  for (auto _ : state) benchmark::DoNotOptimize(open3d_answer(opt, g.chained, g.edges));
  state.counters["nodes"] = double(state.range(0));
}

BENCHMARK(BM_PoseGraphSparse)->Arg(300)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PoseGraphOpen3D)->Arg(300)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
