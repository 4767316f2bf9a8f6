// Synthetic rendering speed: the original analytic box-room renderer beside the Embree ray
// caster on the same box room, and on the furnished clutter room (>= 100k triangles), one VGA frame per
// iteration on one thread; Open3D's RaycastingScene (also Embree) on the same clutter mesh for the
// choice of ray tracer. Run: build/tests/benchmarks/bench_renderer --benchmark_repetitions=5
#include <benchmark/benchmark.h>
#include <omp.h>

#include <open3d/core/Tensor.h>
#include <open3d/t/geometry/RaycastingScene.h>

#include "harness/synth/camera_paths.hpp"
#include "harness/synth/generator.hpp"
#include "harness/synth/kinect_renderer.hpp"
#include "harness/synth/renderer.hpp"

using namespace rgbd;
using namespace rgbd::synth;

namespace {

const Pose kView = look_along({3.5, 5.0, 1.4}, {0.6, 0.8, -0.15});

const MeshScene& clutter() {
  static const MeshScene s = build_mesh_scene("clutter-7x10", SceneConfig{});
  return s;
}
const Scene& box() {
  static const Scene s = build_scene(SceneConfig{});
  return s;
}

void BM_AnalyticBoxRoom(benchmark::State& st) {  // today's renderer: depth + colour with Gaussian noise
  omp_set_num_threads(1);
  cv::Mat bgr, depth;
  for (auto _ : st) render_view(box(), synthetic_intrinsics(), kView, RenderOptions{}, 1, bgr, depth);
}

void BM_EmbreeDepth(benchmark::State& st, bool clutter_room, bool effects) {
  omp_set_num_threads(1);
  static const MeshScene box_mesh = box_room_mesh(box());
  const MeshScene& scene = clutter_room ? clutter() : box_mesh;
  const KinectRenderer r(scene, synthetic_intrinsics(), KinectSetting{});
  cv::Mat depth;
  for (auto _ : st) r.render_depth([](double) { return kView; }, 0, effects, 1, depth);
  st.counters["triangles"] = double(scene.mesh.size());
}

void BM_EmbreeKinectFrame(benchmark::State& st) {  // depth + colour with every effect (blur of a moving camera)
  omp_set_num_threads(1);
  const KinectRenderer r(clutter(), synthetic_intrinsics(), KinectSetting{});
  const PoseAt path = [](double t) { return camera_pose_at("handheld", clutter().room, t, 120, 30.0, 1); };
  cv::Mat bgr, depth;
  for (auto _ : st) {
    r.render_depth(path, 1.0, true, 1, depth);
    r.render_colour(path, 1.012, 1.0, true, 1, bgr);
  }
  st.counters["triangles"] = double(clutter().mesh.size());
}

void BM_Open3DRaycastingDepth(benchmark::State& st) {  // primary rays only, as BM_EmbreeDepth<clutter, exact>
  namespace core = open3d::core;
  const TriangleMesh& m = clutter().mesh;
  core::Tensor v({int64_t(m.vertices.size()), 3}, core::Float32), t({int64_t(m.size()), 3}, core::UInt32);
  auto* vp = v.GetDataPtr<float>();
  for (size_t i = 0; i < m.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vp[3 * i + k] = m.vertices[i][k];
  auto* tp = t.GetDataPtr<uint32_t>();
  for (size_t i = 0; i < m.size(); ++i)
    for (int k = 0; k < 3; ++k) tp[3 * i + k] = uint32_t(m.triangles[i][k]);
  open3d::t::geometry::RaycastingScene scene;
  scene.AddTriangles(v, t);
  const Intrinsics K = synthetic_intrinsics();
  core::Tensor rays({K.height, K.width, 6}, core::Float32);
  auto* rp = rays.GetDataPtr<float>();
  const Eigen::Matrix3f R = kView.linear().cast<float>();
  const Eigen::Vector3f o = kView.translation().cast<float>();
  for (int y = 0; y < K.height; ++y)
    for (int x = 0; x < K.width; ++x) {
      const Eigen::Vector3f d = R * Eigen::Vector3f(float((x - K.cx) / K.fx), float((y - K.cy) / K.fy), 1.f);
      float* p = rp + 6 * (size_t(y) * K.width + x);
      p[0] = o.x(), p[1] = o.y(), p[2] = o.z(), p[3] = d.x(), p[4] = d.y(), p[5] = d.z();
    }
  for (auto _ : st) benchmark::DoNotOptimize(scene.CastRays(rays, 1));  // nthreads = 1
  st.counters["triangles"] = double(m.size());
}

}  // namespace

BENCHMARK(BM_AnalyticBoxRoom)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EmbreeDepth, box_room_exact, false, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EmbreeDepth, clutter_exact, true, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EmbreeDepth, clutter_kinect, true, true)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmbreeKinectFrame)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Open3DRaycastingDepth)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
