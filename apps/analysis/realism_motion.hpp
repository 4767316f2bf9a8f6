#pragma once
// How far and how blurred the scene moves through the image: two rows of `rgbd-bench realism`.
// A synthetic path can match a recording's 6-DoF speeds and still move the scene less through the image:
// a gaze held on one point turns the camera against its own translation (the desk path of generator 6
// moved the desk 11.7 px per stride-5 pair, fr1/xyz's tune half 26.0 px). Matching and photometric
// alignment see the image motion, and the motion blur follows it, so both are measured here from the
// ground truth and the depth the sequence itself gives.
#include <cmath>
#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

#include "harness/core/intrinsics.hpp"
#include "harness/core/pose.hpp"
#include "harness/io/dataset.hpp"

namespace rgbd {

/// Median displacement [px] of the pixels on a `grid_px` grid that have depth in `depth_from`, moved into
/// the other frame by `to_from` (T_to_from, from the ground truth) and projected again. Pinhole: the
/// lens distortion is left out (it shifts a displacement by ~1% at fr1's image edge). NaN without depth.
double image_motion_px(const cv::Mat& depth_from, const Pose& to_from, const Intrinsics& K, int grid_px = 20);

/// Variance of the 3 x 3 Laplacian of a grey image: the fine-detail energy that motion blur removes.
double laplacian_variance(const cv::Mat& grey);

/// Median `sharpness` of the fastest third of the frames (by `speed`) over its median for the slowest
/// third: ~1 when blur does not follow the motion, lower the more it does. NaN below 6 frames.
double fast_over_slow(const std::vector<double>& speed, const std::vector<double>& sharpness);

struct MotionStats {
  size_t frames = 0;                      ///< frames with ground truth both sides
  double motion_5_px = NAN;               ///< median image motion between frames 5 apart (a stride-5 pair)
  double motion_1_px = NAN;               ///< median image motion per frame interval (over frames i-1 to i+1, halved)
  double sharpness_fast_over_slow = NAN;  ///< fast_over_slow(motion per frame, Laplacian variance)
};

/// Over (at most `max_frames`, evenly spread) frames of `seq` with ground truth: needs a ground truth,
/// else every figure is NaN.
MotionStats measure_motion(const Sequence& seq, size_t max_frames = 240);

}  // namespace rgbd
