#pragma once
// Kinect v1 depth noise, used by the synthetic renderer to add it and by estimators to weight by it.
#include <Eigen/Core>

namespace rgbd {

/// Axial (along the ray) depth noise of a Kinect v1 at distance z (Nguyen, Izadi, Lovell, "Modeling Kinect
/// sensor noise for improved 3D reconstruction and tracking", 3DIMPVT 2012, eq. 6 for 10-60 deg surfaces):
/// 0.0012 + 0.0019 (z - 0.4)^2 m.
inline double kinect_axial_sigma(double z) { return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4); }

/// Covariance of a back-projected point p (camera frame) from a pixel located to within `pixel_sigma`
/// px with focal length `focal` px and the axial noise above: sigma_lat^2 I + (sigma_z^2 - sigma_lat^2) r r^T,
/// r the unit ray through p, sigma_lat = z pixel_sigma / focal (Nguyen et al. 2012 sec. 4 take the
/// lateral noise as ~1 px at z / f).
inline Eigen::Matrix3d kinect_point_covariance(const Eigen::Vector3d& p, double focal, double pixel_sigma) {
  const double z = p.z();
  const double s_lat = z * pixel_sigma / focal, s_ax = kinect_axial_sigma(z);
  const Eigen::Vector3d r = p.normalized();
  return s_lat * s_lat * Eigen::Matrix3d::Identity() + (s_ax * s_ax - s_lat * s_lat) * r * r.transpose();
}

}  // namespace rgbd
