#pragma once
// Point-to-plane ICP (Chen & Medioni, IVC 1992) with PCL's linearised least-squares step
// (pcl::IterativeClosestPointWithNormals + TransformationEstimationPointToPlaneLLS, Low 2004): each
// iteration minimises sum ((R p + t - q) . n_q)^2 over kd-tree nearest neighbours q of the target.
// PCL stays inside the .cpp; the cloud and its kd-tree are built once per frame.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "harness/core/pose.hpp"

namespace rgbd::blocks {

/// Points with unit normals (a normal per point) and a kd-tree over them.
class OrientedCloud {
 public:
  OrientedCloud(const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Vector3f>& normals);
  ~OrientedCloud();
  size_t size() const;
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct IcpPointToPlane {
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
  Result align(const OrientedCloud& source, const OrientedCloud& target, const Pose& guess) const;
};

}  // namespace rgbd::blocks
