#include "algorithms/harris_surf_constrained/harris_surf_constrained.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/matching/descriptor_matching.hpp"
#include "algorithms/blocks/matching/matched_points.hpp"
#include "harness/core/backproject.hpp"
#include "harness/core/error.hpp"
#include "harness/core/seed.hpp"

namespace rgbd {
namespace {

struct HarrisSurfFrame : PreparedFrame {
  std::vector<cv::KeyPoint> keys;
  cv::Mat descriptors;
  std::vector<Eigen::Vector3d> points;  ///< per corner, NaN without depth
  std::vector<float> depth;             ///< per corner, metres, 0 = none
  double focal = 525.0;                 ///< px, for the noise-weighted fit
};

}  // namespace

std::vector<ParamSpec> HarrisSurfConstrained::param_specs() {
  using T = ParamSpec::Type;
  const Setting d;
  return {
      {"max_corners", T::Int, default_string(d.harris.max_corners), "Harris corners per frame, strongest first"},
      {"harris_quality", T::Double, default_string(d.harris.quality), "corner response relative to the strongest"},
      {"corner_size", T::Double, default_string(d.harris.size),
       "SURF filter side given to each corner (Harris has no scale): 15 = SURF scale 2"},
      {"undistort", T::Bool, default_flag(d.undistort),
       "undistort corners with the camera's distortion before back-projection (TUM fr1 images are distorted: "
       "k1 = 0.26 moves points near the image border by several cm at 2 m); the paper does not say"},
      {"subpixel_half_window", T::Int, default_string(d.harris.subpixel_half_window),
       "cv::cornerSubPix half window (px) refining each corner below the pixel; 0 = whole pixels"},
      {"upright", T::Bool, default_flag(d.surf.upright), "U-SURF (no orientation); the paper uses SURF's orientation"},
      {"matcher", T::String, d.matcher, "constrained: eqs 7-9; plain: mutual best descriptor match only", {"constrained", "plain"}},
      {"neighbour_threshold_px", T::Double, default_string(d.constraints.neighbour_threshold_px),
       "delta_N of eqs 7-8 (px). The paper gives none: 500 corners on 640x480 put the 3 nearest matched "
       "neighbours ~20-40 px apart, so 60 px admits them while a wrong match lands anywhere in the image"},
      {"neighbour_test", T::String, d.constraints.neighbour_test,
       "position: eqs 7-8 as written; displacement: compare the neighbour's displacement instead", {"position", "displacement"}},
      {"depth_threshold_m", T::Double, default_string(d.constraints.depth_threshold_m),
       "delta_D of eq 9 (m). The paper gives none: a hand-held Kinect moves < 5 cm in depth between frames "
       "at 30 Hz (fr1/xyz every 5th frame: < 6 cm), so 10 cm keeps true matches"},
      {"estimator", T::String, "ransac", "robust estimator on the 3D pairs (T&Z 2000): ransac (the paper), msac, mlesac",
       {"ransac", "msac", "mlesac"}},
      {"inlier_threshold_m", T::Double, default_string(d.ransac.inlier_threshold),
       "estimator threshold T (m), below the 3 cm outlier definition of the sec. 7.1 table (see Setting)"},
      {"pose_fit", T::String, d.pose_fit,
       "least squares on the inliers (sec. 6): umeyama (unweighted) or noise_weighted (Kinect noise model)",
       {"umeyama", "noise_weighted"}},
      {"pixel_sigma", T::Double, default_string(d.noise_fit.pixel_sigma), "corner location noise (px) for noise_weighted"},
      {"information_sigma", T::Double, default_string(d.information_sigma),
       "noise_weighted: graph edge information in units of a point with this noise (m)"},
      {"ransac_iterations", T::Int, default_string(d.ransac.max_iterations), "iteration cap (adaptive stopping at p = 0.999)"},
      {"min_inliers", T::Int, default_string(d.min_inliers), "inliers needed for a pose"},
      {"graph", T::Bool, default_flag(d.graph), "sec. 6: optimise all poses in a pose graph (Open3D GlobalOptimization)"},
      {"keyframe_interval", T::Int, default_string(d.keyframe_interval), "frames between keyframes tried for loop closure"},
      {"loop_candidates", T::Int, default_string(d.loop_candidates), "earlier keyframes (>= 2 keyframes back) tried per keyframe"},
      {"loop_min_inliers", T::Int, default_string(d.loop_min_inliers), "inliers a loop closure needs"},
      {"edge_prune_threshold", T::Double, default_string(d.pose_graph.edge_prune_threshold),
       "loop closures whose line-process weight falls below this are pruned (Choi et al. 2015; Open3D's default)"},
  };
}

HarrisSurfConstrained::HarrisSurfConstrained(const Params& p) {
  setting_.harris.max_corners = p.get_int("max_corners");
  setting_.harris.quality = p.get_double("harris_quality");
  setting_.harris.size = float(p.get_double("corner_size"));
  setting_.surf.upright = p.get_bool("upright");
  setting_.undistort = p.get_bool("undistort");
  setting_.harris.subpixel_half_window = p.get_int("subpixel_half_window");
  setting_.matcher = p.get_string("matcher");
  setting_.constraints.neighbour_threshold_px = p.get_double("neighbour_threshold_px");
  setting_.constraints.neighbour_test = p.get_string("neighbour_test");
  setting_.constraints.depth_threshold_m = p.get_double("depth_threshold_m");
  setting_.ransac.score = blocks::robust_score_from_name(p.get_string("estimator"));
  setting_.ransac.inlier_threshold = p.get_double("inlier_threshold_m");
  setting_.ransac.max_iterations = p.get_int("ransac_iterations");
  setting_.pose_fit = p.get_string("pose_fit");
  setting_.noise_fit.pixel_sigma = p.get_double("pixel_sigma");
  setting_.information_sigma = p.get_double("information_sigma");
  setting_.min_inliers = p.get_int("min_inliers");
  setting_.graph = p.get_bool("graph");
  setting_.keyframe_interval = p.get_int("keyframe_interval");
  setting_.loop_candidates = p.get_int("loop_candidates");
  setting_.loop_min_inliers = p.get_int("loop_min_inliers");
  setting_.pose_graph.edge_prune_threshold = p.get_double("edge_prune_threshold");
  if (setting_.min_inliers < 3 || setting_.keyframe_interval < 1 || setting_.harris.max_corners < 1 ||
      !(setting_.noise_fit.pixel_sigma > 0) || !(setting_.information_sigma > 0) ||
      setting_.harris.subpixel_half_window < 0)
    throw ConfigError("method 'harris_surf_constrained': need min_inliers >= 3, keyframe_interval >= 1, max_corners >= 1, "
                      "pixel_sigma > 0, information_sigma > 0, subpixel_half_window >= 0");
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

void HarrisSurfConstrained::match(const PreparedFrame& target_base, const PreparedFrame& source_base, uint64_t seed,
                                  PairResult& r) const {
  const auto& target = static_cast<const HarrisSurfFrame&>(target_base);
  const auto& source = static_cast<const HarrisSurfFrame&>(source_base);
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
  if (setting_.matcher == "constrained") {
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
    r.failure = std::to_string(src.size()) + " 3D matches after " + setting_.matcher + " matching, need " +
                std::to_string(setting_.min_inliers);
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
  if (setting_.pose_fit == "noise_weighted") {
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

PairResult HarrisSurfConstrained::register_pair(const PreparedFrame& target, const PreparedFrame& source,
                                                const PairContext& ctx) const {
  PairResult r;
  match(target, source, ctx.seed, r);
  return r;
}

blocks::Information HarrisSurfConstrained::edge_information(const PairResult& p, double focal) const {
  std::vector<Eigen::Vector3d> src, dst;
  for (const auto& c : p.correspondences) src.push_back(c.first), dst.push_back(c.second);
  if (setting_.pose_fit != "noise_weighted") return blocks::information_from_points(dst);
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
  const double focal = static_cast<const HarrisSurfFrame&>(*sc.frames.front()).focal;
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
      for (long i = long(j) - long(2 * step); i >= 0 && candidates < setting_.loop_candidates; i -= long(step), ++candidates) {
        PairResult r;
        ++tried;
        match(*sc.frames[size_t(i)], *sc.frames[j], mix_seed(sc.seed, uint64_t(i) * 100003 + j), r);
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
  ScopedStage stage(g.times, "pose_graph");
  const auto res = blocks::PoseGraphOptimiser{setting_.pose_graph}.optimise(sc.chained, edges);
  // Express the result relative to the first frame, as the chain is.
  const Pose first_inv = res.poses.front().inverse();
  for (const Pose& p : res.poses) g.poses.push_back(first_inv * p);
  g.counts = {{"loop_candidates", double(tried)}, {"loop_closures_found", double(found)},
              {"loop_closures_kept", double(res.loop_closures_kept)}};
  return g;
}

}  // namespace rgbd
