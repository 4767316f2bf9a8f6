#include "algorithms/blocks/estimate/rigid_transform.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace rgbd::blocks {

std::optional<Pose> estimate_rigid(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                                   std::string* why) {
  if (src.size() < 3 || src.size() != dst.size()) {
    if (why) *why = "rigid estimate needs >= 3 point pairs, have " + std::to_string(src.size());
    return std::nullopt;
  }
  Eigen::Matrix3Xd S(3, src.size()), D(3, dst.size());
  for (size_t i = 0; i < src.size(); ++i) {
    S.col(i) = src[i];
    D.col(i) = dst[i];
  }
  // Collinear (or coincident) points leave the rotation about their line undetermined.
  const Eigen::Matrix3Xd centred = S.colwise() - S.rowwise().mean();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(centred * centred.transpose());
  if (svd.singularValues()(1) < 1e-10 * std::max(1.0, svd.singularValues()(0))) {
    if (why) *why = "degenerate point set (collinear or identical points)";
    return std::nullopt;
  }
  Pose T = Pose::Identity();
  T.matrix() = Eigen::umeyama(S, D, /*with_scaling=*/false);
  return T;
}

Pose rigid_from_affine(const Eigen::Matrix<double, 3, 4>& M, const std::vector<Eigen::Vector3d>& src,
                       const std::vector<Eigen::Vector3d>& dst) {
  Eigen::Vector3d mean_src = Eigen::Vector3d::Zero(), mean_dst = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < src.size(); ++i) mean_src += src[i], mean_dst += dst[i];
  mean_src /= double(src.size());
  mean_dst /= double(src.size());
  Pose T = Pose::Identity();
  T.linear() = nearest_rotation(M.leftCols<3>());
  T.translation() = mean_dst - T.linear() * mean_src;
  return T;
}

std::optional<Eigen::Matrix<double, 3, 4>> estimate_affine(const std::vector<Eigen::Vector3d>& src,
                                                           const std::vector<Eigen::Vector3d>& dst, size_t min_pairs,
                                                           std::string* why) {
  const size_t n = src.size();
  if (n < std::max<size_t>(min_pairs, 4) || n != dst.size()) {
    if (why)
      *why = "affine estimate needs >= " + std::to_string(std::max<size_t>(min_pairs, 4)) + " point pairs, have " +
             std::to_string(n);
    return std::nullopt;
  }
  // Rows [x y z 1] (eq 12 written per point); the three output coordinates share the design matrix.
  Eigen::MatrixXd A(n, 4), B(n, 3);
  for (size_t i = 0; i < n; ++i) {
    A.row(i) << src[i].transpose(), 1.0;
    B.row(i) = dst[i].transpose();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(1e-6);
  if (qr.rank() < 4) {
    if (why)
      *why = "degenerate point set for the affine model (coplanar points; rank " + std::to_string(qr.rank()) + ")";
    return std::nullopt;
  }
  const Eigen::Matrix<double, 4, 3> X = qr.solve(B);
  return Eigen::Matrix<double, 3, 4>(X.transpose());
}

double thinness(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : points) C += (p - mean) * (p - mean).transpose();
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvalues();  // ascending
  return ev(2) > 0 ? std::sqrt(std::max(0.0, ev(0)) / ev(2)) : 0.0;
}

std::vector<double> residuals(const Eigen::Matrix<double, 3, 4>& M, const std::vector<Eigen::Vector3d>& src,
                              const std::vector<Eigen::Vector3d>& dst) {
  std::vector<double> r(src.size());
  for (size_t i = 0; i < src.size(); ++i) r[i] = (M.leftCols<3>() * src[i] + M.col(3) - dst[i]).norm();
  return r;
}

}  // namespace rgbd::blocks
