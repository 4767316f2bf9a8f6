#include "algorithms/baselines/open3d_baselines.hpp"

#include <cmath>
#include <sstream>
#include <tuple>

#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/KDTreeSearchParam.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/pipelines/odometry/Odometry.h>
#include <open3d/pipelines/registration/ColoredICP.h>
#include <open3d/pipelines/registration/CorrespondenceChecker.h>
#include <open3d/pipelines/registration/FastGlobalRegistration.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/pipelines/registration/TransformationEstimation.h>
#include <open3d/utility/Logging.h>
#include <open3d/utility/Random.h>
#include <opencv2/imgproc.hpp>

#include "algorithms/baselines/starting_pose.hpp"
#include "harness/core/error.hpp"

namespace rgbd {
namespace {

namespace o3g = open3d::geometry;
namespace o3r = open3d::pipelines::registration;

/// Open3D speaks on stdout for every pair (warnings about few correspondences): errors only.
void quiet_open3d() { open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error); }

open3d::camera::PinholeCameraIntrinsic to_open3d(const Intrinsics& K) {
  return open3d::camera::PinholeCameraIntrinsic(K.width, K.height, K.fx, K.fy, K.cx, K.cy);
}

/// The frame as Open3D's RGBDImage, in the form CreateFromColorAndDepth(..., convert_rgb_to_intensity)
/// gives: float intensity in [0, 1] and float depth in metres, 0 beyond max_depth. One copy into Open3D's
/// own buffers, made once per frame in the per-frame step.
o3g::RGBDImage to_open3d(const RgbdFrame& frame, double max_depth) {
  o3g::RGBDImage rgbd;
  const int w = frame.bgr.cols, h = frame.bgr.rows;
  if (frame.depth.cols != w || frame.depth.rows != h)
    throw InputError("colour and depth images differ in size (" + std::to_string(w) + "x" + std::to_string(h) + " vs " +
                     std::to_string(frame.depth.cols) + "x" + std::to_string(frame.depth.rows) + ")");
  rgbd.color_.Prepare(w, h, 1, 4);
  rgbd.depth_.Prepare(w, h, 1, 4);
  cv::Mat grey;
  cv::cvtColor(frame.bgr, grey, cv::COLOR_BGR2GRAY);
  cv::Mat intensity(h, w, CV_32FC1, rgbd.color_.data_.data());
  grey.convertTo(intensity, CV_32F, 1.0 / 255.0);
  cv::Mat depth(h, w, CV_32FC1, rgbd.depth_.data_.data());
  for (int v = 0; v < h; ++v) {
    const float* in = frame.depth.ptr<float>(v);
    float* out = depth.ptr<float>(v);
    for (int u = 0; u < w; ++u) out[u] = (std::isfinite(in[u]) && in[u] > 0.f && in[u] <= max_depth) ? in[u] : 0.f;
  }
  return rgbd;
}

std::shared_ptr<o3g::PointCloud> cloud_of(const o3g::RGBDImage& rgbd, const Intrinsics& K, double voxel,
                                          double normal_radius) {
  auto full = o3g::PointCloud::CreateFromRGBDImage(rgbd, to_open3d(K));
  auto down = full->VoxelDownSample(voxel);
  down->EstimateNormals(o3g::KDTreeSearchParamHybrid(normal_radius, 30));
  return down;
}

Pose pose_of(const Eigen::Matrix4d& m) {
  Pose p;
  p.matrix() = m;
  return p;
}

}  // namespace

// ---------------------------------------------------------------------------------------------- odometry

