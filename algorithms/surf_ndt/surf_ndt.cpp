#include "algorithms/surf_ndt/surf_ndt.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/estimate/rigid_transform.hpp"
#include "algorithms/blocks/filters/voxel_grid.hpp"
#include "algorithms/blocks/matching/matched_points.hpp"
#include "algorithms/blocks/points/pcl_cloud.hpp"
#include "harness/core/backproject.hpp"
#include "harness/core/error.hpp"

namespace rgbd {
namespace {

struct SurfFrame : PreparedFrame {
  blocks::Features2D features;
  std::vector<Eigen::Vector3d> points;     ///< per keypoint, from the depth image; NaN without depth
  std::vector<Eigen::Vector3f> ndt_source; ///< this frame as NDT's moving cloud (source_voxel)
  std::vector<Eigen::Vector3f> ndt_target; ///< this frame as NDT's fixed cloud (target_voxel)
};

}  // namespace

std::vector<ParamSpec> SurfNdt::param_specs() {
  using T = ParamSpec::Type;
  const Setting d;
  return {
      {"hessian_threshold", T::Double, default_string(d.surf.hessian_threshold),
       "SURF det(H) threshold on 0-255 grey (OpenCV's scale); the paper gives none"},
      {"upright", T::Bool, default_flag(d.surf.upright), "U-SURF: no orientation (handheld Kinect frames rotate little)"},
      {"ratio", T::Double, default_string(d.matching.ratio),
       "Lowe's ratio test on FLANN's two nearest neighbours (the paper does not say how FLANN matches were kept); 1 = off"},
      {"same_laplacian", T::Bool, default_flag(d.matching.same_laplacian), "match only keypoints with the same Laplacian sign (SURF sec. 4.3)"},
      {"match_filter", T::String, d.match_filter,
       "homography: RANSAC homography inliers (the paper's filter); rigid3d: RANSAC on a rigid 3D model (the paper's "
       "sec. 5 suggestion); none", {"homography", "rigid3d", "none"}},
      {"homography_threshold_px", T::Double, default_string(d.homography.reprojection_threshold_px),
       "RANSAC homography reprojection threshold (OpenCV's default)"},
      {"ransac3d_threshold_m", T::Double, default_string(d.ransac3d.inlier_threshold), "rigid3d: RANSAC inlier distance (m)"},
      {"min_pairs", T::Int, default_string(d.min_pairs), "3D pairs needed for the least-squares guess"},
      {"trim_m", T::Double, default_string(d.trim_m),
       "not in the paper: refit the least-squares guess without pairs farther than this from it (m); 0 = plain least squares"},
      {"trim_rounds", T::Int, default_string(d.trim_rounds), "rounds of that trimming"},
      {"initial_guess", T::String, d.initial_guess,
       "features: NDT starts from the least-squares guess (paper Fig. 6); identity: NDT alone (Fig. 7)", {"features", "identity"}},
      {"pixel_stride", T::Int, default_string(d.pixel_stride), "NDT clouds from every n-th pixel"},
      {"max_depth", T::Double, default_string(d.max_depth), "drop depth beyond this (m)"},
      {"source_voxel", T::Double, default_string(d.source_voxel), "voxel leaf of NDT's moving cloud (m)"},
      {"target_voxel", T::Double, default_string(d.target_voxel), "voxel leaf of NDT's fixed cloud (m)"},
      {"ndt_resolution", T::Double, default_string(d.ndt.resolution), "NDT cell side (m); Magnusson 2009 ch. 6"},
      {"ndt_step_size", T::Double, default_string(d.ndt.step_size), "NDT More-Thuente maximum step (m)"},
      {"ndt_epsilon", T::Double, default_string(d.ndt.transformation_epsilon), "NDT convergence: transform change below this"},
      {"ndt_iterations", T::Int, default_string(d.ndt.max_iterations), "NDT iteration cap (PCL's default 35); 0 skips NDT (the feature guess alone)"},
      {"inlier_threshold_m", T::Double, default_string(d.inlier_threshold_m),
       "3D pairs within this of the final transform count as inliers (reporting only)"},
  };
}

SurfNdt::SurfNdt(const Params& p) {
  setting_.surf.hessian_threshold = p.get_double("hessian_threshold");
  setting_.surf.upright = p.get_bool("upright");
  setting_.matching.ratio = p.get_double("ratio");
  setting_.matching.same_laplacian = p.get_bool("same_laplacian");
  setting_.match_filter = p.get_string("match_filter");
  setting_.homography.reprojection_threshold_px = p.get_double("homography_threshold_px");
  setting_.ransac3d.inlier_threshold = p.get_double("ransac3d_threshold_m");
  setting_.min_pairs = p.get_int("min_pairs");
  setting_.trim_m = p.get_double("trim_m");
  setting_.trim_rounds = p.get_int("trim_rounds");
  setting_.initial_guess = p.get_string("initial_guess");
  setting_.pixel_stride = p.get_int("pixel_stride");
  setting_.max_depth = p.get_double("max_depth");
  setting_.source_voxel = p.get_double("source_voxel");
  setting_.target_voxel = p.get_double("target_voxel");
  setting_.ndt.resolution = p.get_double("ndt_resolution");
  setting_.ndt.step_size = p.get_double("ndt_step_size");
  setting_.ndt.transformation_epsilon = p.get_double("ndt_epsilon");
  setting_.ndt.max_iterations = p.get_int("ndt_iterations");
  setting_.inlier_threshold_m = p.get_double("inlier_threshold_m");
  if (setting_.min_pairs < 3) throw ConfigError("method 'surf_ndt': min_pairs must be >= 3 (a rigid transform)");
  if (setting_.pixel_stride < 1 || setting_.source_voxel <= 0 || setting_.target_voxel <= 0 || setting_.ndt.resolution <= 0)
    throw ConfigError("method 'surf_ndt': need pixel_stride >= 1 and positive voxel sizes and NDT resolution");
}

std::unique_ptr<PreparedFrame> SurfNdt::prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const {
  auto out = std::make_unique<SurfFrame>();
  if (setting_.initial_guess == "features") {  // NDT from identity uses no features: skip their cost
    ScopedStage stage(times, "surf");
    cv::Mat grey;
    cv::cvtColor(frame.bgr, grey, cv::COLOR_BGR2GRAY);
    out->features = blocks::Surf{setting_.surf}.detect_and_describe(grey);
  }
  {
    // Sec. 3.2: each 2D keypoint's 3D position is read from the organised (pixel-registered) cloud.
    ScopedStage stage(times, "backproject");
    out->points = backproject_keypoints(K, frame.depth, out->features.keypoints, /*undistort=*/false);
  }
  {
    ScopedStage stage(times, "cloud");
    const auto cloud = blocks::rgbd_to_cloud(frame, K, setting_.pixel_stride, setting_.max_depth);
    out->ndt_source = blocks::xyz_of(*blocks::voxel_downsample(cloud, setting_.source_voxel));
    out->ndt_target = blocks::xyz_of(*blocks::voxel_downsample(cloud, setting_.target_voxel));
  }
  out->keypoints = out->features.keypoints.size();
  return out;
}

bool SurfNdt::feature_guess(const PreparedFrame& target_base, const PreparedFrame& source_base, const PairContext& ctx,
                            PairResult& r, std::vector<Eigen::Vector3d>& src, std::vector<Eigen::Vector3d>& dst) const {
  const auto& target = static_cast<const SurfFrame&>(target_base);
  const auto& source = static_cast<const SurfFrame&>(source_base);
  std::vector<cv::DMatch> matches;
  {
    ScopedStage stage(r.times, "match");
    matches = blocks::FlannRatioMatcher{setting_.matching}.match(source.features.descriptors, source.features.keypoints,
                                                                 target.features.descriptors, target.features.keypoints);
  }
  r.counts.emplace_back("matches_flann", double(matches.size()));
  // Sec. 3.2 / Fig. 4: the homography's RANSAC inliers are the matches kept; the homography itself is
  // discarded. The optional rigid3d filter runs RANSAC on the 3D pairs instead.
  std::vector<int> kept;
  if (setting_.match_filter == "homography") {
    ScopedStage stage(r.times, "homography");
    std::vector<cv::Point2f> from, to;
    for (const auto& m : matches) {
      from.push_back(source.features.keypoints[m.queryIdx].pt);
      to.push_back(target.features.keypoints[m.trainIdx].pt);
    }
    kept = blocks::HomographyFilter{setting_.homography}.inliers(from, to);
    r.counts.emplace_back("matches_homography", double(kept.size()));
  } else {
    for (int i = 0; i < int(matches.size()); ++i) kept.push_back(i);
  }
  std::vector<cv::DMatch> kept_matches;
  for (int i : kept) kept_matches.push_back(matches[size_t(i)]);
  blocks::matched_points(kept_matches, source.points, target.points, src, dst);  // no depth, no 3D pair
  if (setting_.match_filter == "rigid3d") {
    ScopedStage stage(r.times, "ransac3d");
    const auto rs = blocks::RansacRigid{setting_.ransac3d}.estimate(src, dst, ctx.seed);
    blocks::select_pairs(rs.inliers, src, dst);
    r.counts.emplace_back("matches_ransac3d", double(src.size()));
  }
  r.matches = int(src.size());
  r.counts.emplace_back("pairs_3d", double(src.size()));
  if (int(src.size()) < setting_.min_pairs) {
    r.failure = "only " + std::to_string(src.size()) + " 3D pairs after FLANN (" + std::to_string(matches.size()) +
                " matches) and the " + setting_.match_filter + " filter, need " + std::to_string(setting_.min_pairs);
    return false;
  }
  ScopedStage stage(r.times, "estimate");  // sec. 3.2: least squares over the surviving pairs
  std::string why;
  auto T = blocks::estimate_rigid(src, dst, &why);
  // Trimmed least squares (not in the paper): a match the homography kept can still carry a wrong
  // depth, and one such pair drags a plain least-squares fit by centimetres. Refit without the pairs
  // the current fit leaves farther than trim_m, a few rounds.
  for (int round = 0; T && setting_.trim_m > 0 && round < setting_.trim_rounds; ++round) {
    std::vector<Eigen::Vector3d> s2, d2;
    const auto e = blocks::residuals(T->matrix().topRows<3>(), src, dst);
    for (size_t i = 0; i < e.size(); ++i)
      if (e[i] < setting_.trim_m) s2.push_back(src[i]), d2.push_back(dst[i]);
    if (s2.size() == src.size() || int(s2.size()) < setting_.min_pairs) break;
    src.swap(s2);
    dst.swap(d2);
    T = blocks::estimate_rigid(src, dst, &why);
  }
  r.counts.emplace_back("pairs_trimmed", double(src.size()));
  if (!T) {
    r.failure = "least-squares guess: " + why;
    return false;
  }
  r.T_target_source = *T;
  return true;
}

PairResult SurfNdt::register_pair(const PreparedFrame& target_base, const PreparedFrame& source_base,
                                  const PairContext& ctx) const {
  const auto& target = static_cast<const SurfFrame&>(target_base);
  const auto& source = static_cast<const SurfFrame&>(source_base);
  PairResult r;
  r.counts = {{"keypoints_source", double(source.keypoints)}, {"keypoints_target", double(target.keypoints)}};
  std::vector<Eigen::Vector3d> src, dst;
  if (setting_.initial_guess == "features" && !feature_guess(target_base, source_base, ctx, r, src, dst)) return r;
  if (source.ndt_source.empty() || target.ndt_target.empty()) {
    r.failure = "no valid depth for NDT (" + std::to_string(source.ndt_source.size()) + " source, " +
                std::to_string(target.ndt_target.size()) + " target points)";
    return r;
  }
  const Pose guess = r.T_target_source;  // identity unless the features gave a guess
  blocks::NdtRefine::Result ndt;
  ndt.transform = guess;
  if (setting_.ndt.max_iterations > 0) {  // 0: the feature guess alone, to measure what NDT adds
    ScopedStage stage(r.times, "ndt");
    ndt = blocks::NdtRefine{setting_.ndt}.align(source.ndt_source, target.ndt_target, guess);
  }
  r.counts.emplace_back("ndt_iterations", ndt.iterations);
  r.counts.emplace_back("ndt_converged", ndt.converged ? 1 : 0);
  r.counts.emplace_back("ndt_likelihood", ndt.likelihood);
  r.counts.emplace_back("ndt_correction_m", (ndt.transform.translation() - guess.translation()).norm());
  if (!ndt.transform.matrix().allFinite()) {
    r.failure = "NDT returned a non-finite transform";
    return r;
  }
  r.T_target_source = ndt.transform;
  double sq = 0;
  for (double e : blocks::residuals(r.T_target_source.matrix().topRows<3>(), src, dst))
    if (e < setting_.inlier_threshold_m) ++r.inliers, sq += e * e;
  // Fitness: the feature pairs' inlier RMSE when there are pairs, else NDT's nearest-point RMSE.
  r.fitness = r.inliers ? std::sqrt(sq / r.inliers) : std::sqrt(ndt.fitness);
  // PCL's NDT stops at its iteration cap without "converging" yet usually with a usable pose; the
  // runner judges every pose against ground truth, so an unconverged NDT is reported, not discarded.
  r.ok = true;
  return r;
}

}  // namespace rgbd
