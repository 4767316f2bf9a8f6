#pragma once
// Point-to-point ICP (Besl & McKay, PAMI 1992) with kd-tree correspondences, through PCL's
// pcl::IterativeClosestPoint. PCL stays inside the .cpp: callers see Eigen types and an opaque cloud
// whose kd-tree is built once per frame (prepare step), not once per pair.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "harness/core/pose.hpp"

namespace rgbd::blocks {

/// A point cloud with its kd-tree, ready to be an ICP target or source.
class IcpCloud {
 public:
  explicit IcpCloud(const std::vector<Eigen::Vector3f>& points);
  ~IcpCloud();
  size_t size() const;
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct IcpPointToPoint {
  struct Setting {
    double max_correspondence_distance = 0.05;  ///< metres
    int max_iterations = 30;
    double transformation_epsilon = 1e-6;  ///< PCL: squared change of the transform between iterations
    double euclidean_fitness_epsilon = 1e-8;
  };
  struct Result {
    Pose transform = Pose::Identity();  ///< target ~ transform * source
    bool converged = false;
    int inliers = 0;     ///< source points within max_correspondence_distance of the target after alignment
    double rmse = 0;     ///< RMS distance of those inliers (m)
  };
  Setting setting;

  /// Starting from `guess`; throws std::invalid_argument on an empty cloud.
  Result align(const IcpCloud& source, const IcpCloud& target, const Pose& guess) const;
};

}  // namespace rgbd::blocks
