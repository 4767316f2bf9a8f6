#pragma once
// Method `surf_ndt`: paper 003, "CPSC601.58 Project: 3D Reconstruction" (sec. 3.2).
//   2D SURF keypoints (Bay et al. 2008; our own block, Debian's OpenCV has none) -> 3D positions from
//   the depth image (the organised cloud) -> FLANN matching -> RANSAC homography to discard bad matches
//   (kept although it is a 2D model, as in the paper) -> least-squares 3D rigid transform from the
//   surviving pairs -> NDT refinement (Magnusson 2009) from that guess -> pose; the runner chains.
// The paper gives no numeric parameter: every value below is ours, recorded in parameters().
// `initial_guess: identity` runs NDT without the feature guess (the paper's Fig. 7 failure case).
// Two variants test sec. 3.2's asides and change nothing by default: `features: sift` puts OpenCV's 2D SIFT
// where SURF was ("more effective to use SURF features over SIFT"), and `refine: icp` puts point-to-point
// ICP where NDT was ("found to require a strong initial alignment estimate").
// Known weakness (scripts/motion_scale.py): on the test half of fr1/xyz (frames
// 120-239) NDT shrinks the motion it refines. Over 1 s windows the estimate holds 0.935 of the true
// translation and 0.932 of the true rotation; the feature guess alone (ndt_iterations = 0) holds 1.009 and
// 1.028. The guess rules out the depth scale, the intrinsics, the homography filter and the trimmed
// least squares (they feed it too), which leaves NDT's cells: a pull towards no motion that chains into
// drift while the per-frame error stays small. On the tune half the pull is 1.001 / 0.976, too small to
// choose a setting by, so the default is unchanged and the finding is reported, not tuned away.
#include <string>
#include <vector>

#include "algorithms/blocks/features/surf.hpp"
#include "algorithms/blocks/matching/flann_matching.hpp"
#include "algorithms/blocks/refine/icp_point_to_point.hpp"
#include "algorithms/blocks/refine/ndt.hpp"
#include "algorithms/blocks/robust/homography_filter.hpp"
#include "algorithms/blocks/robust/ransac.hpp"
#include "harness/method/method_base.hpp"

namespace rgbd {

struct SurfNdtSetting {
  enum class Features { Surf, Sift };
  Features features = Features::Surf;  ///< sec. 3.2: SURF, chosen over SIFT by the authors' trials
  blocks::Surf::Setting surf;
  blocks::SiftDetector::Setting sift;  ///< features = sift: OpenCV's defaults (Lowe 2004)
  blocks::FlannRatioMatcher::Setting matching;
  enum class MatchFilter { Homography, Rigid3d, None };
  MatchFilter match_filter = MatchFilter::Homography;  ///< the paper's, its sec. 5 suggestion, or none
  blocks::HomographyFilter::Setting homography;
  blocks::RansacRigid::Setting ransac3d;  ///< only for match_filter = rigid3d
  int min_pairs = 6;                      ///< 3D pairs needed for the least-squares guess
  double trim_m = 0.05;                   ///< not in the paper: refit without pairs farther than this; 0 = off
  int trim_rounds = 3;
  enum class InitialGuess { Features, Identity };
  InitialGuess initial_guess = InitialGuess::Features;  ///< Fig. 6, or Fig. 7's NDT alone
  int pixel_stride = 2;                                 ///< NDT clouds from every 2nd pixel
  bool undistort = false;      ///< undistort keypoints and cloud pixels with the camera's distortion
  double max_depth = 4.0;      ///< m; Kinect depth beyond is too noisy
  double source_voxel = 0.05;  ///< m; the moving cloud, thinned for speed
  double target_voxel = 0.02;  ///< m; the fixed cloud, dense enough for >= 6 points per NDT cell
  enum class Refine { Ndt, Icp };
  Refine refine = Refine::Ndt;  ///< sec. 3.2: NDT, chosen over ICP, which needs a strong initial estimate
  blocks::NdtRefine::Setting ndt;
  blocks::IcpPointToPoint::Setting icp;  ///< refine = icp: PCL's point-to-point ICP on the same two clouds
  SurfNdtSetting() {
    // Chosen on the tune split (experiments/tuning/surf_ndt.yaml, fr1/xyz frames 0-119 every 5th frame and a
    // synthetic tune sequence; results/tuning/surf_ndt): 15 cm cells, short line-search steps and a tight
    // convergence test. PCL's defaults-like 10 cm / 0.1 m / 1e-4 stop after one iteration.
    ndt.resolution = 0.15;
    ndt.step_size = 0.02;
    ndt.transformation_epsilon = 1e-6;
  }
  double inlier_threshold_m = 0.05;  ///< reporting: 3D pairs within this after NDT count as inliers
};

struct SurfNdtFrame : PreparedFrame {
  blocks::Features2D features;
  std::vector<Eigen::Vector3d> points;                       ///< per keypoint, from the depth image; NaN without depth
  std::vector<Eigen::Vector3f> ndt_source;                   ///< this frame as NDT's moving cloud (source_voxel)
  std::vector<Eigen::Vector3f> ndt_target;                   ///< this frame as NDT's fixed cloud (target_voxel)
  std::unique_ptr<blocks::IcpCloud> icp_source, icp_target;  ///< refine = icp: the same clouds with kd-trees
};

class SurfNdt final : public ConfiguredMethod<SurfNdt, SurfNdtSetting, SurfNdtFrame> {
 public:
  static const ParamTable<Setting>& parameters();  ///< what the method is and every parameter
  using ConfiguredMethod::ConfiguredMethod;

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const override;

 private:
  /// FLANN matches -> filter -> 3D pairs -> least squares; false with r.failure set when it cannot.
  bool feature_guess(const Frame& target, const Frame& source, const PairContext& ctx, PairResult& r,
                     std::vector<Eigen::Vector3d>& src, std::vector<Eigen::Vector3d>& dst) const;
  /// The feature pairs within inlier_threshold_m of the final pose: r.inliers, and r.fitness as their RMSE
  /// (refine_rmse, the refinement's own, when there are none).
  void count_inliers(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                     double refine_rmse, PairResult& r) const;
  /// refine = icp: point-to-point ICP from the guess on the NDT clouds.
  PairResult& refine_by_icp(const Frame& source, const Frame& target, const Pose& guess,
                            const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                            PairResult& r) const;
};

}  // namespace rgbd