const ParamTable<Open3dRgbdOdometry::Setting>& Open3dRgbdOdometry::parameters() {
  using J = Setting::Jacobian;
  static const auto table = [] {
    ParamTable<Setting> t(kKey);
    t.choice("jacobian", RGBD_FIELD(jacobian), {{"hybrid", J::Hybrid}, {"color", J::Color}},
             "RGBDOdometryJacobianFromHybridTerm or ...FromColorTerm", tuned::kLibrary)
        .add("iterations", RGBD_FIELD(iterations),
             "iterations per pyramid level, coarse to fine (OdometryOption's default)", tuned::kLibrary,
             Range::at_least(0))
        .add("depth_diff_max", RGBD_FIELD(depth_diff_max), "m; larger depth jumps are not correspondences (default)",
             tuned::kLibrary, Range::above(0))
        .add("max_depth", RGBD_FIELD(max_depth), "m (OdometryOption's default)", tuned::kLibrary, Range::above(0));
    return baselines::add_prior(t);
  }();
  return table;
}

Open3dRgbdOdometry::Open3dRgbdOdometry(Setting setting) : setting_(parameters().validated(std::move(setting))) {
  quiet_open3d();
}

std::unique_ptr<PreparedFrame> Open3dRgbdOdometry::prepare(const RgbdFrame& frame, const Intrinsics&,
                                                           StageTimes& times) const {
  auto out = std::make_unique<Open3dRgbdFrame>();
  ScopedStage stage(times, "convert");
  out->rgbd = std::make_shared<o3g::RGBDImage>(to_open3d(frame, setting_.max_depth));
  const cv::Mat depth(frame.depth.rows, frame.depth.cols, CV_32FC1, out->rgbd->depth_.data_.data());
  out->keypoints = size_t(cv::countNonZero(depth));
  return out;
}

PairResult Open3dRgbdOdometry::register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const {
  PairResult r;
  const open3d::pipelines::odometry::OdometryOption option(setting_.iterations, setting_.depth_diff_max,
                                                           setting_.min_depth, setting_.max_depth);
  const Eigen::Matrix4d init = baselines::starting_pose(ctx, setting_.prior).matrix();
  ScopedStage stage(r.times, "odometry");
  bool success = false;
  Eigen::Matrix4d T;
  Eigen::Matrix6d information;
  // Open3D returns the transform that moves the source frame's points onto the target: T_target_source.
  if (setting_.jacobian == Setting::Jacobian::Color)
    std::tie(success, T, information) = open3d::pipelines::odometry::ComputeRGBDOdometry(
        *source.rgbd, *target.rgbd, to_open3d(*ctx.intrinsics), init,
        open3d::pipelines::odometry::RGBDOdometryJacobianFromColorTerm(), option);
  else
    std::tie(success, T, information) = open3d::pipelines::odometry::ComputeRGBDOdometry(
        *source.rgbd, *target.rgbd, to_open3d(*ctx.intrinsics), init,
        open3d::pipelines::odometry::RGBDOdometryJacobianFromHybridTerm(), option);
  // Open3D's success flag is kept as the method's own verdict; the harness still judges against ground
  // truth (it reported success on pairs 5 cm off here).
  r.ok = success;
  if (!success) r.failure = "Open3D odometry reported failure";
  r.T_target_source = pose_of(T);
  // The information matrix is built from point-to-point Jacobians [-[p]x | I], so its translation block
  // is N * I: (5, 5) counts the correspondences.
  r.inliers = int(information(5, 5));
  return r;
}

// --------------------------------------------------------------------------------------------------- ICP

// The variants' parameter tables check their Settings; a Config is built only from a checked Setting.
Open3dIcp::Open3dIcp(Config config) : config_(std::move(config)) { quiet_open3d(); }

std::unique_ptr<PreparedFrame> Open3dIcp::prepare(const RgbdFrame& frame, const Intrinsics& K,
                                                  StageTimes& times) const {
  auto out = std::make_unique<Open3dIcpFrame>();
  o3g::RGBDImage rgbd;
  {
    ScopedStage stage(times, "convert");
    rgbd = to_open3d(frame, config_.max_depth);
  }
  ScopedStage stage(times, "cloud_normals");
  for (const Scale& s : config_.scales)
    out->scales.push_back(cloud_of(rgbd, K, s.voxel, config_.normal_radius_factor * s.voxel));
  out->keypoints = out->scales.back()->points_.size();
  return out;
}

