#include "algorithms/blocks/estimate/noise_weighted_rigid.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "harness/core/depth_noise.hpp"

namespace rgbd::blocks {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

/// exp of the se(3) increment (omega, v), applied on the left.
Pose exp_se3(const Eigen::Matrix<double, 6, 1>& d) {
  Pose T = Pose::Identity();
  const Eigen::Vector3d w = d.head<3>();
  const double angle = w.norm();
  if (angle > 1e-12) T.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  T.translation() = d.tail<3>();
  return T;
}

/// One Gauss-Newton linearisation at T: H = sum J^T W J, g = sum J^T W e.
void linearise(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
               const std::vector<Eigen::Matrix3d>& cs, const std::vector<Eigen::Matrix3d>& cd, const Pose& T,
               Eigen::Matrix<double, 6, 6>& H, Eigen::Matrix<double, 6, 1>& g) {
  H.setZero();
  g.setZero();
  const Eigen::Matrix3d R = T.linear();
  for (size_t i = 0; i < src.size(); ++i) {
    const Eigen::Vector3d q = T * src[i];
    const Eigen::Vector3d e = q - dst[i];
    // The weight is held at the current R within a step, as GICP does.
    const Eigen::Matrix3d W = (cd[i] + R * cs[i] * R.transpose()).inverse();
    Eigen::Matrix<double, 3, 6> J;
    J << -skew(q), Eigen::Matrix3d::Identity();  // d(exp(d) q) / d(omega, v) at 0
    H += J.transpose() * W * J;
    g += J.transpose() * W * e;
  }
}

}  // namespace

Eigen::Matrix<double, 6, 6> NoiseWeightedRigid::information(const std::vector<Eigen::Vector3d>& src,
                                                            const std::vector<Eigen::Vector3d>& dst,
                                                            const Pose& T) const {
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  if (src.size() != dst.size()) return H;
  std::vector<Eigen::Matrix3d> cs, cd;
  for (size_t i = 0; i < src.size(); ++i) {
    cs.push_back(kinect_point_covariance(src[i], setting.focal_px, setting.pixel_sigma));
    cd.push_back(kinect_point_covariance(dst[i], setting.focal_px, setting.pixel_sigma));
  }
  Eigen::Matrix<double, 6, 1> g;
  linearise(src, dst, cs, cd, T, H, g);
  return H;
}

Pose NoiseWeightedRigid::refine(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                                const Pose& initial) const {
  const size_t n = src.size();
  if (n < 3 || n != dst.size()) return initial;
  std::vector<Eigen::Matrix3d> cs(n), cd(n);
  for (size_t i = 0; i < n; ++i) {
    cs[i] = kinect_point_covariance(src[i], setting.focal_px, setting.pixel_sigma);
    cd[i] = kinect_point_covariance(dst[i], setting.focal_px, setting.pixel_sigma);
  }
  Pose T = initial;
  for (int it = 0; it < setting.max_iterations; ++it) {
    Eigen::Matrix<double, 6, 6> H;
    Eigen::Matrix<double, 6, 1> g;
    linearise(src, dst, cs, cd, T, H, g);
    Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(H);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return T;
    const Eigen::Matrix<double, 6, 1> d = -ldlt.solve(g);
    if (!d.allFinite()) return T;
    T = exp_se3(d) * T;
    if (d.norm() < setting.tolerance) break;
  }
  return T;
}

}  // namespace rgbd::blocks
