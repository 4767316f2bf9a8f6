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

const ParamTable<SurfNdt::Setting>& SurfNdt::parameters() {
  using MF = Setting::MatchFilter;
  using IG = Setting::InitialGuess;
  static const auto table =
      ParamTable<Setting>({"surf_ndt",
                           "2D SURF matches, RANSAC homography filter, least-squares 3D guess, NDT refinement",
                           "paper 003 (CPSC601.58 Project: 3D Reconstruction), sec. 3.2"})
          .choice("features", RGBD_FIELD(features),
                  {{"surf", Setting::Features::Surf}, {"sift", Setting::Features::Sift}},
                  "surf: the paper's 2D features; sift: OpenCV's 2D SIFT instead (sec. 3.2 found SURF more effective)",
                  tuned::kPaper)
          .choice("refine", RGBD_FIELD(refine), {{"ndt", Setting::Refine::Ndt}, {"icp", Setting::Refine::Icp}},
                  "ndt: the paper's refinement; icp: point-to-point ICP instead (sec. 3.2: needs a strong initial "
                  "estimate)",
                  tuned::kPaper)
          .add("hessian_threshold", RGBD_FIELD(surf.hessian_threshold),
               "SURF det(H) threshold on 0-255 grey (OpenCV's scale); the paper gives none", tuned::kLibrary,
               Range::above(0))
          .add("upright", RGBD_FIELD(surf.upright), "U-SURF: no orientation (handheld Kinect frames rotate little)",
               tuned::kDesign)
          .add("ratio", RGBD_FIELD(matching.ratio),
               "Lowe's ratio test on FLANN's two nearest neighbours (the paper does not say how FLANN matches were "
               "kept); 1 = off. 0.8 is Lowe's (IJCV 2004, sec. 7.1)",
               tuned::kPaper, Range::in(0, 1))
          .add("same_laplacian", RGBD_FIELD(matching.same_laplacian),
               "match only keypoints with the same Laplacian sign (SURF sec. 4.3)", tuned::kPaper)
          .choice(
              "match_filter", RGBD_FIELD(match_filter),
              {{"homography", MF::Homography}, {"rigid3d", MF::Rigid3d}, {"none", MF::None}},
              "homography: RANSAC homography inliers (the paper's filter); rigid3d: RANSAC on a rigid 3D model (the "
              "paper's sec. 5 suggestion); none",
              tuned::kPaper)
          .add("homography_threshold_px", RGBD_FIELD(homography.reprojection_threshold_px),
               "RANSAC homography reprojection threshold (OpenCV's default)", tuned::kLibrary, Range::above(0))
          .add("ransac3d_threshold_m", RGBD_FIELD(ransac3d.inlier_threshold), "rigid3d: RANSAC inlier distance (m)",
               tuned::kDesign, Range::above(0))
          .add("min_pairs", RGBD_FIELD(min_pairs), "3D pairs needed for the least-squares guess (3: a rigid transform)",
               tuned::kDesign, Range::at_least(3))
          .add("trim_m", RGBD_FIELD(trim_m),
               "not in the paper: refit the least-squares guess without pairs farther than this from it (m); 0 = plain "
               "least squares",
               tuned::kDesign, Range::at_least(0))
          .add("trim_rounds", RGBD_FIELD(trim_rounds), "rounds of that trimming", tuned::kDesign, Range::at_least(0))
          .choice("initial_guess", RGBD_FIELD(initial_guess), {{"features", IG::Features}, {"identity", IG::Identity}},
                  "features: NDT starts from the least-squares guess (paper Fig. 6); identity: NDT alone (Fig. 7)",
                  tuned::kPaper)
          .add("pixel_stride", RGBD_FIELD(pixel_stride), "NDT clouds from every n-th pixel", tuned::kDesign,
               Range::at_least(1))
          .add("max_depth", RGBD_FIELD(max_depth), "drop depth beyond this (m)", tuned::kDesign, Range::above(0))
          .add("undistort", RGBD_FIELD(undistort),
               "undistort keypoints and the NDT clouds' pixels with the camera's lens distortion (the paper does not "
               "say; TUM fr1 images are distorted)",
               tuned::kDesign)
          .add("source_voxel", RGBD_FIELD(source_voxel), "voxel leaf of NDT's moving cloud (m)", tuned::kDesign,
               Range::above(0))
          .add("target_voxel", RGBD_FIELD(target_voxel), "voxel leaf of NDT's fixed cloud (m)", tuned::kDesign,
               Range::above(0))
          .add("ndt_resolution", RGBD_FIELD(ndt.resolution), "NDT cell side (m); Magnusson 2009 ch. 6",
               tuned::kTuneSplit, Range::above(0))
          .add("ndt_step_size", RGBD_FIELD(ndt.step_size), "NDT More-Thuente maximum step (m)", tuned::kTuneSplit,
               Range::above(0))
          .add("ndt_epsilon", RGBD_FIELD(ndt.transformation_epsilon), "NDT convergence: transform change below this",
               tuned::kTuneSplit, Range::above(0))
          .add("ndt_iterations", RGBD_FIELD(ndt.max_iterations),
               "NDT iteration cap (PCL's default 35); 0 skips NDT (the feature guess alone)", tuned::kLibrary,
               Range::at_least(0))
          .add("icp_max_distance_m", RGBD_FIELD(icp.max_correspondence_distance),
               "refine = icp: correspondence distance (m), the blocks' default", tuned::kLibrary, Range::above(0))
          .add("icp_iterations", RGBD_FIELD(icp.max_iterations), "refine = icp: iteration cap, the blocks' default",
               tuned::kLibrary, Range::at_least(1))
          .add("inlier_threshold_m", RGBD_FIELD(inlier_threshold_m),
               "3D pairs within this of the final transform count as inliers (reporting only)", tuned::kDesign,
               Range::above(0));
  return table;
}