PairResult Open3dIcp::register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const {
  PairResult r;
  Eigen::Matrix4d T = baselines::starting_pose(ctx, config_.prior).matrix();
  ScopedStage stage(r.times, config_.colored ? "colored_icp" : "icp");
  o3r::RegistrationResult res;
  for (size_t i = 0; i < config_.scales.size(); ++i) {
    const Scale& s = config_.scales[i];
    const o3g::PointCloud& src = *source.scales[i];
    const o3g::PointCloud& dst = *target.scales[i];
    if (src.points_.size() < 3 || dst.points_.size() < 3) {
      r.failure = "too few points with valid depth at the " + std::to_string(s.voxel) + " m scale";
      return r;
    }
    const o3r::ICPConvergenceCriteria criteria(1e-6, 1e-6, s.iterations);
    res =
        config_.colored
            ? o3r::RegistrationColoredICP(src, dst, s.max_distance, T,
                                          o3r::TransformationEstimationForColoredICP(config_.lambda_geometric),
                                          criteria)
            : o3r::RegistrationICP(src, dst, s.max_distance, T, o3r::TransformationEstimationPointToPlane(), criteria);
    T = res.transformation_;
  }
  r.T_target_source = pose_of(T);
  r.matches = int(source.scales.back()->points_.size());
  r.inliers = int(res.correspondence_set_.size());
  r.fitness = res.inlier_rmse_;
  r.ok = r.inliers >= 3;
  if (!r.ok) r.failure = "ICP found fewer than 3 correspondences";
  return r;
}

const ParamTable<Open3dIcpPointToPlane::Setting>& Open3dIcpPointToPlane::parameters() {
  static const auto table = [] {
    ParamTable<Setting> t(kKey);
    t.add("voxel", RGBD_FIELD(voxel), "voxel down-sampling (m), as the PCL baselines", tuned::kDesign, Range::above(0))
        .add("max_correspondence_distance", RGBD_FIELD(max_correspondence_distance),
             "ICP pairing distance (m), as the PCL baselines", tuned::kDesign, Range::above(0))
        .add("max_iterations", RGBD_FIELD(max_iterations), "ICPConvergenceCriteria's default", tuned::kLibrary,
             Range::at_least(1))
        .add("max_depth", RGBD_FIELD(max_depth), "drop depth beyond this (m)", tuned::kLibrary, Range::above(0));
    return baselines::add_prior(t);
  }();
  return table;
}

namespace {
Open3dIcp::Config point_to_plane_config(const Open3dIcpPointToPlane::Setting& s) {
  Open3dIcp::Config c;
  c.scales = {{s.voxel, s.max_correspondence_distance, s.max_iterations}};
  c.max_depth = s.max_depth;
  c.prior = s.prior;
  return c;
}

Open3dIcp::Config colored_config(const Open3dColoredIcp::Setting& s) {
  Open3dIcp::Config c;
  c.colored = true;
  // The tutorial pairs each scale's voxel radius with an equal correspondence distance.
  for (size_t i = 0; i < s.voxels.size(); ++i) c.scales.push_back({s.voxels[i], s.voxels[i], s.iterations[i]});
  c.lambda_geometric = s.lambda_geometric;
  c.max_depth = s.max_depth;
  c.prior = s.prior;
  return c;
}
}  // namespace

Open3dIcpPointToPlane::Open3dIcpPointToPlane(Setting setting)
    : Open3dIcp(point_to_plane_config(parameters().validated(std::move(setting)))) {}

