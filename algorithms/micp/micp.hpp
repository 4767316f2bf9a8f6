#pragma once
// Method `micp`: paper 001, "An MICP Algorithm for 3D Map Reconstruction Based on 3D Cloud Information
// of Landmarks" (Ngo, Nguyen, Vo). A robot-mounted Kinect builds a map frame by frame:
//   per frame (parallel over frames): the filter chain of sec. II.B (pass-through at 6 m, 5 cm voxel
//     grid, statistical outlier removal with 50 neighbours and 1 standard deviation, MLS smoothing; a
//     second pass when more than 50 000 points remain, sec. III.B); SURF landmark recognition in the
//     colour image (sec. III.C) and each recognised landmark's distance from the depth image;
//   per pair (parallel over pairs): the SVD rotation (eqs 6-8) of the consecutive frames' matched SURF
//     points (RANSAC against bad matches) gives the motion and the heading change theta (eq 9);
//     point-to-point ICP of the filtered clouds only where the features give no motion (micp.cpp says
//     why: ICP of the 5 cm clouds underestimates the turn);
//   global step (sequential, frame to map): position (x, y) by trilateration from >= 3 landmarks (eqs
//     3-5), heading accumulated (eq 10), T_K^G = T_R^G T_K^R (eqs 1, 2, 11); ICP of the cloud against
//     the map from that prediction, accepted if PCL's fitness score < 0.01, else a second pass from the
//     other prediction; after 3 consecutive rejections the next cloud is inserted anyway; the map is
//     re-sampled with a 2 cm voxel grid after each insertion (sec. II.C, Fig. 2).
// Because the frame-to-map step needs every earlier frame, it runs in optimise(): the runner's "ATE
// before" is the chained pair motions alone, "after" is MICP. With fewer than 3 landmarks recognised the
// position falls back to the previous pose plus the pair's motion (frames_fallback in the counts); with no
// landmark library (TUM data), or one that no frame of the sequence recognises 3 landmarks of, every frame
// falls back, the "landmark-free" mode, and the prediction is the full 6-DoF previous pose times the pair's
// motion, since a hand-held camera does not move in a plane.
#include <map>
#include <memory>
#include <string>

#include "algorithms/blocks/features/landmark_recognition.hpp"
#include "algorithms/blocks/refine/icp_point_to_point.hpp"
#include "algorithms/blocks/robust/ransac.hpp"
#include "harness/method/landmark_localiser.hpp"
#include "harness/method/method_base.hpp"

namespace rgbd {

struct MicpSetting {
  double pass_through_m = 6.0;  ///< sec. II.B
  double voxel = 0.05;          ///< sec. II.B
  int sor_neighbours = 50;      ///< sec. II.B
  double sor_std = 1.0;         ///< sec. II.B
  bool mls = true;              ///< sec. II.B, "surface reconstruction"
  double mls_radius = 0.15;     ///< not in the paper: 3 voxels, enough neighbours for a quadratic fit
  int mls_order = 2;
  size_t second_pass_above = 50000;  ///< sec. III.B
  std::string landmarks = "auto";    ///< auto: the dataset's landmarks.txt if present; off; or a path
  double camera_height = 0.5;        ///< sec. III.A: the Kinect 50 cm above the floor (z of T_K^R)
  blocks::Surf::Setting surf;
  blocks::LandmarkRecogniser::Setting recognition;
  blocks::RansacRigid::Setting ransac;  ///< on the pairs' matched SURF points
  blocks::IcpPointToPoint::Setting icp;
  bool normalise_contrast = true;   ///< min-max stretch of the grey image before SURF
  bool pair_icp = false;            ///< ICP-refine the pairs' feature motion (ICP still runs where features fail)
  double fitness_threshold = 0.01;  ///< sec. II.C.3, PCL fitness score (m^2)
  bool fitness_gate = true;         ///< off: every cloud inserted with its ICP pose (the gate's ablation)
  int force_after = 3;              ///< sec. II.C.3: consecutive rejections before a cloud is inserted anyway
  double map_voxel = 0.02;          ///< sec. II.C.3
  MicpSetting() {
    icp.max_correspondence_distance = 0.10;  // two 5 cm voxels
    icp.max_iterations = 30;
  }
};

struct MicpFrame : PreparedFrame {
  std::vector<Eigen::Vector3f> points;      ///< the filtered cloud, camera frame
  std::shared_ptr<blocks::IcpCloud> cloud;  ///< with its kd-tree
  std::vector<LandmarkRange> landmarks;
  bool library = false;                      ///< a landmark library was available
  blocks::Features2D surf;                   ///< the frame's SURF features (landmarks and pair matching)
  std::vector<Eigen::Vector3d> surf_points;  ///< their 3D positions, NaN without depth
};

class Micp final : public ConfiguredMethod<Micp, MicpSetting, MicpFrame>, public LandmarkLocaliser {
 public:
  static const ParamTable<Setting>& parameters();  ///< what the method is and every parameter
  using ConfiguredMethod::ConfiguredMethod;

  /// Loads the sequence's landmark library (`landmarks`: auto = the dataset's landmarks.txt if it ships
  /// one; off; or a path), cached per file across sequences.
  void begin_sequence(const SequenceInfo& sequence) override;

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const override;
  std::optional<GlobalResult> optimise(const SequenceContext& sequence) const override;

  /// The frame's SURF features (landmark recognition and the pairs' matched points).
  blocks::Features2D surf_features(const RgbdFrame& frame) const;
  /// SURF recognition and depth ranging of a frame's landmarks (sec. III.C); empty without a library. The
  /// distance is sqrt(X^2 + Z^2), the floor-plane distance eqs 3-5 take (the camera is level).
  std::vector<LandmarkRange> range_landmarks(const RgbdFrame& frame, const Intrinsics& K,
                                             const blocks::Features2D& features, StageTimes& times) const;
  /// LandmarkLocaliser: the same from the frame alone (its SURF features computed here).
  std::vector<LandmarkRange> range_landmarks(const RgbdFrame& frame, const Intrinsics& K,
                                             StageTimes& times) const override;

  /// Eqs 3-5: the floor position from >= 3 ranged landmarks (nullopt with fewer, or no unique fix).
  std::optional<Eigen::Vector2d> locate(const std::vector<LandmarkRange>& landmarks) const override;

  /// Eq 1: Kinect (x right, y down, z forward) to robot (x forward, y left, z up), raised by camera_height.
  Pose kinect_to_robot() const;

 private:
  std::shared_ptr<const blocks::LandmarkLibrary> library_;  ///< this sequence's; null in landmark-free mode
  std::map<std::string, std::shared_ptr<const blocks::LandmarkLibrary>> libraries_;  ///< loaded, by path
};

}  // namespace rgbd
