#pragma once
// Method `sift_projection`: paper 002, "3D Indoor Mapping Using a RGB-D Camera System".
//   2D SIFT on the grey image (sec. 2.2) -> 128-d descriptors matched by Euclidean distance below
//   delta (sec. 2.3, eq 6) -> matches without valid depth dropped (sec. 3.3) -> back-projection
//   (sec. 2.4, eqs 7-9) -> the 3x4 transform by least squares from >= 12 pairs (sec. 2.5 / 3.4,
//   eqs 10-12) -> chained by the runner (sec. 2.6, eqs 13-17).
// Two documented departures:
//   - Back-projection uses the dataset's calibrated pinhole model (fx, fy, cx, cy; backproject.hpp), not
//     eqs 7-9's single scale a = 1/f with the principal point at the image centre and flipped X and Y
//     axes: the axis flip is a change of frame that a pose absorbs, and one scale with a centred
//     principal point would, on fr1 (cx = 318.6, cy = 255.3 for a 640x480 image; fx != fy), skew every
//     3D point by several pixels' worth, an error the paper's camera did not need to show.
//   - The pose of a pair is rigid: the affine fit's linear part becomes its nearest rotation and the
//     translation is refitted for it (sift_projection.cpp, estimate()); the paper chains the affine matrices.
#include <vector>

#include "algorithms/blocks/estimate/rigid_transform.hpp"
#include "algorithms/blocks/features/sift_features.hpp"
#include "algorithms/blocks/matching/descriptor_matching.hpp"
#include "algorithms/blocks/robust/ransac.hpp"
#include "harness/method/method_base.hpp"

namespace rgbd {

struct SiftProjectionSetting {
  blocks::SiftDetector::Setting sift;
  double delta = 100.0;  ///< descriptor distance threshold (eq 6); chosen on the tune split (parameters())
  bool mutual = false;   ///< not in the paper: require mutual nearest neighbours
  enum class Estimator { Affine, Rigid };
  Estimator estimator = Estimator::Affine;  ///< "affine": the paper's 12-unknown least squares; "rigid": Umeyama
  int min_pairs = 12;                       ///< sec. 3.4: "at least 12 pairs"
  bool undistort = false;                   ///< undistort keypoints before back-projection (paper: no)
  double inlier_threshold_m = 0.05;         ///< only for reporting inliers / fitness; the estimate uses all pairs
  bool ransac = false;                      ///< not in the paper: keep only RANSAC inliers before the estimate
  blocks::RansacRigid::Setting ransac_setting;
  SiftProjectionSetting() {
    // The inlier test grows with the depth noise at 3 sigma: chosen a priori, not by measuring.
    ransac_setting.noise_sigmas = 3;
  }
};

struct SiftProjectionFrame : PreparedFrame {
  blocks::Features2D features;
  std::vector<Eigen::Vector3d> points;  ///< per keypoint, camera frame; NaN without valid depth
};

class SiftProjection final : public ConfiguredMethod<SiftProjection, SiftProjectionSetting, SiftProjectionFrame> {
 public:
  static const ParamTable<Setting>& parameters();  ///< what the method is and every parameter
  using ConfiguredMethod::ConfiguredMethod;

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const override;

 private:
  /// The transform from 3D pairs with the configured estimator (paper eq 12 or Umeyama); false and
  /// r.failure set when there are too few pairs or they are degenerate.
  bool estimate(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst, PairResult& r) const;
};

}  // namespace rgbd
