#include "algorithms/harris_surf_constrained/harris_surf_constrained.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/matching/descriptor_matching.hpp"
#include "algorithms/blocks/matching/matched_points.hpp"
#include "harness/core/backproject.hpp"
#include "harness/core/error.hpp"
#include "harness/core/seed.hpp"

namespace rgbd {
namespace {}  // namespace

const ParamTable<HarrisSurfConstrained::Setting>& HarrisSurfConstrained::parameters() {
  using M = Setting::Matcher;
  using F = Setting::PoseFit;
  using N = blocks::ConstrainedMatcher::Setting::NeighbourTest;
  using S = blocks::RansacRigid::Score;
  static const auto table =
      ParamTable<Setting>({"harris_surf_constrained",
                           "Harris corners + SURF descriptors, locality- and depth-constrained matching, RANSAC, "
                           "pose graph",
                           "paper 004 (3D indoor reconstruction using Kinect sensor with locality constraint), "
                           "secs. 4-6"})
          .add("max_corners", RGBD_FIELD(harris.max_corners), "Harris corners per frame, strongest first (sec. 7: 500)",
               tuned::kPaper, Range::at_least(1))
          .add("harris_quality", RGBD_FIELD(harris.quality), "corner response relative to the strongest (see Setting)",
               tuned::kTuneSplit, Range::above(0))
          .add("corner_size", RGBD_FIELD(harris.size),
               "SURF filter side given to each corner (Harris has no scale): 15 = SURF scale 2", tuned::kDesign,
               Range::above(0))
          .add("undistort", RGBD_FIELD(undistort),
               "undistort corners with the camera's distortion before back-projection (TUM fr1 images are distorted: "
               "k1 = 0.26 moves points near the image border by several cm at 2 m); the paper does not say",
               tuned::kDesign)
          .add("subpixel_half_window", RGBD_FIELD(harris.subpixel_half_window),
               "cv::cornerSubPix half window (px) refining each corner below the pixel; 0 = whole pixels (the paper)",
               tuned::kPaper, Range::at_least(0))
          .add("upright", RGBD_FIELD(surf.upright), "U-SURF (no orientation); the paper uses SURF's orientation",
               tuned::kPaper)
          .choice("matcher", RGBD_FIELD(matcher), {{"constrained", M::Constrained}, {"plain", M::Plain}},
                  "constrained: eqs 7-9; plain: mutual best descriptor match only", tuned::kPaper)
          .add("neighbour_threshold_px", RGBD_FIELD(constraints.neighbour_threshold_px),
               "delta_N of eqs 7-8 (px). The paper gives none: 500 corners on 640x480 put the 3 nearest matched "
               "neighbours ~20-40 px apart, so 60 px admits them while a wrong match lands anywhere in the image",
               tuned::kDesign, Range::above(0))
          .choice("neighbour_test", RGBD_FIELD(constraints.neighbour_test),
                  {{"position", N::Position}, {"displacement", N::Displacement}},
                  "position: eqs 7-8 as written; displacement: compare the neighbour's displacement instead",
                  tuned::kPaper)
          .add("depth_threshold_m", RGBD_FIELD(constraints.depth_threshold_m),
               "delta_D of eq 9 (m). The paper gives none: a hand-held Kinect moves < 5 cm in depth between frames "
               "at 30 Hz (fr1/xyz every 5th frame: < 6 cm), so 10 cm keeps true matches",
               tuned::kDesign, Range::above(0))
          .choice("estimator", RGBD_FIELD(ransac.score),
                  {{"ransac", S::Ransac}, {"msac", S::Msac}, {"mlesac", S::Mlesac}},
                  "robust estimator on the 3D pairs (T&Z 2000): ransac (the paper), msac, mlesac", tuned::kPaper)
          .add("inlier_threshold_m", RGBD_FIELD(ransac.inlier_threshold),
               "estimator threshold T (m): the largest, up to the sec. 7.1 table's 3 cm outlier definition, that keeps "
               "at "
               "most 1% outliers on tune-split pairs (experiments/tuning/paper004_threshold.yaml)",
               tuned::kTuneSplit, Range::above(0))
          .choice("pose_fit", RGBD_FIELD(pose_fit), {{"umeyama", F::Umeyama}, {"noise_weighted", F::NoiseWeighted}},
                  "least squares on the inliers (sec. 6): umeyama (unweighted) or noise_weighted (Kinect noise model)",
                  tuned::kTuneSplit)
          .add("pixel_sigma", RGBD_FIELD(noise_fit.pixel_sigma), "corner location noise (px) for noise_weighted",
               tuned::kTuneSplit, Range::above(0))
          .add("information_sigma", RGBD_FIELD(information_sigma),
               "noise_weighted: graph edge information in units of a point with this noise (m)", tuned::kDesign,
               Range::above(0))
          .add("ransac_iterations", RGBD_FIELD(ransac.max_iterations), "iteration cap (adaptive stopping at p = 0.999)",
               tuned::kDesign, Range::at_least(1))
          .add("min_inliers", RGBD_FIELD(min_inliers), "inliers needed for a pose", tuned::kDesign, Range::at_least(3))
          .add("graph", RGBD_FIELD(graph), "sec. 6: optimise all poses in a pose graph (blocks/mapping/pose_graph.hpp)",
               tuned::kPaper)
          .add("keyframe_interval", RGBD_FIELD(keyframe_interval), "frames between keyframes tried for loop closure",
               tuned::kDesign, Range::at_least(1))
          .add("loop_candidates", RGBD_FIELD(loop_candidates),
               "earlier keyframes (>= 2 keyframes back) tried per keyframe", tuned::kTuneSplit, Range::at_least(0))
          .add("loop_min_inliers", RGBD_FIELD(loop_min_inliers), "inliers a loop closure needs", tuned::kTuneSplit,
               Range::at_least(3))
          .add("edge_prune_threshold", RGBD_FIELD(pose_graph.edge_prune_threshold),
               "loop closures whose line-process weight falls below this are pruned (Choi et al. 2015; Open3D's "
               "default)",
               tuned::kLibrary, Range::in(0, 1));
  return table;
}

std::unique_ptr<PreparedFrame> HarrisSurfConstrained::prepare(const RgbdFrame& frame, const Intrinsics& K,
                                                              StageTimes& times) const {
  auto out = std::make_unique<HarrisSurfFrame>();
  cv::Mat grey;
  cv::cvtColor(frame.bgr, grey, cv::COLOR_BGR2GRAY);
  {
    ScopedStage stage(times, "harris");
    out->keys = blocks::HarrisDetector{setting_.harris}.detect(grey);
  }
  {
    ScopedStage stage(times, "surf_describe");
    if (!out->keys.empty()) out->descriptors = blocks::Surf{setting_.surf}.describe(grey, out->keys);
  }
  {
    ScopedStage stage(times, "backproject");
    out->points = backproject_keypoints(K, frame.depth, out->keys, setting_.undistort);
    for (const auto& k : out->keys) out->depth.push_back(depth_at(frame.depth, k.pt.x, k.pt.y));
  }
  out->keypoints = out->keys.size();
  out->focal = 0.5 * (K.fx + K.fy);
  return out;
}

void HarrisSurfConstrained::match(const Frame& target, const Frame& source, uint64_t seed, PairResult& r) const {
  std::vector<cv::DMatch> matches;
  {
    // Eq 6: the best descriptor match in both directions (C and C^-1).
    ScopedStage stage(r.times, "match");
    blocks::ThresholdMatcher m;
    m.setting.mutual = true;
    if (!source.descriptors.empty() && !target.descriptors.empty())
      matches = m.match(source.descriptors, target.descriptors);
  }
  r.counts.emplace_back("matches_mutual", double(matches.size()));
  if (setting_.matcher == Setting::Matcher::Constrained) {
    ScopedStage stage(r.times, "constraints");
    const auto c = blocks::ConstrainedMatcher{setting_.constraints}.filter(matches, source.keys, target.keys,
                                                                           source.depth, target.depth);
    r.counts.emplace_back("matches_neighbour", double(c.after_neighbour));
    matches = c.kept;
    r.counts.emplace_back("matches_depth", double(matches.size()));
  }
  std::vector<Eigen::Vector3d> src, dst;
  blocks::matched_points(matches, source.points, target.points, src, dst);
  r.matches = int(src.size());
  if (int(src.size()) < setting_.min_inliers) {
    r.failure = std::to_string(src.size()) + " 3D matches after " + parameters().values(setting_).at("matcher") +
                " matching, need " + std::to_string(setting_.min_inliers);
    return;
  }
  ScopedStage stage(r.times, blocks::robust_score_name(setting_.ransac.score));
  auto est = blocks::RansacRigid{setting_.ransac}.estimate(src, dst, seed);
  r.inliers = int(est.inliers.size());
  r.counts.emplace_back("robust_iterations", est.iterations);
  r.counts.emplace_back("inlier_ratio", est.inlier_ratio);
  if (!est.ok || r.inliers < setting_.min_inliers) {
    r.failure = std::string(blocks::robust_score_name(setting_.ransac.score)) + " kept " + std::to_string(r.inliers) +
                " of " + std::to_string(src.size()) + " pairs, need " + std::to_string(setting_.min_inliers);
    return;
  }
  if (setting_.pose_fit == Setting::PoseFit::NoiseWeighted) {
    // Refit the robust estimate's inliers with the sensor's noise, then take the inliers of that fit
    // and refit once more.
    blocks::NoiseWeightedRigid fit{setting_.noise_fit};
    fit.setting.focal_px = target.focal;
    std::vector<int> in = est.inliers;
    Pose T = est.transform;
    for (int round = 0; round < 2; ++round) {
      std::vector<Eigen::Vector3d> s_in = src, d_in = dst;
      blocks::select_pairs(in, s_in, d_in);
      T = fit.refine(s_in, d_in, T);
      std::vector<int> next = blocks::inliers_within(T, src, dst, setting_.ransac.inlier_threshold);
      if (int(next.size()) < setting_.min_inliers) break;
      in = std::move(next);
    }
    est.transform = T;
    est.inliers = in;
    r.inliers = int(in.size());
  }
  double sq = 0;
  for (int i : est.inliers) {
    r.correspondences.emplace_back(src[i], dst[i]);
    sq += (est.transform * src[i] - dst[i]).squaredNorm();
  }
  r.fitness = std::sqrt(sq / double(est.inliers.size()));
  r.T_target_source = est.transform;
  r.ok = true;
}

PairResult HarrisSurfConstrained::register_frames(const Frame& target, const Frame& source,
                                                  const PairContext& ctx) const {
  PairResult r;
  match(target, source, ctx.seed, r);
  return r;
}

blocks::Information HarrisSurfConstrained::edge_information(const PairResult& p, double focal) const {
  std::vector<Eigen::Vector3d> src, dst;
  for (const auto& c : p.correspondences) src.push_back(c.first), dst.push_back(c.second);
  if (setting_.pose_fit != Setting::PoseFit::NoiseWeighted) return blocks::information_from_points(dst);
  // The fit's own inverse covariance, in the units of information_from_points (a point with noise
  // information_sigma counts 1), so that the graph's loop-closure pruning keeps its scale.
  const double s = setting_.information_sigma;
  blocks::NoiseWeightedRigid fit{setting_.noise_fit};
  fit.setting.focal_px = focal;
  return fit.information(src, dst, p.T_target_source) * (s * s);
}

std::optional<GlobalResult> HarrisSurfConstrained::optimise(const SequenceContext& sc) const {
  if (!setting_.graph || sc.frames.size() < 2) return std::nullopt;
  GlobalResult g;
  const double focal = frame_of(*sc.frames.front()).focal;
  std::vector<blocks::PoseGraphEdge> edges;
  // Odometry edges; a failed pair keeps the chain's "no motion" with a weak information so the graph
  // stays connected.
  for (size_t k = 0; k < sc.pairs.size(); ++k) {
    const PairResult& p = *sc.pairs[k];
    blocks::PoseGraphEdge e;
    e.source = k + 1;
    e.target = k;
    if (p.ok) {
      e.T_target_source = p.T_target_source;
      e.information = edge_information(p, focal);
    } else {
      e.T_target_source = Pose::Identity();
      e.information = blocks::Information::Identity() * 1e-3;
    }
    edges.push_back(e);
  }
  // Loop closures between keyframes at least two keyframes apart, through the same matching.
  size_t tried = 0, found = 0;
  {
    ScopedStage stage(g.times, "loop_closure");
    const size_t step = size_t(setting_.keyframe_interval);
    for (size_t j = 2 * step; j < sc.frames.size(); j += step) {
      int candidates = 0;
      for (long i = long(j) - long(2 * step); i >= 0 && candidates < setting_.loop_candidates;
           i -= long(step), ++candidates) {
        PairResult r;
        ++tried;
        match(frame_of(*sc.frames[size_t(i)]), frame_of(*sc.frames[j]), mix_seed(sc.seed, uint64_t(i) * 100003 + j), r);
        if (!r.ok || r.inliers < setting_.loop_min_inliers) continue;
        ++found;
        blocks::PoseGraphEdge e;
        e.source = j;
        e.target = size_t(i);
        e.T_target_source = r.T_target_source;
        e.information = edge_information(r, focal);
        e.loop_closure = true;
        edges.push_back(e);
      }
    }
  }
  size_t kept = 0;
  {  // a scope of its own, so the stage's time is added to g before g is returned (and moved out)
    ScopedStage stage(g.times, "pose_graph");
    const auto res = blocks::PoseGraphOptimiser{setting_.pose_graph}.optimise(sc.chained, edges);
    // Express the result relative to the first frame, as the chain is.
    const Pose first_inv = res.poses.front().inverse();
    for (const Pose& p : res.poses) g.poses.push_back(first_inv * p);
    kept = res.loop_closures_kept;
  }
  g.counts = {
      {"loop_candidates", double(tried)}, {"loop_closures_found", double(found)}, {"loop_closures_kept", double(kept)}};
  return g;
}

}  // namespace rgbd
