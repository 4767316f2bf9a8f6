#pragma once
// Point-to-plane ICP (Chen & Medioni, IVC 1992) with PCL's linearised least-squares step
// (pcl::IterativeClosestPointWithNormals + TransformationEstimationPointToPlaneLLS, Low 2004): each
// iteration minimises sum ((R p + t - q) . n_q)^2 over kd-tree nearest neighbours q of the target.
// PCL stays inside the .cpp; the cloud and its kd-tree are built once per frame.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/refine/local_registration.hpp"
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
  using Setting = LocalRegistrationSetting;
  using Result = LocalRegistrationResult;
  Setting setting;

  /// Starting from `guess`; throws std::invalid_argument on an empty cloud.
  Result align(const OrientedCloud& source, const OrientedCloud& target, const Pose& guess) const;
};

}  // namespace rgbd::blocks
