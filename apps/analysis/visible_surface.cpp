#include "apps/analysis/visible_surface.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/blocks/meshing/mesh_stats.hpp"
#include "harness/synth/raycaster.hpp"

namespace rgbd {
namespace {

blocks::SurfaceMesh as_surface(const synth::TriangleMesh& scene) {
  blocks::SurfaceMesh m;
  for (const auto& v : scene.vertices) m.vertices.push_back({v, 0, 0, 0});
  for (const auto& t : scene.triangles) m.faces.push_back({{uint32_t(t.x()), uint32_t(t.y()), uint32_t(t.z())}});
  return m;
}

/// Whether camera `pose` has p inside its image and depth range (before occlusion).
bool in_view(const Eigen::Isometry3d& world_to_camera, const Intrinsics& K, double max_depth,
             const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = world_to_camera * p;
  if (q.z() <= 0 || q.z() > max_depth) return false;
  const double u = K.fx * q.x() / q.z() + K.cx, v = K.fy * q.y() / q.z() + K.cy;
  return u >= -0.5 && u < K.width - 0.5 && v >= -0.5 && v < K.height - 0.5;
}

}  // namespace

std::vector<Eigen::Vector3d> visible_surface_samples(const synth::TriangleMesh& scene, const std::vector<Pose>& cameras,
                                                     const Intrinsics& K, double max_depth, double per_m2,
                                                     uint64_t seed, int threads) {
  const blocks::SurfaceMesh surface = as_surface(scene);
  const double area = blocks::mesh_stats(surface).area_m2;
  const auto samples = blocks::sample_surface(surface, size_t(std::llround(area * per_m2)), seed);
  const synth::RayCaster caster(scene);
  std::vector<uint8_t> seen(samples.size(), 0);
  // The ray stops this short of the sample, so the sample's own triangle never occludes it.
  constexpr double kShort = 0.002;
  constexpr size_t kChunk = 256;  // rays per occlusion call (Embree traces them in packets of 8)
  for (const Pose& camera : cameras) {
    const Eigen::Isometry3d to_camera = camera.inverse();
    const Eigen::Vector3d centre = camera.translation();
    std::vector<size_t> candidates;
    for (size_t i = 0; i < samples.size(); ++i)
      if (!seen[i] && in_view(to_camera, K, max_depth, samples[i])) candidates.push_back(i);
    const long chunks = long((candidates.size() + kChunk - 1) / kChunk);
#pragma omp parallel for num_threads(threads > 0 ? threads : 1) schedule(static)
    for (long c = 0; c < chunks; ++c) {
      const size_t begin = size_t(c) * kChunk, end = std::min(candidates.size(), begin + kChunk);
      std::vector<synth::Ray> rays;
      for (size_t k = begin; k < end; ++k) {
        const Eigen::Vector3d d = samples[candidates[k]] - centre;
        rays.push_back({centre.cast<float>(), d.cast<float>(), 0.f, float(1.0 - kShort / d.norm())});
      }
      std::vector<uint8_t> blocked(rays.size(), 0);
      caster.occluded(rays.data(), blocked.data(), rays.size());
      for (size_t k = begin; k < end; ++k)
        if (!blocked[k - begin]) seen[candidates[k]] = 1;
    }
  }
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < samples.size(); ++i)
    if (seen[i]) out.push_back(samples[i]);
  return out;
}

}  // namespace rgbd
