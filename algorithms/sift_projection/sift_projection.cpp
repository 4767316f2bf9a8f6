#include "algorithms/sift_projection/sift_projection.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/matching/matched_points.hpp"
#include "harness/core/backproject.hpp"
#include "harness/core/error.hpp"

namespace rgbd {
namespace {

struct SiftFrame : PreparedFrame {
  blocks::Features2D features;
  std::vector<Eigen::Vector3d> points;  ///< per keypoint, camera frame; NaN without valid depth
};

}  // namespace

std::vector<ParamSpec> SiftProjection::param_specs() {
  using T = ParamSpec::Type;
  const Setting d;  // the defaults live in Setting only
  return {
      {"delta", T::Double, default_string(d.delta),
       "max Euclidean distance between matched 128-d SIFT descriptors (paper eq 6 gives no value). OpenCV's SIFT "
       "descriptors have norm 512; checked against ground truth on fr1/xyz frames 10-11, 92% of nearest-neighbour "
       "matches below 100 are correct vs 79% below 200 (synthetic: 99%), and the paper's estimator has no outlier "
       "rejection, so 100"},
      {"estimator", T::String, d.estimator,
       "affine: all 12 entries of the 3x4 matrix by least squares (paper eq 12, the default); rigid: Umeyama/Kabsch",
       {"affine", "rigid"}},
      {"min_pairs", T::Int, default_string(d.min_pairs), "minimum 3D pairs for the estimate (paper sec. 3.4: at least 12)"},
      {"mutual", T::Bool, d.mutual ? "true" : "false", "require mutual nearest neighbours (not in the paper)"},
      {"undistort", T::Bool, d.undistort ? "true" : "false", "undistort keypoints with the camera's distortion before back-projection "
                                      "(the paper does not)"},
      {"max_features", T::Int, default_string(d.sift.max_features), "keep the strongest N SIFT keypoints per frame; 0 = all (OpenCV default)"},
      {"contrast_threshold", T::Double, default_string(d.sift.contrast_threshold), "SIFT contrast threshold (OpenCV default, Lowe 2004 sec. 4)"},
      {"ransac", T::Bool, d.ransac ? "true" : "false",
       "not in the paper: reject outlier matches with RANSAC (rigid, 3-point samples) before the estimate"},
      {"ransac_threshold_m", T::Double, default_string(d.ransac_setting.inlier_threshold), "RANSAC inlier distance"},
      {"ransac_iterations", T::Int, default_string(d.ransac_setting.max_iterations), "RANSAC iteration cap (adaptive below it)"},
      {"inlier_threshold_m", T::Double, default_string(d.inlier_threshold_m),
       "residual below which a pair counts as an inlier in the results (reporting only)"},
  };
}

SiftProjection::SiftProjection(const Params& p) {
  setting_.delta = p.get_double("delta");
  setting_.estimator = p.get_string("estimator");
  setting_.min_pairs = p.get_int("min_pairs");
  setting_.mutual = p.get_bool("mutual");
  setting_.undistort = p.get_bool("undistort");
  setting_.sift.max_features = p.get_int("max_features");
  setting_.sift.contrast_threshold = p.get_double("contrast_threshold");
  setting_.inlier_threshold_m = p.get_double("inlier_threshold_m");
  setting_.ransac = p.get_bool("ransac");
  setting_.ransac_setting.inlier_threshold = p.get_double("ransac_threshold_m");
  setting_.ransac_setting.max_iterations = p.get_int("ransac_iterations");
}

std::unique_ptr<PreparedFrame> SiftProjection::prepare(const RgbdFrame& frame, const Intrinsics& K,
                                                       StageTimes& times) const {
  auto out = std::make_unique<SiftFrame>();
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

PairResult SiftProjection::register_pair(const PreparedFrame& target_base, const PreparedFrame& source_base,
                                         const PairContext& ctx) const {
  const auto& target = static_cast<const SiftFrame&>(target_base);
  const auto& source = static_cast<const SiftFrame&>(source_base);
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
  if (setting_.estimator == "rigid") {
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
  // The paper chains the full affine matrices; a pose must be rigid, so the linear part is replaced by
  // its nearest rotation (polar decomposition). The non-rigid remainder is reported as a diagnostic.
  const Eigen::Matrix3d R = nearest_rotation(M->leftCols<3>());
  r.counts.emplace_back("affine_nonrigidity", (M->leftCols<3>() - R).norm());
  r.T_target_source.linear() = R;
  r.T_target_source.translation() = M->col(3);
  return true;
}

}  // namespace rgbd