std::unique_ptr<PreparedFrame> SurfNdt::prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const {
  auto out = std::make_unique<SurfNdtFrame>();
  if (setting_.initial_guess ==
      Setting::InitialGuess::Features) {  // NDT from identity uses no features: skip their cost
    const bool sift = setting_.features == Setting::Features::Sift;
    ScopedStage stage(times, sift ? "sift" : "surf");
    cv::Mat grey;
    cv::cvtColor(frame.bgr, grey, cv::COLOR_BGR2GRAY);
    out->features = sift ? blocks::SiftDetector{setting_.sift}.detect_and_describe(grey)
                         : blocks::Surf{setting_.surf}.detect_and_describe(grey);
  }
  {
    // Sec. 3.2: each 2D keypoint's 3D position is read from the organised (pixel-registered) cloud.
    ScopedStage stage(times, "backproject");
    out->points = backproject_keypoints(K, frame.depth, out->features.keypoints, setting_.undistort);
  }
  {
    ScopedStage stage(times, "cloud");
    const auto cloud = blocks::rgbd_to_cloud(frame, K, setting_.pixel_stride, setting_.max_depth, setting_.undistort);
    out->ndt_source = blocks::xyz_of(*blocks::voxel_downsample(cloud, setting_.source_voxel));
    out->ndt_target = blocks::xyz_of(*blocks::voxel_downsample(cloud, setting_.target_voxel));
  }
  if (setting_.refine == Setting::Refine::Icp && !out->ndt_source.empty() && !out->ndt_target.empty()) {
    ScopedStage stage(times, "kdtree");
    out->icp_source = std::make_unique<blocks::IcpCloud>(out->ndt_source);
    out->icp_target = std::make_unique<blocks::IcpCloud>(out->ndt_target);
  }
  out->keypoints = out->features.keypoints.size();
  return out;
}

