#pragma once
// Ray casting against a triangle mesh with Intel Embree 3 (Debian libembree-dev): a BVH built once per
// scene, then rays traced in packets of 8 (rtcIntersect8 / rtcOccluded8), the form Embree traces fastest
// for the coherent rays of one image row. Chosen over Open3D's t::geometry::RaycastingScene (Embree
// underneath too) because it measures faster (tests/benchmarks/bench_renderer, one thread, a VGA frame of
// the 114k-triangle clutter room: 8.1 ms here against 27.0 ms for CastRays) and keeps the harness layer
// free of Open3D (tests/layering). Thread-safe: any number of threads may trace at once.
#include <cstddef>
#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "harness/synth/mesh.hpp"

namespace rgbd::synth {

struct Ray {
  Eigen::Vector3f origin, direction;  ///< direction need not be unit: t is measured in its units
  float t_near = 0.f, t_far = 1e30f;
};

struct RayHit {
  float t = 0.f;     ///< hit distance in units of the direction
  int triangle = -1; ///< -1: no hit
  float b1 = 0, b2 = 0;  ///< barycentric weights of the triangle's 2nd and 3rd vertices
};

class RayCaster {
 public:
  explicit RayCaster(const TriangleMesh& mesh);  ///< InputError on an empty mesh or an index out of range
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// Nearest hit of each of `n` rays.
  void intersect(const Ray* rays, RayHit* hits, size_t n) const;
  /// Whether anything lies on each ray between t_near and t_far.
  void occluded(const Ray* rays, uint8_t* blocked, size_t n) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rgbd::synth
