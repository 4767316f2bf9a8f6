#pragma once
// 2D feature matches -> 3D point pairs: what every feature method does between matching and estimation.
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace rgbd::blocks {

/// The 3D pairs of `matches` (queryIdx indexes the source frame's points, trainIdx the target's) whose
/// both keypoints have depth; a keypoint without depth has a NaN point. Appends to src / dst.
inline void matched_points(const std::vector<cv::DMatch>& matches, const std::vector<Eigen::Vector3d>& source_points,
                           const std::vector<Eigen::Vector3d>& target_points, std::vector<Eigen::Vector3d>& src,
                           std::vector<Eigen::Vector3d>& dst) {
  for (const auto& m : matches) {
    const Eigen::Vector3d& p = source_points[size_t(m.queryIdx)];
    const Eigen::Vector3d& q = target_points[size_t(m.trainIdx)];
    if (std::isfinite(p.x()) && std::isfinite(q.x())) src.push_back(p), dst.push_back(q);
  }
}

/// The pairs at `indices` (e.g. a robust estimator's inliers).
inline void select_pairs(const std::vector<int>& indices, std::vector<Eigen::Vector3d>& src,
                         std::vector<Eigen::Vector3d>& dst) {
  std::vector<Eigen::Vector3d> s, d;
  s.reserve(indices.size()), d.reserve(indices.size());
  for (int i : indices) s.push_back(src[size_t(i)]), d.push_back(dst[size_t(i)]);
  src.swap(s);
  dst.swap(d);
}

}  // namespace rgbd::blocks
