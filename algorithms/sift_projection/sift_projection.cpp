#include "algorithms/sift_projection/sift_projection.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/matching/matched_points.hpp"
#include "harness/core/backproject.hpp"
#include "harness/core/error.hpp"

namespace rgbd {
namespace {}  // namespace

const ParamTable<SiftProjection::Setting>& SiftProjection::parameters() {
  using E = Setting::Estimator;
  static const auto table =
      ParamTable<Setting>({"sift_projection",
                           "2D SIFT matches back-projected to 3D, least-squares transform (no RANSAC)",
                           "paper 002 (3D Indoor Mapping Using a RGB-D Camera System), sec. 2-3"})
          .add("delta", RGBD_FIELD(delta),
               "max Euclidean distance between matched 128-d SIFT descriptors (paper eq 6 gives no value; OpenCV's "
               "SIFT descriptors have norm 512). The paper's estimator has no outlier rejection, so the threshold is "
               "its only defence. 100 is what experiments/tuning/sift_projection.yaml chooses on the tune split over "
               "both configurations one default serves, the paper's affine fit and rigid + RANSAC (30-200 swept; the "
               "affine fit alone would take 40, at which rigid + RANSAC loses a third of its pairs)",
               tuned::kTuneSplit, Range::above(0))
          .choice("estimator", RGBD_FIELD(estimator), {{"affine", E::Affine}, {"rigid", E::Rigid}},
                  "affine: all 12 entries of the 3x4 matrix by least squares (paper eq 12, the default); rigid: "
                  "Umeyama/Kabsch",
                  tuned::kPaper)
          .add("min_pairs", RGBD_FIELD(min_pairs), "minimum 3D pairs for the estimate (paper sec. 3.4: at least 12)",
               tuned::kPaper, Range::at_least(3))
          .add("mutual", RGBD_FIELD(mutual), "require mutual nearest neighbours (not in the paper)", tuned::kDesign)
          .add("undistort", RGBD_FIELD(undistort),
               "undistort keypoints with the camera's distortion before back-projection (the paper does not)",
               tuned::kPaper)
          .add("max_features", RGBD_FIELD(sift.max_features),
               "keep the strongest N SIFT keypoints per frame; 0 = all (OpenCV default)", tuned::kLibrary,
               Range::at_least(0))
          .add("contrast_threshold", RGBD_FIELD(sift.contrast_threshold),
               "SIFT contrast threshold (OpenCV default, Lowe 2004 sec. 4)", tuned::kLibrary, Range::above(0))
          .add("ransac", RGBD_FIELD(ransac),
               "not in the paper: reject outlier matches with RANSAC (rigid, 3-point samples) before the estimate",
               tuned::kPaper)
          .add("ransac_threshold_m", RGBD_FIELD(ransac_setting.inlier_threshold), "RANSAC inlier distance",
               tuned::kDesign, Range::above(0))
          .add("ransac_noise_sigmas", RGBD_FIELD(ransac_setting.noise_sigmas),
               "k: a pair is a RANSAC inlier within max(T, k x its two points' Kinect depth noise); 0: T only "
               "(blocks/robust/ransac.hpp)",
               tuned::kTuneSplit, Range::at_least(0))
          .add("ransac_iterations", RGBD_FIELD(ransac_setting.max_iterations),
               "RANSAC iteration cap (adaptive below it)", tuned::kDesign, Range::at_least(1))
          .add("inlier_threshold_m", RGBD_FIELD(inlier_threshold_m),
               "residual below which a pair counts as an inlier in the results (reporting only)", tuned::kDesign,
               Range::above(0));
  return table;
}

std::unique_ptr<PreparedFrame> SiftProjection::prepare(const RgbdFrame& frame, const Intrinsics& K,
                                                       StageTimes& times) const {
  auto out = std::make_unique<SiftProjectionFrame>();
  {
    ScopedStage stage(times, "sift");
    cv::Mat grey;
    cv::cvtColor(frame.bgr, grey, cv::COLOR_BGR2GRAY);
    out->features = blocks::SiftDetector{setting_.sift}.detect_and_describe(grey);
  }
  {
    ScopedStage stage(times, "backproject");
    out->points = backproject_keypoints(K, frame.depth, out->features.keypoints, setting_.undistort);
  }
  out->keypoints = out->features.keypoints.size();
  return out;
}

PairResult SiftProjection::register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const {
  PairResult r;

  // Sec. 3.3: each keypoint of the second image (source) is matched to the first image (target).
  std::vector<cv::DMatch> matches;
  {
    ScopedStage stage(r.times, "match");
    blocks::ThresholdMatcher matcher{{setting_.delta, setting_.mutual, cv::NORM_L2}};
    matches = matcher.match(source.features.descriptors, target.features.descriptors);
  }
  std::vector<Eigen::Vector3d> src, dst;
  {
    ScopedStage stage(r.times, "depth_check");
    blocks::matched_points(matches, source.points, target.points, src, dst);  // sec. 3.3: no depth, no 3D pair
  }
  r.counts = {{"keypoints_source", double(source.keypoints)},
              {"keypoints_target", double(target.keypoints)},
              {"matches_descriptor", double(matches.size())},
              {"matches_with_depth", double(src.size())}};
  r.matches = int(src.size());
  if (matches.empty()) {
    r.failure = "no descriptor matches below delta";
    return r;
  }

  // Optional (not in the paper): the estimate sees only RANSAC's inliers.
  std::vector<Eigen::Vector3d> fit_src, fit_dst;
  if (setting_.ransac) {
    ScopedStage stage(r.times, "ransac");
    const auto rs = blocks::RansacRigid{setting_.ransac_setting}.estimate(src, dst, ctx.seed);
    for (int i : rs.inliers) fit_src.push_back(src[i]), fit_dst.push_back(dst[i]);
    r.counts.emplace_back("ransac_iterations", rs.iterations);
    r.counts.emplace_back("ransac_inliers", double(fit_src.size()));
  } else {
    fit_src = src;
    fit_dst = dst;
  }
  {
    ScopedStage stage(r.times, "estimate");
    if (!estimate(fit_src, fit_dst, r)) return r;
  }
  // Inliers and fitness over every match with depth, whatever the estimate was fitted to.
  double sq = 0;
  for (double e : blocks::residuals(r.T_target_source.matrix().topRows<3>(), src, dst))
    if (e < setting_.inlier_threshold_m) ++r.inliers, sq += e * e;
  r.fitness = r.inliers ? std::sqrt(sq / r.inliers) : std::numeric_limits<double>::quiet_NaN();
  r.ok = true;
  return r;
}

bool SiftProjection::estimate(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                              PairResult& r) const {
  r.counts.emplace_back("thinness", blocks::thinness(src));
  if (int(src.size()) < setting_.min_pairs) {
    r.failure = "only " + std::to_string(src.size()) + (setting_.ransac ? " RANSAC inliers" : " matches with depth") +
                ", need " + std::to_string(setting_.min_pairs);
    return false;
  }
  std::string why;
  if (setting_.estimator == Setting::Estimator::Rigid) {
    const auto T = blocks::estimate_rigid(src, dst, &why);
    if (T) r.T_target_source = *T;
    r.failure = why;
    return bool(T);
  }
  const auto M = blocks::estimate_affine(src, dst, size_t(setting_.min_pairs), &why);
  if (!M) {
    r.failure = why;
    return false;
  }
  // The paper chains the full affine matrices (eqs 13-17). Here a pose must be rigid, and the runner
  // chains poses, so each pair's linear part is replaced by its nearest rotation and the translation is
  // refitted for that rotation (rigid_from_affine). Keeping the affine fit's own translation carried
  // (A - R) mean(src) into the pose: with a non-rigidity of ~0.006 and points 3-4 m away, about 2 cm per
  // pair. The non-rigid remainder |A - R| is reported as a diagnostic.
  r.T_target_source = blocks::rigid_from_affine(*M, src, dst);
  r.counts.emplace_back("affine_nonrigidity", (M->leftCols<3>() - r.T_target_source.linear()).norm());
  return true;
}

}  // namespace rgbd
