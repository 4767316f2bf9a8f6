#pragma once
// Match filtering by a RANSAC homography (Fischler & Bolles 1981) through cv::findHomography, as
// paper 003 sec. 3.2 does: a 2D model used only to sort out bad matches before a 3D estimate. OpenCV's
// RANSAC seeds its own cv::RNG the same way on every call, so the result depends only on the points.
#include <vector>

#include <opencv2/core.hpp>

namespace rgbd::blocks {

struct HomographyFilter {
  struct Setting {
    double reprojection_threshold_px = 3.0;  ///< OpenCV's default for findHomography
    int max_iterations = 2000;               ///< OpenCV's default
    double confidence = 0.995;               ///< OpenCV's default
  };
  Setting setting;

  /// Indices of the pairs (from[i] -> to[i]) consistent with the best homography; empty when fewer
  /// than 4 pairs or no homography was found.
  std::vector<int> inliers(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to) const;
};

}  // namespace rgbd::blocks
