#pragma once
// Generalized-ICP (Segal, Haehnel & Thrun, RSS 2009) through pcl::GeneralizedIterativeClosestPoint:
// plane-to-plane ICP in which each point carries a covariance from its k nearest neighbours (eq. 2 with
// C = R diag(eps, 1, 1) R^T, sec. III.B), minimised with BFGS. Single-threaded in PCL 1.13.
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/refine/icp_point_to_point.hpp"
#include "algorithms/blocks/refine/local_registration.hpp"
#include "harness/core/pose.hpp"

namespace rgbd::blocks {

struct Gicp {
  struct Setting : LocalRegistrationSetting {
    int covariance_neighbours = 20;  ///< PCL's default k for the per-point covariances
  };
  using Result = LocalRegistrationResult;
  Setting setting;

  /// Starting from `guess`; the kd-trees of the per-frame IcpClouds are reused, the covariances are
  /// computed per call (PCL 1.13 keeps them inside the registration object). Throws on empty clouds.
  Result align(const IcpCloud& source, const IcpCloud& target, const Pose& guess) const;
};

}  // namespace rgbd::blocks
