// PCL 1.13 against Open3D 0.16 on the same ICP problem, in one process, single-threaded: a fixed
// pair of 20 000-point clouds (fr1/xyz frames 0 and 5 when the shared data is there, else a synthetic
// pair), the same points and normals for both libraries, a fixed 10 iterations (convergence tests
// disabled) so the time is per iteration of the same work. Each call includes the library's own
// kd-tree build of the target, as a user's call would. items_per_second = ICP iterations per second.
//   build/tests/benchmarks/bench_icp_libraries [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
#include <benchmark/benchmark.h>
#include <omp.h>

#include <filesystem>
#include <iostream>
#include <random>

#include <open3d/geometry/KDTreeSearchParam.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/pipelines/registration/TransformationEstimation.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include "algorithms/blocks/points/pcl_cloud.hpp"
#include "harness/io/data_root.hpp"
#include "harness/io/dataset.hpp"
#include "harness/synth/generator.hpp"

using namespace rgbd;

namespace {

constexpr int kIterations = 10;
constexpr size_t kPoints = 20000;
constexpr double kMaxDistance = 0.05;

struct Pair {
  open3d::geometry::PointCloud source, target;  ///< with normals
  pcl::PointCloud<pcl::PointNormal>::Ptr pcl_source{new pcl::PointCloud<pcl::PointNormal>};
  pcl::PointCloud<pcl::PointNormal>::Ptr pcl_target{new pcl::PointCloud<pcl::PointNormal>};
  std::string origin;
};

open3d::geometry::PointCloud cloud_of(const Sequence& seq, size_t i) {
  const auto c = blocks::rgbd_to_cloud(load_frame(seq, i), seq.intrinsics, 1, 4.0);
  std::vector<size_t> order(c->size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::mt19937 rng(11);  // a fixed random subset of exactly kPoints
  std::shuffle(order.begin(), order.end(), rng);
  open3d::geometry::PointCloud out;
  for (size_t k = 0; k < std::min(kPoints, order.size()); ++k) {
    const auto& p = (*c)[order[k]];
    out.points_.emplace_back(p.x, p.y, p.z);
  }
  out.EstimateNormals(open3d::geometry::KDTreeSearchParamHybrid(0.05, 30));
  return out;
}

void to_pcl(const open3d::geometry::PointCloud& in, pcl::PointCloud<pcl::PointNormal>& out) {
  for (size_t k = 0; k < in.points_.size(); ++k) {
    pcl::PointNormal q;
    q.x = float(in.points_[k].x()), q.y = float(in.points_[k].y()), q.z = float(in.points_[k].z());
    q.normal_x = float(in.normals_[k].x()), q.normal_y = float(in.normals_[k].y()),
    q.normal_z = float(in.normals_[k].z());
    out.push_back(q);
  }
}

const Pair& pair() {
  static const Pair p = [] {
    Pair p;
    std::string dir = resolve_data_root() + "/tum_fr1_xyz";
    p.origin = "fr1/xyz frames 0 and 5";
    if (!std::filesystem::is_directory(dir)) {
      dir = (std::filesystem::temp_directory_path() / "rgbd_bench_icp_pair").string();
      synth::SequenceConfig c;
      c.frames = 6;
      synth::generate_sequence(c, dir);
      p.origin = "synthetic room frames 0 and 5 (no shared data)";
    }
    const Sequence seq = open_dataset(dir);
    p.source = cloud_of(seq, 5);
    p.target = cloud_of(seq, 0);
    to_pcl(p.source, *p.pcl_source);
    to_pcl(p.target, *p.pcl_target);
    std::cerr << "bench_icp_libraries: " << p.origin << ", " << p.source.points_.size() << " / "
              << p.target.points_.size() << " points\n";
    return p;
  }();
  return p;
}

template <class Icp>
void run_pcl(benchmark::State& state, Icp& icp) {
  const Pair& p = pair();
  icp.setMaxCorrespondenceDistance(kMaxDistance);
  icp.setMaximumIterations(kIterations);
  icp.setTransformationEpsilon(0);  // never converged early: exactly kIterations
  icp.setEuclideanFitnessEpsilon(-1);
  pcl::PointCloud<pcl::PointNormal> aligned;
  for (auto _ : state) {
    icp.setInputSource(p.pcl_source);
    icp.setInputTarget(p.pcl_target);  // builds the target kd-tree, as Open3D does per call
    icp.align(aligned);
    benchmark::DoNotOptimize(icp.getFinalTransformation());
  }
  state.SetItemsProcessed(state.iterations() * kIterations);
}

void BM_Pcl_PointToPoint(benchmark::State& state) {
  pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal> icp;
  run_pcl(state, icp);
}

void BM_Pcl_PointToPlane(benchmark::State& state) {
  pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> icp;
  run_pcl(state, icp);
}

template <class Estimation>
void run_open3d(benchmark::State& state) {
  const Pair& p = pair();
  const open3d::pipelines::registration::ICPConvergenceCriteria never(0.0, 0.0, kIterations);
  for (auto _ : state) {
    auto r = open3d::pipelines::registration::RegistrationICP(p.source, p.target, kMaxDistance,
                                                              Eigen::Matrix4d::Identity(), Estimation(), never);
    benchmark::DoNotOptimize(r.transformation_);
  }
  state.SetItemsProcessed(state.iterations() * kIterations);
}

void BM_Open3d_PointToPoint(benchmark::State& state) {
  run_open3d<open3d::pipelines::registration::TransformationEstimationPointToPoint>(state);
}
void BM_Open3d_PointToPlane(benchmark::State& state) {
  run_open3d<open3d::pipelines::registration::TransformationEstimationPointToPlane>(state);
}

}  // namespace

BENCHMARK(BM_Pcl_PointToPoint)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Open3d_PointToPoint)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Pcl_PointToPlane)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Open3d_PointToPlane)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  omp_set_num_threads(1);  // Open3D's ICP reduces with OpenMP; PCL's ICP is serial: both on one core
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
