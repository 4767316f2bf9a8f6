#pragma once
// Point-to-point ICP (Besl & McKay, PAMI 1992) with kd-tree correspondences, through PCL's
// pcl::IterativeClosestPoint. PCL stays inside the .cpp: callers see Eigen types and an opaque cloud
// whose kd-tree is built once per frame (prepare step), not once per pair.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/refine/local_registration.hpp"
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
  using Setting = LocalRegistrationSetting;
  using Result = LocalRegistrationResult;
  Setting setting;

  /// Starting from `guess`; throws std::invalid_argument on an empty cloud.
  Result align(const IcpCloud& source, const IcpCloud& target, const Pose& guess) const;
};

}  // namespace rgbd::blocks
