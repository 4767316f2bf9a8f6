#pragma once
// RANSAC for a rigid 3D-3D transform (Fischler & Bolles, CACM 1981): minimal samples of 3 pairs,
// Umeyama fit, inliers within a distance, adaptive stopping N = log(1 - p) / log(1 - w^3) with
// confidence p and the best inlier ratio w so far, final refit on the inliers. Deterministic: every
// random draw comes from the given seed.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "harness/core/pose.hpp"

namespace rgbd::blocks {

struct RansacRigid {
  struct Setting {
    double inlier_threshold = 0.03;  ///< metres
    int max_iterations = 1000;
    double confidence = 0.999;
  };
  struct Result {
    bool ok = false;
    Pose transform = Pose::Identity();  ///< dst ~ transform * src, refit on the inliers
    std::vector<int> inliers;
    int iterations = 0;
  };
  Setting setting;

  Result estimate(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                  uint64_t seed) const;
};

}  // namespace rgbd::blocks
