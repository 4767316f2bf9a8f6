#pragma once
// The part of a synthetic scene's true surface the cameras saw: what completion against the truth may ask a
// reconstruction for. Geometry no frame saw (the far side of a box, a ceiling outside every frustum) would
// otherwise decide completion. A sample of the surface counts as seen when some camera has it inside its
// image, no deeper than the depth cut along its optical axis, and nothing between the camera centre and it
// (an Embree occlusion ray, harness/synth/raycaster.hpp).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "harness/core/intrinsics.hpp"
#include "harness/core/pose.hpp"
#include "harness/synth/mesh.hpp"

namespace rgbd {

/// Samples of `scene`, uniform by area at `per_m2` (seeded), that some camera (camera-to-world poses, +z
/// forward) sees; on `threads` threads, the same samples for any count.
std::vector<Eigen::Vector3d> visible_surface_samples(const synth::TriangleMesh& scene, const std::vector<Pose>& cameras,
                                                     const Intrinsics& K, double max_depth, double per_m2,
                                                     uint64_t seed, int threads);

}  // namespace rgbd