const ParamTable<Open3dColoredIcp::Setting>& Open3dColoredIcp::parameters() {
  static const auto table = [] {
    ParamTable<Setting> t(kKey);
    t.add("voxels", RGBD_FIELD(voxels),
          "voxel radius per scale, coarse to fine (m); the correspondence distance equals it "
          "(colored_pointcloud_registration tutorial)",
          tuned::kLibrary, Range::above(0))
        .add("iterations", RGBD_FIELD(iterations), "iterations per scale (the tutorial's)", tuned::kLibrary,
             Range::at_least(1))
        .add("lambda_geometric", RGBD_FIELD(lambda_geometric),
             "weight of the geometric term (Park 2017; Open3D's default)", tuned::kLibrary, Range::in(0, 1))
        .add("max_depth", RGBD_FIELD(max_depth), "drop depth beyond this (m)", tuned::kLibrary, Range::above(0))
        .rule([](const Setting& s) {
          return s.voxels.size() == s.iterations.size() ? std::string()
                                                        : "voxels and iterations need one entry per scale";
        });
    return baselines::add_prior(t);
  }();
  return table;
}

Open3dColoredIcp::Open3dColoredIcp(Setting setting)
    : Open3dIcp(colored_config(parameters().validated(std::move(setting)))) {}

// ----------------------------------------------------------------------------------------------- global

Open3dGlobal::Open3dGlobal(Config config) : config_(std::move(config)) { quiet_open3d(); }

std::unique_ptr<PreparedFrame> Open3dGlobal::prepare(const RgbdFrame& frame, const Intrinsics& K,
                                                     StageTimes& times) const {
  auto out = std::make_unique<Open3dGlobalFrame>();
  o3g::RGBDImage rgbd;
  {
    ScopedStage stage(times, "convert");
    rgbd = to_open3d(frame, config_.max_depth);
  }
  {
    ScopedStage stage(times, "cloud_normals");
    out->coarse = cloud_of(rgbd, K, config_.voxel, config_.normal_radius);
    if (!config_.fgr) out->fine = cloud_of(rgbd, K, config_.refine_voxel, 2 * config_.refine_voxel);
  }
  if (out->coarse->points_.size() >= 3) {  // an empty cloud has no normals, and Open3D throws on that
    ScopedStage stage(times, "fpfh");
    out->fpfh = o3r::ComputeFPFHFeature(*out->coarse, o3g::KDTreeSearchParamHybrid(config_.fpfh_radius, 100));
  }
  out->keypoints = out->coarse->points_.size();
  return out;
}

PairResult Open3dGlobal::register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const {
  PairResult r;
  if (source.coarse->points_.size() < 3 || target.coarse->points_.size() < 3) {
    r.failure = "too few points with valid depth";
    return r;
  }
  r.matches = int(source.coarse->points_.size());
  // Sequential pairs (see the header), so this reseed makes the pair's draws a function of its seed.
  open3d::utility::random::Seed(int(ctx.seed & 0x7fffffff));
  o3r::RegistrationResult res;
  if (config_.fgr) {
    ScopedStage stage(r.times, "fgr");
    o3r::FastGlobalRegistrationOption option;
    option.maximum_correspondence_distance_ = config_.fgr_distance;
    res = o3r::FastGlobalRegistrationBasedOnFeatureMatching(*source.coarse, *target.coarse, *source.fpfh, *target.fpfh,
                                                            option);
    // FGR reports no inliers of its own: count them at its correspondence distance, as RANSAC does.
    res = o3r::EvaluateRegistration(*source.coarse, *target.coarse, config_.fgr_distance, res.transformation_);
  } else {
    {
      ScopedStage stage(r.times, "ransac");
      const o3r::CorrespondenceCheckerBasedOnEdgeLength edge(config_.edge_length_ratio);
      const o3r::CorrespondenceCheckerBasedOnDistance distance(config_.ransac_distance);
      res = o3r::RegistrationRANSACBasedOnFeatureMatching(
          *source.coarse, *target.coarse, *source.fpfh, *target.fpfh, config_.mutual_filter, config_.ransac_distance,
          o3r::TransformationEstimationPointToPoint(false), 3, {edge, distance},
          o3r::RANSACConvergenceCriteria(config_.ransac_iterations, config_.ransac_confidence));
    }
    r.counts.emplace_back("ransac_inliers", double(res.correspondence_set_.size()));
    ScopedStage stage(r.times, "icp");
    res = o3r::RegistrationICP(*source.fine, *target.fine, config_.refine_distance, res.transformation_,
                               o3r::TransformationEstimationPointToPlane());
  }
  r.T_target_source = pose_of(res.transformation_);
  r.inliers = int(res.correspondence_set_.size());
  r.fitness = res.inlier_rmse_;
  r.ok = r.inliers >= 3;
  if (!r.ok) r.failure = "global registration found fewer than 3 inliers";
  return r;
}

