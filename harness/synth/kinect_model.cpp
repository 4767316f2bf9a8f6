#include "harness/synth/kinect_model.hpp"

#include <algorithm>
#include <cmath>

#include "harness/core/depth_noise.hpp"

namespace rgbd::synth {

double quantise_depth(double z, const KinectSetting& s) {
  if (!(z > 0)) return z;
  const double fb = s.ir_focal_px * s.baseline_m;
  const double level = std::round(s.subpixel * fb / z);  // disparity in 1/subpixel px
  return level > 0 ? fb * s.subpixel / level : 0.0;
}

double depth_step(double z, const KinectSetting& s) { return z * z / (s.subpixel * s.ir_focal_px * s.baseline_m); }

double pre_quantisation_sigma(double z, const KinectSetting& s) {
  const double total = kinect_axial_sigma(z);
  if (!s.quantise) return total;
  const double q = depth_step(z, s);
  return std::sqrt(std::max(total * total - q * q / 12.0, 0.0));
}

Exposure auto_exposure(double lighting, const KinectSetting& s) {
  Exposure e;
  const double L = std::max(lighting, 1e-6);
  e.time_s = std::min(s.reference_exposure_s / L, s.max_exposure_s);
  e.gain = std::clamp(s.reference_exposure_s / (L * e.time_s), 1.0, s.max_gain);
  return e;
}

double to_linear(double value, const KinectSetting& s) {
  return std::pow(std::clamp(value / 255.0, 0.0, 1.0), s.gamma);
}

double sensor_value(double radiance, double lighting, const Exposure& e, const KinectSetting& s, double shot_draw,
                    double read_draw) {
  const double electrons = std::max(0.0, radiance) * lighting * (e.time_s / s.reference_exposure_s) * s.full_well_e;
  const double noisy = electrons + std::sqrt(electrons) * shot_draw + s.read_noise_e * read_draw;
  const double dn = std::clamp(e.gain * noisy / s.full_well_e, 0.0, 1.0);
  return std::round(255.0 * std::pow(dn, 1.0 / s.gamma));
}

}  // namespace rgbd::synth