bool SurfNdt::feature_guess(const Frame& target, const Frame& source, const PairContext& ctx, PairResult& r,
                            std::vector<Eigen::Vector3d>& src, std::vector<Eigen::Vector3d>& dst) const {
  std::vector<cv::DMatch> matches;
  {
    ScopedStage stage(r.times, "match");
    auto matching = setting_.matching;  // the Laplacian sign is SURF's: SIFT keypoints carry none
    matching.same_laplacian = matching.same_laplacian && setting_.features == Setting::Features::Surf;
    matches = blocks::FlannRatioMatcher{matching}.match(source.features.descriptors, source.features.keypoints,
                                                        target.features.descriptors, target.features.keypoints);
  }
  r.counts.emplace_back("matches_flann", double(matches.size()));
  // Sec. 3.2 / Fig. 4: the homography's RANSAC inliers are the matches kept; the homography itself is
  // discarded. The optional rigid3d filter runs RANSAC on the 3D pairs instead.
  std::vector<int> kept;
  if (setting_.match_filter == Setting::MatchFilter::Homography) {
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
  if (setting_.match_filter == Setting::MatchFilter::Rigid3d) {
    ScopedStage stage(r.times, "ransac3d");
    const auto rs = blocks::RansacRigid{setting_.ransac3d}.estimate(src, dst, ctx.seed);
    blocks::select_pairs(rs.inliers, src, dst);
    r.counts.emplace_back("matches_ransac3d", double(src.size()));
  }
  r.matches = int(src.size());
  r.counts.emplace_back("pairs_3d", double(src.size()));
  // The 3D pairs the filter kept, reported so that the harness can count the wrong ones under the true
  // motion (Figs 9-11: the filter turns a bad match set into a correct one; match_filter none is "before").
  for (size_t i = 0; i < src.size(); ++i) r.correspondences.emplace_back(src[i], dst[i]);
  if (int(src.size()) < setting_.min_pairs) {
    r.failure = "only " + std::to_string(src.size()) + " 3D pairs after FLANN (" + std::to_string(matches.size()) +
                " matches) and the " + parameters().values(setting_).at("match_filter") + " filter, need " +
                std::to_string(setting_.min_pairs);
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

void SurfNdt::count_inliers(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                            double refine_rmse, PairResult& r) const {
  double sq = 0;
  for (double e : blocks::residuals(r.T_target_source.matrix().topRows<3>(), src, dst))
    if (e < setting_.inlier_threshold_m) ++r.inliers, sq += e * e;
  r.fitness = r.inliers ? std::sqrt(sq / r.inliers) : refine_rmse;
}

PairResult& SurfNdt::refine_by_icp(const Frame& source, const Frame& target, const Pose& guess,
                                   const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                                   PairResult& r) const {
  blocks::LocalRegistrationResult icp;
  {
    ScopedStage stage(r.times, "icp");
    icp = blocks::IcpPointToPoint{setting_.icp}.align(*source.icp_source, *target.icp_target, guess);
  }
  r.counts.emplace_back("icp_converged", icp.converged ? 1 : 0);
  r.counts.emplace_back("icp_correction_m", (icp.transform.translation() - guess.translation()).norm());
  r.T_target_source = icp.transform;
  count_inliers(src, dst, icp.rmse, r);
  r.ok = r.T_target_source.matrix().allFinite();
  if (!r.ok) r.failure = "ICP returned a non-finite transform";
  return r;
}

PairResult SurfNdt::register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const {
  PairResult r;
  r.counts = {{"keypoints_source", double(source.keypoints)}, {"keypoints_target", double(target.keypoints)}};
  std::vector<Eigen::Vector3d> src, dst;
  if (setting_.initial_guess == Setting::InitialGuess::Features && !feature_guess(target, source, ctx, r, src, dst))
    return r;
  if (source.ndt_source.empty() || target.ndt_target.empty()) {
    r.failure = "no valid depth for NDT (" + std::to_string(source.ndt_source.size()) + " source, " +
                std::to_string(target.ndt_target.size()) + " target points)";
    return r;
  }
  const Pose guess = r.T_target_source;  // identity unless the features gave a guess
  if (setting_.refine == Setting::Refine::Icp) return refine_by_icp(source, target, guess, src, dst, r);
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
  // Fitness: the feature pairs' inlier RMSE when there are pairs, else NDT's nearest-point RMSE.
  count_inliers(src, dst, std::sqrt(ndt.fitness), r);
  // PCL's NDT stops at its iteration cap without "converging" yet usually with a usable pose; the
  // runner judges every pose against ground truth, so an unconverged NDT is reported, not discarded.
  r.ok = true;
  return r;
}

}  // namespace rgbd
