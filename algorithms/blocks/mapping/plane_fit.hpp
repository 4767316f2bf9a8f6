#pragma once
// A plane through the most points: PCL's RANSAC plane segmentation (SACSegmentation's steps for SACMODEL_PLANE,
// Fischler & Bolles 1981), its coefficients refined by least squares on the inliers. Used to find a
// reconstructed room's walls (paper 002, Table 1). PCL seeds its sampler with a fixed value, so the
// result is the same on every run. Its inlier count is ours, with PCL's arithmetic: the same planes, faster.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace rgbd::blocks {

struct PlaneFit {
  struct Setting {
    double distance_threshold = 0.03;  ///< m, inlier band (the maps' depth noise at 3-5 m is ~1-4 cm)
    int max_iterations = 1000;
  };
  struct Result {
    bool ok = false;
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit; the plane is normal . x + offset = 0
    double offset = 0;
    std::vector<int> inliers;
  };
  Setting setting;

  /// Fewer than 3 points, or no plane found: ok = false.
  Result fit(const std::vector<Eigen::Vector3d>& points) const;

  /// Sequential RANSAC: the plane through the most points, then the plane through the most of the rest,
  /// and so on, while a plane holds at least `min_inliers` points (at most `max_planes`). Inlier indices
  /// are into `points`; no point belongs to two planes.
  std::vector<Result> segment(const std::vector<Eigen::Vector3d>& points, int max_planes, size_t min_inliers) const;
};

/// RANSAC's inlier count for the plane a x + b y + c z + d = 0 (plane = (a, b, c, d)) over n points given as x, y
/// and z arrays: the points with |(a x + c z) + (b y + d)| < threshold, evaluated in float as PCL's
/// SampleConsensusModelPlane::countWithinDistanceStandard does, so that the counts are PCL's exactly.
size_t count_plane_inliers(const float* x, const float* y, const float* z, size_t n, const Eigen::Vector4f& plane,
                           double threshold);

}  // namespace rgbd::blocks
