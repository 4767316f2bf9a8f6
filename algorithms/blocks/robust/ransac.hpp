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
// inliers within T; MLESAC: its gamma), capped at max_iterations. The best hypothesis is then refit on
// its inliers, and the inliers of the refit taken again, until they stop changing (at most 10 rounds;
// the local optimisation of LO-RANSAC, Chum, Matas & Kittler, DAGM 2003): one refit leaves the inlier
// set chosen by a noisy 3-point sample. Deterministic for a given seed.
// The inlier threshold is T, or, with noise_sigmas = k > 0, per pair max(T, k sqrt(s(z_src)^2 +
// s(z_dst)^2)) with s the Kinect's axial depth noise (harness/core/depth_noise.hpp), both points in
// their camera frames: a fixed 3 cm is below one sigma of a true match's residual at 4 m (2.6 cm per
// point), so a fixed T keeps the near points and biases the fit.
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
    double confidence = 0.999;  ///< p
    Score score = Score::Ransac;
    int em_iterations = 5;    ///< MLESAC: EM steps for gamma per hypothesis (T&Z use a few)
    double noise_sigmas = 0;  ///< k > 0: the threshold grows with depth noise (above); 0: T only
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

/// The same with a squared threshold per pair.
std::vector<int> inliers_within(const Pose& T, const std::vector<Eigen::Vector3d>& src,
                                const std::vector<Eigen::Vector3d>& dst, const std::vector<double>& threshold2);

/// The squared inlier threshold of each pair under `setting` (T^2, or the depth-noise bound above).
std::vector<double> squared_thresholds(const RansacRigid::Setting& setting, const std::vector<Eigen::Vector3d>& src,
                                       const std::vector<Eigen::Vector3d>& dst);

/// "ransac" / "msac" / "mlesac" (for configs); std::invalid_argument otherwise.
RansacRigid::Score robust_score_from_name(const std::string& name);
const char* robust_score_name(RansacRigid::Score score);

}  // namespace rgbd::blocks
