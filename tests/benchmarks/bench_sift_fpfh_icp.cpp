// Google Benchmark targets for every stage of sift_fpfh_icp (paper 000) on one fixed fr1/xyz frame pair
// (frames 0 and 5: the paper's every-5th-frame step), with the method's default settings.
//   build/tests/benchmarks/bench_sift_fpfh_icp [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
// Speed is measured here (and in the experiments' timing tables), never in timed unit tests.
#include <benchmark/benchmark.h>

#include <iostream>

#include "algorithms/blocks/features/fpfh.hpp"
#include "algorithms/blocks/features/normals.hpp"
#include "algorithms/blocks/filters/voxel_grid.hpp"
#include "algorithms/blocks/matching/nearest_neighbour.hpp"
#include "algorithms/sift_fpfh_icp/sift_fpfh_icp.hpp"
#include "harness/io/data_root.hpp"
#include "harness/io/dataset.hpp"

using namespace rgbd;
using blocks::ColorCloud;

namespace {

struct Fixture {
  SiftFpfhIcp::Setting s;  // the method's defaults
  Intrinsics K;
  RgbdFrame frames[2];
  ColorCloud::Ptr filtered[2], keypoints[2];
  blocks::NormalCloud::Ptr normals[2];
  blocks::FpfhCloud::Ptr fpfh[2];
  std::vector<Eigen::Vector3d> src, dst;
  blocks::RansacRigid::Result guess;
  std::unique_ptr<blocks::IcpCloud> surface[2], moving;  // ICP target clouds; the thinned source (frame 1)
  bool ok = false;

  Fixture() {
    try {
      const Sequence seq = open_dataset(resolve_data_root() + "/tum_fr1_xyz");
      K = seq.intrinsics;
      for (int i = 0; i < 2; ++i) {
        frames[i] = load_frame(seq, size_t(5 * i));
        filtered[i] =
            blocks::voxel_downsample(blocks::rgbd_to_cloud(frames[i], K, s.pixel_stride, s.max_depth), s.voxel_leaf);
        normals[i] = blocks::estimate_normals(filtered[i], s.normal_radius);
        keypoints[i] = blocks::Sift3D{s.sift}.detect(filtered[i]);
        fpfh[i] = blocks::compute_fpfh(keypoints[i], filtered[i], normals[i], s.fpfh_radius);
        surface[i] = std::make_unique<blocks::IcpCloud>(blocks::xyz_of(*filtered[i]));
      }
      moving = std::make_unique<blocks::IcpCloud>(
          blocks::xyz_of(*blocks::voxel_downsample(filtered[1], s.icp_source_voxel)));
      for (const auto& c : blocks::match_fpfh(*fpfh[1], *fpfh[0], s.mutual)) {
        src.push_back((*keypoints[1])[c.source].getVector3fMap().cast<double>());
        dst.push_back((*keypoints[0])[c.target].getVector3fMap().cast<double>());
      }
      guess = blocks::RansacRigid{s.ransac}.estimate(src, dst, 1);
      ok = guess.ok;
    } catch (const std::exception& e) {
      std::cerr << "bench_sift_fpfh_icp: " << e.what() << "\n";
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

#define REQUIRE_FIXTURE(state)                                                              \
  const Fixture& f = fixture();                                                             \
  if (!f.ok) {                                                                              \
    state.SkipWithError("tum_fr1_xyz not found or the pair did not register (see stderr)"); \
    return;                                                                                 \
  }

void BM_Filter(benchmark::State& state) {
  REQUIRE_FIXTURE(state);
  for (auto _ : state)
    benchmark::DoNotOptimize(blocks::voxel_downsample(
        blocks::rgbd_to_cloud(f.frames[0], f.K, f.s.pixel_stride, f.s.max_depth), f.s.voxel_leaf));
}
void BM_Normals(benchmark::State& state) {
  REQUIRE_FIXTURE(state);
  for (auto _ : state) benchmark::DoNotOptimize(blocks::estimate_normals(f.filtered[0], f.s.normal_radius));
}
void BM_Sift3D(benchmark::State& state) {
  REQUIRE_FIXTURE(state);
  for (auto _ : state) benchmark::DoNotOptimize(blocks::Sift3D{f.s.sift}.detect(f.filtered[0]));
}
void BM_Fpfh(benchmark::State& state) {
  REQUIRE_FIXTURE(state);
  for (auto _ : state)
    benchmark::DoNotOptimize(blocks::compute_fpfh(f.keypoints[0], f.filtered[0], f.normals[0], f.s.fpfh_radius));
}
void BM_Matching(benchmark::State& state) {
  REQUIRE_FIXTURE(state);
  for (auto _ : state) benchmark::DoNotOptimize(blocks::match_fpfh(*f.fpfh[1], *f.fpfh[0], f.s.mutual));
}
void BM_Ransac(benchmark::State& state) {
  REQUIRE_FIXTURE(state);
  for (auto _ : state) benchmark::DoNotOptimize(blocks::RansacRigid{f.s.ransac}.estimate(f.src, f.dst, 1));
}
void BM_Icp(benchmark::State& state) {
  REQUIRE_FIXTURE(state);
  for (auto _ : state)
    benchmark::DoNotOptimize(blocks::IcpPointToPoint{f.s.icp}.align(*f.moving, *f.surface[0], f.guess.transform));
}

}  // namespace

BENCHMARK(BM_Filter)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Normals)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sift3D)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fpfh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Matching)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ransac)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Icp)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
