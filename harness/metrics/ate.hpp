#pragma once
// Absolute trajectory error with the semantics of TUM's evaluate_ate.py (docs/metrics.md).
#include <utility>
#include <vector>

#include "harness/core/trajectory.hpp"
#include "harness/metrics/stats.hpp"

namespace rgbd {

struct AteResult {
  ErrorStats error;                                        ///< metres; error.rmse is the script's default output
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< aligns estimate onto ground truth
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  std::vector<std::pair<double, double>> matches;  ///< (gt stamp, estimate stamp), by time
  std::vector<double> errors;                      ///< per match, metres
};

/// Horn's closed-form alignment of positions (no scale): W = sum (p_est - mu_est)(p_gt - mu_gt)^T,
/// U, d, Vh = svd(W^T), R = U S Vh with S = diag(1, 1, -1) when det(U) det(Vh) < 0, t = mu_gt - R mu_est.
void align_positions_horn(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& gt,
                          Eigen::Matrix3d& R, Eigen::Vector3d& t);

/// Associates by stamp (associate.py, max 0.02 s, offset 0), aligns, and summarises the residuals.
/// InputError if fewer than 2 stamps associate.
AteResult compute_ate(const Trajectory& gt, const Trajectory& est, double max_difference = 0.02, double offset = 0.0);

}  // namespace rgbd
