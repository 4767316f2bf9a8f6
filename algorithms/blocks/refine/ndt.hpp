#pragma once
// The 3D Normal-Distributions Transform (Magnusson, PhD thesis, Örebro 2009; Biber & Strasser 2003)
// through PCL's pcl::NormalDistributionsTransform: the target is summarised as one Gaussian per voxel
// cell, and the source pose maximises the summed likelihood (Newton steps with a More-Thuente line
// search). PCL stays inside the .cpp. PCL 1.13's NDT is single-threaded and draws nothing at random,
// so its result depends only on its inputs.
#include <vector>

#include <Eigen/Core>

#include "harness/core/pose.hpp"

namespace rgbd::blocks {

struct NdtRefine {
  struct Setting {
    double resolution = 0.10;              ///< voxel cell side (m); Magnusson 2009 ch. 6: the cell size sets the basin
    double step_size = 0.10;               ///< More-Thuente line search: maximum step length (m)
    double transformation_epsilon = 1e-4;  ///< stop when the transform changes less than this (m / rad)
    int max_iterations = 35;               ///< PCL's default
    double outlier_ratio = 0.55;           ///< PCL's default mixture weight of the uniform outlier term
  };
  struct Result {
    Pose transform = Pose::Identity();  ///< target ~ transform * source
    bool converged = false;
    int iterations = 0;
    double fitness = 0;     ///< mean squared distance of source points to their nearest target point (m^2)
    double likelihood = 0;  ///< PCL's transformation likelihood: the NDT score per source point
  };
  Setting setting;

  /// From `guess`; throws std::invalid_argument on an empty cloud.
  Result align(const std::vector<Eigen::Vector3f>& source, const std::vector<Eigen::Vector3f>& target,
               const Pose& guess) const;
};

}  // namespace rgbd::blocks
