#include "algorithms/sift_fpfh_icp/sift_fpfh_icp.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/features/fpfh.hpp"
#include "algorithms/blocks/features/normals.hpp"
#include "algorithms/blocks/features/sift_features.hpp"
#include "algorithms/blocks/filters/voxel_grid.hpp"
#include "algorithms/blocks/matching/nearest_neighbour.hpp"
#include "algorithms/blocks/points/pcl_cloud.hpp"
#include "harness/core/backproject.hpp"
#include "harness/core/error.hpp"

namespace rgbd {
namespace {

/// Sec. IV-B's 2D SIFT keypoints of the colour image (OpenCV's defaults), each at the 3D point its depth
/// gives: the "normal key points" sec. VII compares the surface SIFT points with.
blocks::ColorCloud::Ptr image_keypoints(const RgbdFrame& frame, const Intrinsics& K, double max_depth) {
  cv::Mat grey;
  cv::cvtColor(frame.bgr, grey, cv::COLOR_BGR2GRAY);
  const auto features = blocks::SiftDetector{}.detect_and_describe(grey);
  blocks::ColorCloud::Ptr cloud(new blocks::ColorCloud);
  for (const auto& p : backproject_keypoints(K, frame.depth, features.keypoints, false)) {
    if (!p.allFinite() || p.z() <= 0 || p.z() > max_depth) continue;
    pcl::PointXYZRGB q;
    q.x = float(p.x()), q.y = float(p.y()), q.z = float(p.z());
    cloud->push_back(q);
  }
  return cloud;
}

/// Modules 5-6's initial guess: keypoint correspondences (FPFH, or keypoint xyz), RANSAC over them; false
/// (r.failure says why) when too few survive.
bool ransac_guess(const SiftFpfhIcp::Setting& setting, const SiftFpfhIcpFrame& target, const SiftFpfhIcpFrame& source,
                  const PairContext& ctx, PairResult& r, Pose& transform) {
  std::vector<blocks::Correspondence> corr;
  {
    ScopedStage stage(r.times, "match");  // module 5: correspondences
    corr = setting.correspondences == SiftFpfhIcp::Setting::Correspondences::Fpfh
               ? blocks::match_fpfh(*source.descriptors, *target.descriptors, setting.mutual)
               : blocks::match_xyz(source.keypoint_cloud, target.keypoint_cloud, setting.xyz_max_distance);
  }
  r.matches = int(corr.size());
  r.counts = {{"keypoints_source", double(source.keypoint_cloud->size())},
              {"keypoints_target", double(target.keypoint_cloud->size())}};
  if (corr.size() < 3) {
    r.failure = "only " + std::to_string(corr.size()) + " correspondences (" +
                std::to_string(source.keypoint_cloud->size()) + " and " +
                std::to_string(target.keypoint_cloud->size()) + " keypoints)";
    return false;
  }
  blocks::RansacRigid::Result guess;
  {
    ScopedStage stage(r.times, "ransac");  // module 5: inliers and initial guess
    std::vector<Eigen::Vector3d> src, dst;
    for (const auto& c : corr) {
      const auto& s = (*source.keypoint_cloud)[c.source];
      const auto& t = (*target.keypoint_cloud)[c.target];
      src.emplace_back(s.x, s.y, s.z);
      dst.emplace_back(t.x, t.y, t.z);
    }
    guess = blocks::RansacRigid{setting.ransac}.estimate(src, dst, ctx.seed);
  }
  r.inliers = int(guess.inliers.size());
  r.counts.emplace_back("ransac_iterations", guess.iterations);
  if (!guess.ok || r.inliers < setting.min_inliers) {
    r.failure = "RANSAC found " + std::to_string(r.inliers) + " inliers among " + std::to_string(corr.size()) +
                " correspondences, need " + std::to_string(setting.min_inliers);
    return false;
  }
  transform = guess.transform;
  return true;
}

}  // namespace

const ParamTable<SiftFpfhIcp::Setting>& SiftFpfhIcp::parameters() {
  using C = Setting::Correspondences;
  using G = Setting::InitialGuess;
  using KP = Setting::Keypoints;
  static const auto table =
      ParamTable<Setting>({"sift_fpfh_icp", "3D SIFT keypoints + FPFH, RANSAC initial guess, point-to-point ICP",
                           "paper 000 (Parallel Implementation of 3D Modelling of Indoor Environment), sec. III-V"})
          .add("pixel_stride", RGBD_FIELD(pixel_stride), "cloud from every n-th pixel (paper: all, ~300k points)",
               tuned::kDesign, Range::at_least(1))
          .add("max_depth", RGBD_FIELD(max_depth), "drop depth beyond this (m)", tuned::kDesign, Range::above(0))
          .add("voxel_leaf", RGBD_FIELD(voxel_leaf),
               "module 1: voxel-grid leaf (m); not given in the paper. 2 cm: the tune split's choice every 5th frame "
               "(experiments/tuning/sift_fpfh_icp.yaml); with every frame and a synthetic sequence added the rule "
               "prefers 1.5 cm, not applied (see that file)",
               tuned::kTuneSplit, Range::above(0))
          .add("normal_radius", RGBD_FIELD(normal_radius), "module 2: normal estimation radius (m)", tuned::kDesign,
               Range::above(0))
          .add("sift_min_scale", RGBD_FIELD(sift.min_scale), "module 3: smallest 3D SIFT scale (m)", tuned::kDesign,
               Range::above(0))
          .add("sift_octaves", RGBD_FIELD(sift.octaves), "module 3: octaves", tuned::kDesign, Range::at_least(1))
          .add("sift_scales_per_octave", RGBD_FIELD(sift.scales_per_octave), "module 3: scales per octave",
               tuned::kDesign, Range::at_least(1))
          .add("sift_min_contrast", RGBD_FIELD(sift.min_contrast), "module 3: minimum DoG contrast (intensity 0-255)",
               tuned::kLibrary, Range::at_least(0))
          .choice("keypoints", RGBD_FIELD(keypoints), {{"sift3d", KP::Sift3d}, {"image_sift", KP::ImageSift}},
                  "sift3d: 3D SIFT on the cloud's intensity (sec. IV-C, the method); image_sift: the colour image's 2D "
                  "SIFT keypoints back-projected (sec. IV-B's, the 'normal key points' of sec. VII's comparison)",
                  tuned::kPaper)
          .add("fpfh_radius", RGBD_FIELD(fpfh_radius), "module 4: FPFH radius (m), > normal radius (Rusu 2009)",
               tuned::kDesign, Range::above(0))
          .choice("correspondences", RGBD_FIELD(correspondences), {{"fpfh", C::Fpfh}, {"sift_xyz", C::SiftXyz}},
                  "fpfh: FPFH descriptor matching (the paper's method); sift_xyz: nearest keypoint by position (the "
                  "paper's Fig. 4 comparison)",
                  tuned::kPaper)
          .add("mutual", RGBD_FIELD(mutual), "FPFH matches must be mutual nearest neighbours", tuned::kDesign)
          .add("xyz_max_distance", RGBD_FIELD(xyz_max_distance), "sift_xyz: max keypoint distance (m)", tuned::kDesign,
               Range::above(0))
          .choice("initial_guess", RGBD_FIELD(initial_guess), {{"ransac", G::Ransac}, {"identity", G::Identity}},
                  "ransac: ICP starts from the RANSAC inliers' transform (modules 5-6, the paper's method); identity: "
                  "ICP alone from the identity, no matching (sec. VII's comparison: the guess improves ICP)",
                  tuned::kPaper)
          .add("ransac_threshold", RGBD_FIELD(ransac.inlier_threshold), "module 5: RANSAC inlier distance (m)",
               tuned::kTuneSplit, Range::above(0))
          .add("ransac_iterations", RGBD_FIELD(ransac.max_iterations), "module 5: RANSAC iteration cap", tuned::kDesign,
               Range::at_least(1))
          .add("icp_max_distance", RGBD_FIELD(icp.max_correspondence_distance), "module 6: ICP pairing distance (m)",
               tuned::kDesign, Range::above(0))
          .add("icp_iterations", RGBD_FIELD(icp.max_iterations), "module 6: ICP iterations", tuned::kDesign,
               Range::at_least(0))
          .add(
              "icp_source_voxel", RGBD_FIELD(icp_source_voxel),
              "module 6: the ICP source cloud thinned to this voxel (m; <= voxel_leaf: the filtered cloud itself); not "
              "in the paper",
              tuned::kTuneSplit, Range::above(0))
          .add("min_inliers", RGBD_FIELD(min_inliers), "fewer RANSAC inliers fail the pair", tuned::kDesign,
               Range::at_least(3))
          .rule([](const Setting& s) {
            return s.fpfh_radius > s.normal_radius ? "" : std::string("need fpfh_radius > normal_radius");
          });
  return table;
}

std::unique_ptr<PreparedFrame> SiftFpfhIcp::prepare(const RgbdFrame& frame, const Intrinsics& K,
                                                    StageTimes& times) const {
  auto out = std::make_unique<SiftFpfhIcpFrame>();
  blocks::ColorCloud::Ptr filtered;
  {
    ScopedStage stage(times, "filter");  // module 1
    filtered = blocks::voxel_downsample(blocks::rgbd_to_cloud(frame, K, setting_.pixel_stride, setting_.max_depth),
                                        setting_.voxel_leaf);
  }
  blocks::NormalCloud::Ptr normals;
  {
    ScopedStage stage(times, "normals");  // module 2
    normals = blocks::estimate_normals(filtered, setting_.normal_radius);
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    size_t n = 0;
    for (const auto& nm : *normals)
      if (std::isfinite(nm.normal_x)) {
        const Eigen::Vector3d v(nm.normal_x, nm.normal_y, nm.normal_z);
        scatter += v * v.transpose();
        ++n;
      }
    if (n) out->normal_spread = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter / double(n)).eigenvalues()(1);
  }
  // ICP from the identity (sec. VII's comparison) matches nothing: no keypoints, no descriptors.
  const bool matching = setting_.initial_guess == Setting::InitialGuess::Ransac;
  out->keypoint_cloud.reset(new blocks::ColorCloud);
  if (matching && setting_.keypoints == Setting::Keypoints::Sift3d) {
    ScopedStage stage(times, "sift3d");  // module 3
    out->keypoint_cloud = blocks::Sift3D{setting_.sift}.detect(filtered);
  } else if (matching) {
    ScopedStage stage(times, "sift2d");
    out->keypoint_cloud = image_keypoints(frame, K, setting_.max_depth);
  }
  if (matching && setting_.correspondences == Setting::Correspondences::Fpfh) {
    ScopedStage stage(times, "fpfh");  // module 4
    out->descriptors = blocks::compute_fpfh(out->keypoint_cloud, filtered, normals, setting_.fpfh_radius);
  }
  {
    ScopedStage stage(times, "kdtree");
    out->surface = std::make_unique<blocks::IcpCloud>(blocks::xyz_of(*filtered));
    // ICP's cost is one nearest-neighbour query per source point per iteration: a sparser source
    // (the target keeps every filtered point) buys speed at little accuracy.
    if (setting_.icp_source_voxel > setting_.voxel_leaf)
      out->moving = std::make_unique<blocks::IcpCloud>(
          blocks::xyz_of(*blocks::voxel_downsample(filtered, setting_.icp_source_voxel)));
  }
  out->keypoints = out->keypoint_cloud->size();
  return out;
}

PairResult SiftFpfhIcp::register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const {
  PairResult r;
  // One plane in view leaves ICP two free translations and a free rotation: refuse rather than return
  // an arbitrary slide along the wall.
  constexpr double kMinNormalSpread = 0.01;
  if (std::min(source.normal_spread, target.normal_spread) < kMinNormalSpread) {
    r.failure = "degenerate geometry: the view is a single plane (normal spread " +
                std::to_string(std::min(source.normal_spread, target.normal_spread)) + ")";
    return r;
  }
  Pose guess = Pose::Identity();
  if (setting_.initial_guess == Setting::InitialGuess::Ransac && !ransac_guess(setting_, target, source, ctx, r, guess))
    return r;
  ScopedStage stage(r.times, "icp");  // module 6
  const blocks::IcpCloud& moving = source.moving ? *source.moving : *source.surface;
  const auto icp = blocks::IcpPointToPoint{setting_.icp}.align(moving, *target.surface, guess);
  r.T_target_source = icp.transform;
  r.fitness = icp.rmse;
  r.ok = icp.converged;
  if (!r.ok) r.failure = "ICP did not converge";
  return r;
}

}  // namespace rgbd
