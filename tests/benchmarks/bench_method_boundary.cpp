// The cost of the boundary a method outside the tree crosses (docs/external-methods.md): a method that
// does nothing, called in-tree, as a plug-in (the C ABI) and through the subprocess protocol (a child
// process, `rgbd-bench serve plugin:libnoop.so`, the frames handed over as files in /dev/shm), on VGA
// frames. Per call: prepare (image hand-over included) and register_pair. Targets: plug-in <= 50 us,
// subprocess <= 5 ms per frame.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "harness/registry/registry.hpp"
#include "tests/external/noop_method.hpp"

namespace {

using namespace rgbd;

std::string key_of(int way) {
  if (way == 0) return NoopMethod::kKey;
  if (way == 1) return std::string("plugin:") + RGBD_NOOP_PLUGIN;
  return std::string("exec:") + RGBD_BENCH_EXE + " serve plugin:" + RGBD_NOOP_PLUGIN;
}
const char* kWays[] = {"in-tree", "plug-in", "subprocess"};

struct Setup {
  std::unique_ptr<RegistrationMethod> method;
  RgbdFrame frame;
  Intrinsics K;
  explicit Setup(int way) {
    Registry registry;
    registry.add<NoopMethod>();
    method = registry.create(key_of(way), {});
    SequenceInfo info;
    info.name = "bench";
    info.frames = 2;
    method->begin_sequence(info);
    frame.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 150));
    frame.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(1.5f));
  }
};

void BM_Prepare(benchmark::State& state) {
  Setup s(int(state.range(0)));
  state.SetLabel(kWays[state.range(0)]);
  StageTimes times;
  for (auto _ : state) benchmark::DoNotOptimize(s.method->prepare(s.frame, s.K, times));
}

void BM_RegisterPair(benchmark::State& state) {
  Setup s(int(state.range(0)));
  state.SetLabel(kWays[state.range(0)]);
  StageTimes times;
  s.frame.index = 0;
  const auto a = s.method->prepare(s.frame, s.K, times);
  s.frame.index = 1;
  const auto b = s.method->prepare(s.frame, s.K, times);
  PairContext ctx;
  ctx.target_index = 0, ctx.source_index = 1, ctx.intrinsics = &s.K;
  for (auto _ : state) benchmark::DoNotOptimize(s.method->register_pair(*a, *b, ctx));
}

BENCHMARK(BM_Prepare)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RegisterPair)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
