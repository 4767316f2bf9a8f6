#pragma once
// Method `sift_fpfh_icp`: paper 000, "Parallel Implementation of 3D Modelling of Indoor Environment Using
// Microsoft Kinect Sensor". Per frame (sec. III-V, the paper's parallel modules 1-4): cloud from RGB-D ->
// voxel-grid filtering -> surface normals -> 3D SIFT keypoints on intensity -> FPFH at the keypoints over
// the filtered cloud. Per pair (modules 5-6): correspondences (FPFH, or keypoint xyz as in Fig. 4) ->
// RANSAC inliers -> initial guess -> point-to-point ICP (kd-tree) -> local transform; the runner chains
// local to global (module 7's transforms). The paper gives no numeric parameters except the 10 cm fusion
// rule and every 5th frame: the values below are Kinect-scale choices, recorded in parameters(), tuned on
// fr1/xyz's tune split (every 5th frame; experiments/tuning/sift_fpfh_icp.yaml) so that 40 frames run serially in <= 10
// s here (a target of 100x the paper's 1009 s) at ATE < 5 cm; the trade-off is measured in
// results/tuning/sift_fpfh_icp.
#include <vector>

#include "algorithms/blocks/features/sift3d.hpp"
#include "algorithms/blocks/points/pcl_cloud.hpp"
#include "algorithms/blocks/refine/icp_point_to_point.hpp"
#include "algorithms/blocks/robust/ransac.hpp"
#include "harness/method/method_base.hpp"

namespace rgbd {

/// The pipeline's parameters (parameters() names each and says where its default comes from).
struct SiftFpfhIcpSetting {
  int pixel_stride = 4;          ///< cloud from every 4th pixel (the paper: all ~300k points; this: ~19k)
  double max_depth = 4.0;        ///< Kinect depth beyond ~4 m is too noisy for normals
  double voxel_leaf = 0.02;      ///< module 1, cloud filtering (m); see parameters(): the tune split, with a caveat
  double normal_radius = 0.05;   ///< module 2 (m)
  blocks::Sift3D::Setting sift;  ///< module 3
  /// sec. VII's comparison: the surface SIFT points of sec. IV-C (the method), or "normal" keypoints, the 2D
  /// SIFT keypoints of the colour image (sec. IV-B) back-projected through the depth image.
  enum class Keypoints { Sift3d, ImageSift };
  Keypoints keypoints = Keypoints::Sift3d;
  double fpfh_radius = 0.10;                     ///< module 4 (m); larger than the normal radius (Rusu 2009)
  enum class Correspondences { Fpfh, SiftXyz };  ///< Fig. 4's two variants
  Correspondences correspondences = Correspondences::Fpfh;
  bool mutual = false;  ///< FPFH matches kept only if mutual nearest neighbours (RANSAC copes better with more)
  double xyz_max_distance = 0.1;                 ///< sift_xyz: keypoints farther apart are not paired (m)
  blocks::RansacRigid::Setting ransac;           ///< module 5: inliers and initial guess
  enum class InitialGuess { Ransac, Identity };  ///< sec. VII: ICP from RANSAC's guess (the method) or from identity
  InitialGuess initial_guess = InitialGuess::Ransac;
  blocks::IcpPointToPoint::Setting icp;  ///< module 6
  double icp_source_voxel = 0.04;        ///< thin the ICP source to this voxel (m); <= voxel_leaf = the filtered cloud
  int min_inliers = 6;
  SiftFpfhIcpSetting() {
    sift.octaves = 3;  // 0.03-0.24 m: keypoint scales from one voxel to a hand's width
    sift.scales_per_octave = 4;
    sift.min_scale = 0.03;
    icp.max_iterations = 20;         // from RANSAC's guess ICP converges in a few; 20 bounds the bad cases
    ransac.inlier_threshold = 0.05;  // keypoints sit on a 3 cm voxel grid: 3 cm lost true matches
    // icp_source_voxel: a sparser ICP source buys speed at little accuracy; the trade-off measured on the
    // tune split is in results/tuning/sift_fpfh_icp.
  }
};

/// What the per-frame step (modules 1-4) keeps of a frame.
struct SiftFpfhIcpFrame : PreparedFrame {
  double normal_spread = 0;  ///< middle eigenvalue of the normals' scatter: ~0 when the view is one plane
  blocks::ColorCloud::Ptr keypoint_cloud;
  blocks::FpfhCloud::Ptr descriptors;
  std::unique_ptr<blocks::IcpCloud> surface;  ///< filtered cloud with its kd-tree, the ICP target
  std::unique_ptr<blocks::IcpCloud> moving;   ///< the same thinned to icp_source_voxel, the ICP source
};

class SiftFpfhIcp final : public ConfiguredMethod<SiftFpfhIcp, SiftFpfhIcpSetting, SiftFpfhIcpFrame> {
 public:
  static const ParamTable<Setting>& parameters();  ///< what the method is and every parameter
  using ConfiguredMethod::ConfiguredMethod;

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const override;
};

}  // namespace rgbd
