#include "harness/metrics/ate.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "harness/core/error.hpp"
#include "harness/io/tum_lists.hpp"

namespace rgbd {

void align_positions_horn(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& gt,
                          Eigen::Matrix3d& R, Eigen::Vector3d& t) {
  Eigen::Vector3d mu_est = Eigen::Vector3d::Zero(), mu_gt = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < est.size(); ++i) {
    mu_est += est[i];
    mu_gt += gt[i];
  }
  mu_est /= double(est.size());
  mu_gt /= double(gt.size());
  Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < est.size(); ++i) W += (est[i] - mu_est) * (gt[i] - mu_gt).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(W.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d U = svd.matrixU(), Vh = svd.matrixV().transpose();
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (U.determinant() * Vh.determinant() < 0) S(2, 2) = -1;
  R = U * S * Vh;
  t = mu_gt - R * mu_est;
}

AteResult compute_ate(const Trajectory& gt, const Trajectory& est, double max_difference, double offset) {
  std::vector<double> gt_stamps, est_stamps;
  for (const auto& p : gt) gt_stamps.push_back(p.stamp);
  for (const auto& p : est) est_stamps.push_back(p.stamp);
  const auto matches = associate(gt_stamps, est_stamps, offset, max_difference);
  if (matches.size() < 2)
    throw InputError("ATE: only " + std::to_string(matches.size()) +
                     " estimate stamps associate with ground truth (max difference " + std::to_string(max_difference) +
                     " s)");
  std::vector<Eigen::Vector3d> p_gt, p_est;
  AteResult r;
  for (auto [i, j] : matches) {
    p_gt.push_back(gt[i].pose.translation());
    p_est.push_back(est[j].pose.translation());
    r.matches.emplace_back(gt[i].stamp, est[j].stamp);
  }
  align_positions_horn(p_est, p_gt, r.rotation, r.translation);
  for (size_t k = 0; k < p_est.size(); ++k)
    r.errors.push_back((r.rotation * p_est[k] + r.translation - p_gt[k]).norm());
  r.error = summarize(r.errors);
  return r;
}

}  // namespace rgbd
