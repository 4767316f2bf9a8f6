#pragma once
// Generalized-ICP (Segal, Haehnel & Thrun, RSS 2009) through pcl::GeneralizedIterativeClosestPoint:
// plane-to-plane ICP in which each point carries a covariance from its k nearest neighbours (eq. 2 with
// C = R diag(eps, 1, 1) R^T, sec. III.B), minimised with BFGS. Single-threaded in PCL 1.13.
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/refine/icp_point_to_point.hpp"
#include "harness/core/pose.hpp"

namespace rgbd::blocks {

struct Gicp {
  struct Setting {
    double max_correspondence_distance = 0.05;  ///< metres
    int max_iterations = 30;
    int covariance_neighbours = 20;          ///< PCL's default k for the per-point covariances
    double transformation_epsilon = 1e-6;    ///< PCL: squared change of the transform between iterations
    double euclidean_fitness_epsilon = 1e-8;
  };
  struct Result {
    Pose transform = Pose::Identity();  ///< target ~ transform * source
    bool converged = false;
    int inliers = 0;     ///< source points within max_correspondence_distance of the target after alignment
    double rmse = 0;     ///< RMS distance of those inliers (m)
  };
  Setting setting;

  /// Starting from `guess`; the kd-trees of the per-frame IcpClouds are reused, the covariances are
  /// computed per call (PCL 1.13 keeps them inside the registration object). Throws on empty clouds.
  Result align(const IcpCloud& source, const IcpCloud& target, const Pose& guess) const;
};

}  // namespace rgbd::blocks
