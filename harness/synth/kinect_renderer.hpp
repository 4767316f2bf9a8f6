#pragma once
// Renders a MeshScene as a Kinect v1 would record it (kinect_model.hpp): depth by Embree ray casting at
// the depth stamp's pose, with the projector's shadow, grazing, material and edge dropouts, disparity
// noise and quantisation; colour integrated over the exposure along the trajectory (motion blur,
// optionally a rolling shutter) through the photon-transfer model. Deterministic for a seed, whatever
// the thread count.
#include <cstdint>
#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "harness/core/intrinsics.hpp"
#include "harness/core/pose.hpp"
#include "harness/synth/kinect_model.hpp"
#include "harness/synth/mesh_scene.hpp"
#include "harness/synth/raycaster.hpp"

namespace rgbd::synth {

/// The camera pose T_world_cam at a time on the path (s); must be a pure function (called from threads).
using PoseAt = std::function<Pose(double)>;

class KinectRenderer {
 public:
  /// `K` is the ideal camera; with s.distortion, intrinsics() carries TUM fr1's distortion, which the
  /// images then have.
  KinectRenderer(const MeshScene& scene, const Intrinsics& K, const KinectSetting& s);

  const Intrinsics& intrinsics() const { return K_; }
  const RayCaster& caster() const { return caster_; }

  /// Depth (CV_32F metres, 0 = no depth) at pose_at(t_depth). `effects` false: the exact depth of an
  /// ideal pinhole camera (tests, and `noise: false`).
  void render_depth(const PoseAt& pose_at, double t_depth, bool effects, uint64_t seed, cv::Mat& depth) const;

  /// Colour (BGR) exposed around t_colour at light level `lighting`; `effects` false: the surface colour
  /// at t_colour through the gamma only (no blur, no noise).
  void render_colour(const PoseAt& pose_at, double t_colour, double lighting, bool effects, uint64_t seed,
                     cv::Mat& bgr) const;

  /// Renders needed to blur the exposure [t - e/2, t + e/2]: the image motion of points 2 m ahead over it,
  /// one render per blur_sample_px px (1 without blur).
  int blur_samples(const PoseAt& pose_at, double t, double exposure_s) const;

 private:
  static constexpr unsigned char kShadowed = 2;  ///< `dropped` value of a pixel the projector cannot light
  /// KinectSetting::fattening_px on the exact depth and the drop mask (1: no depth, kShadowed: shadow).
  void fatten_foreground(cv::Mat& exact, cv::Mat& dropped) const;
  /// The true depth along each depth pixel's ray (`exact`) and what the IR pattern cannot return (`dropped`:
  /// grazing angles, dark and specular materials, projector shadows), for the pose of each row.
  void cast_depth(const PoseAt& pose_at, double t_depth, bool effects, uint64_t seed, cv::Mat& exact,
                  cv::Mat& dropped) const;
  /// What the sensor reports for `exact`: edge dropout, systematic distortion, disparity noise, quantisation and
  /// the range limits, on the depth camera's grid.
  void measure_depth(const cv::Mat& exact, const cv::Mat& dropped, bool effects, uint64_t seed, cv::Mat& depth) const;
  /// Whether the depth is measured by the IR camera and registered to the colour camera afterwards.
  bool registers(bool effects) const;
  /// Outside the part of the colour image the depth camera covers (KinectSetting::border_*_px).
  bool outside_border(int u, int v) const;

  const MeshScene& scene_;
  RayCaster caster_;
  Intrinsics K_;
  KinectSetting s_;
  std::vector<Eigen::Vector2f> rays_;     ///< per pixel: the undistorted normalised image point (x, y, 1)
  std::vector<Eigen::Vector2f> ir_rays_;  ///< the IR camera's (KinectSetting::ir_offset_m > 0): no distortion
};

}  // namespace rgbd::synth
