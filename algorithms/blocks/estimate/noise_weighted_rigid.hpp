#pragma once
// Rigid transform from 3D-3D pairs weighted by each point's sensor noise: the maximum-likelihood
// least-squares fit when the pairs' points carry anisotropic Gaussian noise (Kinect v1: axial noise
// growing with z^2, lateral noise of about a pixel; harness/core/depth_noise.hpp). Minimises
//   sum_i e_i^T (C_dst,i + R C_src,i R^T)^-1 e_i,   e_i = R src_i + t - dst_i
// (the combined covariance of Segal, Haehnel, Thrun, "Generalized-ICP", RSS 2009, eq. 2, here with
// known pairs), by Gauss-Newton on a left-multiplied se(3) increment from a starting transform. A point
// pair 3 m away has ~50 times the variance of one at 1 m, which an unweighted Umeyama fit ignores.
#include <vector>

#include <Eigen/Core>

#include "harness/core/pose.hpp"

namespace rgbd::blocks {

struct NoiseWeightedRigid {
  struct Setting {
    double focal_px = 525.0;   ///< focal length for the lateral noise (px)
    double pixel_sigma = 1.0;  ///< feature location noise (px)
    int max_iterations = 10;
    double tolerance = 1e-9;  ///< stop when the increment's norm falls below this
  };
  Setting setting;

  /// dst ~ T src. Starts from `initial` (typically the robust estimator's refit); returns it unchanged
  /// for fewer than 3 pairs or a singular system.
  Pose refine(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
              const Pose& initial) const;

  /// sum J^T W J at T: the cost's Gauss-Newton Hessian, i.e. the inverse covariance of T's left se(3)
  /// increment (rotation first, then translation, as blocks::information_from_points), in 1/m^2.
  Eigen::Matrix<double, 6, 6> information(const std::vector<Eigen::Vector3d>& src,
                                          const std::vector<Eigen::Vector3d>& dst, const Pose& T) const;
};

}  // namespace rgbd::blocks
