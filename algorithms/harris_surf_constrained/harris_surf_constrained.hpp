#pragma once
// Method `harris_surf_constrained`: paper 004, "3D indoor reconstruction using Kinect sensor with
// locality constraint" (secs. 4-6).
//   grey image -> Harris corners (eq 5) -> 64-d SURF descriptors at the corners (sec. 4; our SURF) ->
//   mutual best descriptor matches between frames k and k+1 (C and C^-1) -> the local nearest-neighbour
//   constraint over 3 neighbours in both images (eqs 7-8, delta_N) and the depth constraint (eq 9,
//   delta_D) -> RANSAC (or MSAC / MLESAC) on the constrained 3D pairs -> camera pose (Fig. 4) ->
//   pose-graph optimisation of all poses (sec. 6) with loop closures between keyframes that pass the
//   same constraints -> the dense cloud (the runner's `map:`).
// The paper gives no numeric threshold: every value below is ours, with its reason in parameters().
// `matcher: plain` (mutual nearest neighbours only) and `estimator: msac | mlesac` are the paper's
// sec. 7.1 comparison.
#include <optional>
#include <string>
#include <vector>

#include "algorithms/blocks/estimate/noise_weighted_rigid.hpp"
#include "algorithms/blocks/features/harris.hpp"
#include "algorithms/blocks/features/surf.hpp"
#include "algorithms/blocks/mapping/pose_graph.hpp"
#include "algorithms/blocks/matching/constrained_matching.hpp"
#include "algorithms/blocks/robust/ransac.hpp"
#include "harness/method/method_base.hpp"

namespace rgbd {

struct HarrisSurfSetting {
  blocks::HarrisDetector::Setting harris;
  blocks::Surf::Setting surf;
  bool undistort = true;  ///< undistort corner pixels before back-projection
  enum class Matcher { Constrained, Plain };
  Matcher matcher = Matcher::Constrained;  ///< eqs 7-9, or the mutual best descriptor match only
  blocks::ConstrainedMatcher::Setting constraints;
  blocks::RansacRigid::Setting ransac;
  /// The least-squares fit on the inliers (sec. 6): "umeyama" (unweighted) or "noise_weighted" (each
  /// pair weighted by the Kinect's depth-dependent noise; blocks/estimate/noise_weighted_rigid.hpp).
  enum class PoseFit { Umeyama, NoiseWeighted };
  PoseFit pose_fit = PoseFit::NoiseWeighted;
  blocks::NoiseWeightedRigid::Setting noise_fit;
  double information_sigma = 0.01;  ///< m: noise_weighted graph edges count a point of this noise as 1
  int min_inliers = 6;
  bool graph = true;           ///< sec. 6: pose-graph optimisation of all poses
  int keyframe_interval = 10;  ///< frames between keyframes tried for loop closure
  int loop_candidates = 50;    ///< earlier keyframes tried per keyframe (at least 2 keyframes back)
  int loop_min_inliers = 25;   ///< a closure needs this many inliers (tune split, experiments/tuning/)
  blocks::PoseGraphOptimiser::Setting pose_graph;
  HarrisSurfSetting() {
    surf.upright = false;  // the paper relies on SURF's orientation invariance
    // The paper gives no Harris threshold. OpenCV's customary 0.01 of the strongest response left a
    // median of 298 corners on fr1/xyz frames (127 on the synthetic room), fewer than the 500 asked for;
    // 0.001 fills the 500 and lowered fr1/xyz odometry ATE from 4.8 to 3.8 cm, synthetic from 4.9 to 1.4 cm.
    harris.quality = 0.001;
    // The estimator threshold T, chosen on tune-split pairs (experiments/tuning/paper004_threshold.yaml): the
    // largest T up to the 3 cm that defines an outlier in the sec. 7.1 table at which constrained RANSAC keeps
    // at most 1% outliers. On 43 tune pairs T = 1.5 / 2 / 2.5 / 3 cm left 0.34 / 0.36 / 0.63 / 0.94%, so 3 cm,
    // the paper's implied setting. (Before the tuning protocol: 2 cm, chosen on the 80 evaluation pairs of
    // experiments/paper004_outliers.yaml themselves.)
    ransac.inlier_threshold = 0.03;
    ransac.max_iterations = 2000;
    // Sec. 6 fits "the least squares method" to the inliers without saying which. Kinect depth noise grows
    // with z^2 (1.4 cm at 3 m, 0.2 cm at 1 m), so the unweighted Umeyama fit lets the far corners dominate;
    // weighting each pair by its noise is the maximum-likelihood least squares. Measured (experiments/
    // paper004_sequences.yaml, seed 4; fr1/xyz and synthetic ATE, cm), odometry / graph:
    //   umeyama                        3.52 / 2.16   1.99 / 1.63
    //   noise_weighted, 1 px corners   2.85 / 1.74   0.55 / 0.51
    //   noise_weighted, 0.5 px corners 2.48 / 1.55   0.62 / 0.24   (the default)
    // Harris corners are whole pixels (quantisation alone is 1/sqrt(12) = 0.29 px), hence 0.5 px.
    noise_fit.pixel_sigma = 0.5;
    // Loop closures (the paper gives no rule): every earlier keyframe up to 50 back, and 25 inliers, both
    // chosen on the tune split (experiments/tuning/harris_surf_constrained.yaml; its second pass, with T = 3 cm,
    // moved 15 -> 25 inliers: synthetic 0.58 -> 0.53 cm, fr1/xyz frames 0-119 1.40 cm either way). fr1/xyz
    // looks at one desk throughout, so far keyframes overlap; the line process prunes wrong closures.
  }
};

struct HarrisSurfFrame : PreparedFrame {
  std::vector<cv::KeyPoint> keys;
  cv::Mat descriptors;
  std::vector<Eigen::Vector3d> points;  ///< per corner, NaN without depth
  std::vector<float> depth;             ///< per corner, metres, 0 = none
  double focal = 525.0;                 ///< px, for the noise-weighted fit
};

class HarrisSurfConstrained final : public ConfiguredMethod<HarrisSurfConstrained, HarrisSurfSetting, HarrisSurfFrame> {
 public:
  static const ParamTable<Setting>& parameters();  ///< what the method is and every parameter
  using ConfiguredMethod::ConfiguredMethod;

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const override;
  std::optional<GlobalResult> optimise(const SequenceContext& sequence) const override;

 private:
  /// Matching, constraints and robust estimation between two prepared frames (odometry and loop
  /// closures alike); r.ok, transform, counts, correspondences and stage times filled in.
  void match(const Frame& target, const Frame& source, uint64_t seed, PairResult& r) const;
  /// The graph edge's information: from its inlier points, or with `noise_weighted` from the fit.
  blocks::Information edge_information(const PairResult& pair, double focal) const;
};

}  // namespace rgbd
