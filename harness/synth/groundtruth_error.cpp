#include "harness/synth/groundtruth_error.hpp"

#include <cmath>

#include "harness/synth/noise.hpp"

namespace rgbd::synth {
namespace {

Eigen::Vector3d normal3(uint64_t key) {
  double a, b, c, d;
  gaussian_pair(splitmix64(key), a, b);
  gaussian_pair(splitmix64(key ^ 0xbb67ae8584caa73bULL), c, d);
  return {a, b, c};
}

Eigen::Vector3d unit3(uint64_t key) {
  for (uint64_t k = 0;; ++k) {  // a normal vector's direction is uniform on the sphere
    const Eigen::Vector3d n = normal3(key + k * 0x3c6ef372fe94f82bULL);
    if (n.norm() > 1e-6) return n.normalized();
  }
}

Pose small_rotation_and_shift(const Eigen::Vector3d& rotation_rad, const Eigen::Vector3d& shift) {
  Pose p = Pose::Identity();
  if (rotation_rad.norm() > 0)
    p.linear() = Eigen::AngleAxisd(rotation_rad.norm(), rotation_rad.normalized()).toRotationMatrix();
  p.translation() = shift;
  return p;
}

}  // namespace

Pose calibration_error(double translation_m, double rotation_deg, uint64_t seed) {
  const Eigen::Vector3d axis = unit3(seed * 0x9e3779b97f4a7c15ULL + 1), dir = unit3(seed * 0x9e3779b97f4a7c15ULL + 2);
  return small_rotation_and_shift(axis * rotation_deg * M_PI / 180.0, dir * translation_m);
}

Trajectory with_groundtruth_error(const Trajectory& exact, const GroundTruthError& e, uint64_t seed) {
  Trajectory out = exact;
  for (size_t k = 0; k < out.size(); ++k) {
    const uint64_t key = splitmix64(seed * 0x2545f4914f6cdd1dULL + k);
    const Eigen::Vector3d rot = normal3(key) * (e.noise_deg * M_PI / 180.0), shift = normal3(~key) * e.noise_m;
    out[k].pose = exact[k].pose * e.calibration * small_rotation_and_shift(rot, shift);
  }
  return out;
}

}  // namespace rgbd::synth
