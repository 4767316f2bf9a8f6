#include "harness/core/pose.hpp"

#include "harness/core/eigen_kernels.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace rgbd {
namespace {
// Every program that uses poses computes with the pinned Eigen blocking (harness/core/eigen_kernels.hpp).
[[maybe_unused]] const bool eigen_pinned = eigen_cache_sizes_pinned();
}  // namespace

Pose pose_from_tum(double tx, double ty, double tz, double qx, double qy, double qz, double qw) {
  Pose T = Pose::Identity();
  Eigen::Quaterniond q(qw, qx, qy, qz);
  // evaluate_rpe.py's transform44 returns a pure translation for a (near) zero quaternion.
  if (q.squaredNorm() > 1e-12) T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(tx, ty, tz);
  return T;
}

double rotation_angle(const Pose& T) {
  const double c = (T.linear().trace() - 1.0) / 2.0;
  return std::acos(std::min(1.0, std::max(-1.0, c)));
}

Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) S(2, 2) = -1;
  return svd.matrixU() * S * svd.matrixV().transpose();
}

}  // namespace rgbd