// The global_registration / FGR tutorials derive every radius from the one voxel size.
const ParamTable<Open3dFpfhRansacIcp::Setting>& Open3dFpfhRansacIcp::parameters() {
  static const auto table =
      ParamTable<Setting>(kKey)
          .add("voxel", RGBD_FIELD(voxel),
               "voxel of the FPFH cloud (m); normals 2x, FPFH 5x, RANSAC distance 1.5x, ICP distance 0.4x it "
               "(global_registration tutorial)",
               tuned::kLibrary, Range::above(0))
          .add("max_depth", RGBD_FIELD(max_depth), "drop depth beyond this (m)", tuned::kLibrary, Range::above(0))
          .add("ransac_iterations", RGBD_FIELD(ransac_iterations), "RANSACConvergenceCriteria (tutorial)",
               tuned::kLibrary, Range::at_least(1))
          .add("ransac_confidence", RGBD_FIELD(ransac_confidence), "RANSACConvergenceCriteria (tutorial)",
               tuned::kLibrary, Range::in(0, 1))
          .add("refine_voxel", RGBD_FIELD(refine_voxel), "voxel of the ICP refinement cloud (m)", tuned::kDesign,
               Range::above(0));
  return table;
}

namespace {
Open3dGlobal::Config ransac_config(const Open3dFpfhRansacIcp::Setting& s) {
  Open3dGlobal::Config c;
  c.voxel = s.voxel;
  c.normal_radius = 2 * s.voxel;
  c.fpfh_radius = 5 * s.voxel;
  c.max_depth = s.max_depth;
  c.ransac_distance = 1.5 * s.voxel;
  c.ransac_iterations = s.ransac_iterations;
  c.ransac_confidence = s.ransac_confidence;
  c.refine_voxel = s.refine_voxel;
  c.refine_distance = 0.4 * s.voxel;
  return c;
}

Open3dGlobal::Config fgr_config(const Open3dFgr::Setting& s) {
  Open3dGlobal::Config c;
  c.fgr = true;
  c.voxel = s.voxel;
  c.normal_radius = 2 * s.voxel;
  c.fpfh_radius = 5 * s.voxel;
  c.max_depth = s.max_depth;
  c.fgr_distance = 0.5 * s.voxel;
  return c;
}
}  // namespace

Open3dFpfhRansacIcp::Open3dFpfhRansacIcp(Setting setting)
    : Open3dGlobal(ransac_config(parameters().validated(std::move(setting)))) {}

const ParamTable<Open3dFgr::Setting>& Open3dFgr::parameters() {
  static const auto table =
      ParamTable<Setting>(kKey)
          .add("voxel", RGBD_FIELD(voxel),
               "voxel of the FPFH cloud (m); normals 2x, FPFH 5x, FGR distance 0.5x it (tutorial)", tuned::kLibrary,
               Range::above(0))
          .add("max_depth", RGBD_FIELD(max_depth), "drop depth beyond this (m)", tuned::kLibrary, Range::above(0));
  return table;
}

Open3dFgr::Open3dFgr(Setting setting) : Open3dGlobal(fgr_config(parameters().validated(std::move(setting)))) {}

}  // namespace rgbd
