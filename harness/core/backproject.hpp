#pragma once
// Pixel + depth -> 3D point in the camera frame (x right, y down, z forward).
// Paper 002 eqs 7-9 write this as X = -(x - x0) a z, Y = -(y - y0) a z, Z = z with one calibrated
// factor a and mirrored axes; the pinhole model below is the same map with a = 1/f per axis, in the
// TUM / OpenCV axis convention.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "harness/core/intrinsics.hpp"

namespace rgbd {

inline Eigen::Vector3d backproject(const Intrinsics& K, double u, double v, double z) {
  return {(u - K.cx) * z / K.fx, (v - K.cy) * z / K.fy, z};
}

/// Depth at the pixel nearest to (u, v); 0 where invalid or outside the image.
float depth_at(const cv::Mat& depth_m, double u, double v);

/// Back-projects keypoint pixels. Points without valid depth are NaN. With `undistort`, the pixel is
/// first undistorted with the intrinsics' distortion (depth is still read at the raw pixel, because
/// the depth image is registered to the raw colour image).
std::vector<Eigen::Vector3d> backproject_pixels(const Intrinsics& K, const cv::Mat& depth_m,
                                                const std::vector<cv::Point2f>& pixels, bool undistort);

/// The same for keypoints (their pt), as the 2D-feature methods need.
std::vector<Eigen::Vector3d> backproject_keypoints(const Intrinsics& K, const cv::Mat& depth_m,
                                                   const std::vector<cv::KeyPoint>& keypoints, bool undistort);

/// Every `stride`-th pixel (both directions) with valid depth up to max_depth, back-projected.
std::vector<Eigen::Vector3f> depth_to_points(const Intrinsics& K, const cv::Mat& depth_m, int stride, double max_depth);

}  // namespace rgbd
