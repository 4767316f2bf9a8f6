// SURF (own implementation) against OpenCV's SIFT on the same 640x480 images, single-threaded, in one
// process: a real fr1/xyz frame (when ../shared/datasets or $RGBD_BENCH_DATA is there) and the
// project's synthetic texture.
//   build/tests/benchmarks/bench_surf [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
#include <benchmark/benchmark.h>

#include <iostream>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/features/surf.hpp"
#include "harness/io/data_root.hpp"
#include "harness/io/dataset.hpp"
#include "tests/feature_eval.hpp"

using namespace rgbd;

namespace {

const cv::Mat& image(int which) {
  static const cv::Mat images[2] = {[] {
                                      try {
                                        const RgbdFrame f =
                                            load_frame(open_dataset(resolve_data_root() + "/tum_fr1_xyz"), 0);
                                        cv::Mat g;
                                        cv::cvtColor(f.bgr, g, cv::COLOR_BGR2GRAY);
                                        return g;
                                      } catch (const std::exception& e) {
                                        std::cerr << "bench_surf: " << e.what() << "\n";
                                        return cv::Mat();
                                      }
                                    }(),
                                    rgbd::testing::textured_grey()};
  return images[which];
}

template <class Run>
void run_on(benchmark::State& state, Run run) {
  cv::setNumThreads(1);  // OpenCV's SIFT would otherwise use every core; ours is single-threaded
  const cv::Mat& img = image(int(state.range(0)));
  if (img.empty()) {
    state.SkipWithError("tum_fr1_xyz not found (see stderr)");
    return;
  }
  size_t keypoints = 0;
  for (auto _ : state) keypoints = run(img);
  state.counters["keypoints"] = double(keypoints);
  state.SetLabel(state.range(0) == 0 ? "fr1_xyz frame 0" : "synthetic texture");
}

void BM_SurfDetectDescribe(benchmark::State& state) {
  run_on(state, [](const cv::Mat& g) { return blocks::Surf{}.detect_and_describe(g).keypoints.size(); });
}
void BM_UprightSurfDetectDescribe(benchmark::State& state) {
  blocks::Surf::Setting s;
  s.upright = true;
  run_on(state, [&](const cv::Mat& g) { return blocks::Surf{s}.detect_and_describe(g).keypoints.size(); });
}
void BM_SurfDetectOnly(benchmark::State& state) {
  run_on(state, [](const cv::Mat& g) { return blocks::Surf{}.detect_blobs(g).size(); });
}
void BM_SiftDetectDescribe(benchmark::State& state) {
  run_on(state, [](const cv::Mat& g) { return blocks::SiftDetector{}.detect_and_describe(g).keypoints.size(); });
}

}  // namespace

BENCHMARK(BM_SurfDetectDescribe)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UprightSurfDetectDescribe)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurfDetectOnly)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SiftDetectDescribe)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
