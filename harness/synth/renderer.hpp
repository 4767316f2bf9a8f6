#pragma once
// Ray-cast rendering of a Scene into a 640x480 colour + depth pair, with the Kinect noise model.
#include <cstdint>

#include <opencv2/core.hpp>

#include "harness/core/depth_noise.hpp"
#include "harness/core/intrinsics.hpp"
#include "harness/core/pose.hpp"
#include "harness/synth/scene.hpp"

namespace rgbd::synth {

struct RenderOptions {
  bool noise = true;                        ///< depth and colour noise; false gives exact depth (tests)
  double lighting = 1.0;                    ///< colour gain: 1 = standard light; paper 001's low light ~0.35
  double colour_noise = 2.0;                ///< sensor noise, grey levels (std)
  double min_depth = 0.5, max_depth = 6.0;  ///< Kinect v1 valid range; outside is 0 (invalid)
};

/// Renders the view of a camera at T_world_cam (optical frame: x right, y down, z forward). Depth is
/// z in metres (CV_32F, 0 invalid); colour is BGR. Noise is a pure function of (noise_seed, pixel), so
/// the image is the same for any thread count.
void render_view(const Scene& scene, const Intrinsics& K, const Pose& T_world_cam, const RenderOptions& opt,
                 uint64_t noise_seed, cv::Mat& bgr, cv::Mat& depth);

}  // namespace rgbd::synth
