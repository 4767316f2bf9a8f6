#include "harness/core/backproject.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>

namespace rgbd {

float depth_at(const cv::Mat& depth_m, double u, double v) {
  const int x = static_cast<int>(std::lround(u)), y = static_cast<int>(std::lround(v));
  if (x < 0 || y < 0 || x >= depth_m.cols || y >= depth_m.rows) return 0.f;
  const float z = depth_m.at<float>(y, x);
  return std::isfinite(z) && z > 0.f ? z : 0.f;
}

std::vector<Eigen::Vector3d> backproject_pixels(const Intrinsics& K, const cv::Mat& depth_m,
                                                const std::vector<cv::Point2f>& pixels, bool undistort) {
  std::vector<cv::Point2f> ideal = pixels;
  if (undistort && K.has_distortion() && !pixels.empty()) {
    const cv::Matx33d Km(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
    const cv::Mat dist(1, 5, CV_64F, const_cast<double*>(K.distortion.data()));
    cv::undistortPoints(pixels, ideal, Km, dist, cv::noArray(), Km);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Eigen::Vector3d> points(pixels.size(), Eigen::Vector3d::Constant(nan));
  for (size_t i = 0; i < pixels.size(); ++i) {
    const float z = depth_at(depth_m, pixels[i].x, pixels[i].y);
    if (z > 0.f) points[i] = backproject(K, ideal[i].x, ideal[i].y, z);
  }
  return points;
}

std::vector<Eigen::Vector3d> backproject_keypoints(const Intrinsics& K, const cv::Mat& depth_m,
                                                   const std::vector<cv::KeyPoint>& keypoints, bool undistort) {
  std::vector<cv::Point2f> pixels;
  pixels.reserve(keypoints.size());
  for (const auto& kp : keypoints) pixels.push_back(kp.pt);
  return backproject_pixels(K, depth_m, pixels, undistort);
}

std::vector<Eigen::Vector3f> depth_to_points(const Intrinsics& K, const cv::Mat& depth_m, int stride,
                                             double max_depth) {
  std::vector<Eigen::Vector3f> pts;
  stride = std::max(1, stride);
  pts.reserve(size_t(depth_m.rows / stride + 1) * size_t(depth_m.cols / stride + 1));
  for (int v = 0; v < depth_m.rows; v += stride) {
    const float* row = depth_m.ptr<float>(v);
    for (int u = 0; u < depth_m.cols; u += stride)
      if (const float z = row[u]; std::isfinite(z) && z > 0.f && z <= max_depth)
        pts.push_back(backproject(K, u, v, z).cast<float>());
  }
  return pts;
}

}  // namespace rgbd
