#pragma once
// Ray casting against a triangle mesh with Intel Embree 3 (Debian libembree-dev): a BVH built once per
// scene, then rays traced in packets of 8 (rtcIntersect8 / rtcOccluded8), the form Embree traces fastest
// for the coherent rays of one image row. Chosen over Open3D's t::geometry::RaycastingScene (Embree
// underneath too) because it measures faster (tests/benchmarks/bench_renderer, one thread, a VGA frame of
// the clutter room, the two side by side) and keeps the harness layer free of Open3D (tests/layering).
// Thread-safe: any number of threads may trace at once.
//
// Embree picks its kernels by the CPU's instruction set, and they round differently: the same scene rendered
// here with `isa=sse4.2` or `max_isa=avx` gives other depth and colour PNGs than with AVX2, and the CI gate's
// synthetic cells (one pair of sift_fpfh_icp's 29 flipped) differed between this AVX2 machine and a faster one
// with the same code (most likely AVX-512 kernels there; not confirmed). The device is therefore capped at AVX2
// (kEmbreeDeviceConfig): every machine with AVX2 (x86-64 servers since 2013) renders the same frames; an older one
// renders its own.
#include <cstddef>
#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "harness/synth/mesh.hpp"

namespace rgbd::synth {

/// Embree's device configuration (rtcNewDevice): the kernels capped at AVX2, so every AVX2 machine renders the same
/// frames.
inline constexpr const char* kEmbreeDeviceConfig = "max_isa=avx2";

struct Ray {
  Eigen::Vector3f origin, direction;  ///< direction need not be unit: t is measured in its units
  float t_near = 0.f, t_far = 1e30f;
};

struct RayHit {
  float t = 0.f;         ///< hit distance in units of the direction
  int triangle = -1;     ///< -1: no hit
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
