#pragma once
// The Kinect v1 sensor model of the ray-traced generator: the pure functions of the options in
// harness/synth/config/kinect_setting.hpp; the renderer (kinect_renderer.hpp) applies them.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "harness/synth/config/kinect_setting.hpp"

namespace rgbd::synth {

/// Depth z (m) after quantising its disparity f b / z (f = s.ir_focal_px) to 1/subpixel px.
double quantise_depth(double z, const KinectSetting& s);
/// The depth step between neighbouring disparity levels at z: z^2 / (subpixel f b) to first order.
double depth_step(double z, const KinectSetting& s);
/// The axial noise to draw before quantising: Nguyen et al.'s sigma_z (depth_noise.hpp) is the scatter of
/// the sensor's output, quantisation included, so with `quantise` on the quantisation's own variance
/// (step^2 / 12, a uniform rounding error) is taken out of it rather than added to it a second time
/// (within the 0.5-6 m range the step's share stays below sigma_z; were it above, nothing would be drawn).
double pre_quantisation_sigma(double z, const KinectSetting& s);

struct Exposure {
  double time_s = 0, gain = 1;
};
/// Auto exposure for light level `lighting` (1 = standard).
Exposure auto_exposure(double lighting, const KinectSetting& s);

/// 8-bit pixel value of a surface of linear radiance `radiance` (0-1: white under standard light) at
/// light level `lighting`, with standard normal draws for shot and read noise (0, 0: noise-free).
double sensor_value(double radiance, double lighting, const Exposure& e, const KinectSetting& s, double shot_draw,
                    double read_draw);

/// sRGB-like texture value (0-255) to linear reflectance and back (the model's gamma).
double to_linear(double value, const KinectSetting& s);

}  // namespace rgbd::synth
