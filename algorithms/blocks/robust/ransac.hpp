#pragma once
// Robust estimation of a rigid 3D-3D transform from correspondences with outliers: one sampler, three
// scores (Torr & Zisserman, "MLESAC: A new robust estimator...", CVIU 78, 2000), chosen by Setting::score.
//   RANSAC (Fischler & Bolles 1981): maximise the number of residuals e_i with e_i^2 < T^2
//                                    (T&Z eq. 8 with the top-hat rho: 0 inside, 1 outside).
//   MSAC   (T&Z eq. 9):              minimise sum rho2(e_i^2), rho2 = e^2 inside T, T^2 outside.
//   MLESAC (T&Z eqs 10-13):          minimise -sum log(gamma p_in(e_i) + (1 - gamma) / nu), a mixture of
//                                    isotropic 3D Gaussian inlier residuals (sigma = T / sqrt(7.815):
//                                    T holds 95% of inliers, chi-square with 3 dof) and outliers uniform
//                                    over the volume nu of the target points' bounding box; the mixing
//                                    weight gamma is found per hypothesis by EM (T&Z sec. 4.1).
// All three draw the same minimal samples of 3 pairs from the seed, fit them with Umeyama, and stop
// adaptively at N = log(1 - p) / log(1 - w^3) with the best hypothesis's inlier ratio w (RANSAC and MSAC:
// inliers within T; MLESAC: its gamma), capped at max_iterations. The best hypothesis is refit on its
// inliers (residual within T). Deterministic for a given seed.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "harness/core/pose.hpp"

namespace rgbd::blocks {

struct RansacRigid {
  enum class Score { Ransac, Msac, Mlesac };
  struct Setting {
    double inlier_threshold = 0.03;  ///< T, metres
    int max_iterations = 1000;
    double confidence = 0.999;       ///< p
    Score score = Score::Ransac;
    int em_iterations = 5;           ///< MLESAC: EM steps for gamma per hypothesis (T&Z use a few)
  };
  struct Result {
    bool ok = false;
    Pose transform = Pose::Identity();  ///< dst ~ transform * src, refit on the inliers
    std::vector<int> inliers;
    int iterations = 0;
    double cost = 0;          ///< the score's value for the best hypothesis (before the refit)
    double inlier_ratio = 0;  ///< MLESAC: the mixture's gamma; otherwise inliers / pairs
  };
  Setting setting;

  Result estimate(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                  uint64_t seed) const;
};

/// Indices of the pairs with |T src_i - dst_i| < threshold.
std::vector<int> inliers_within(const Pose& T, const std::vector<Eigen::Vector3d>& src,
                                const std::vector<Eigen::Vector3d>& dst, double threshold);

/// "ransac" / "msac" / "mlesac" (for configs); std::invalid_argument otherwise.
RansacRigid::Score robust_score_from_name(const std::string& name);
const char* robust_score_name(RansacRigid::Score score);

}  // namespace rgbd::blocks
