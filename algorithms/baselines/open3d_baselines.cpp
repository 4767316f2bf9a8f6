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
    throw InputError("colour and depth images differ in size (" + frame.rgb_path + ")");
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

std::vector<double> number_list(const std::string& text, const char* what) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      v.push_back(std::stod(item));
    } catch (const std::exception&) {
      throw ConfigError(std::string(what) + ": '" + text + "' is not a comma-separated list of numbers");
    }
  }
  if (v.empty()) throw ConfigError(std::string(what) + ": empty list");
  return v;
}

Pose pose_of(const Eigen::Matrix4d& m) {
  Pose p;
  p.matrix() = m;
  return p;
}

struct RgbdFrameO3d : PreparedFrame {
  o3g::RGBDImage rgbd;
};

struct IcpFrame : PreparedFrame {
  std::vector<std::shared_ptr<o3g::PointCloud>> scales;  ///< one cloud per scale, with normals
};

struct GlobalFrame : PreparedFrame {
  std::shared_ptr<o3g::PointCloud> coarse, fine;
  std::shared_ptr<o3r::Feature> fpfh;
};

}  // namespace

// ---------------------------------------------------------------------------------------------- odometry

std::vector<ParamSpec> Open3dRgbdOdometry::param_specs() {
  using T = ParamSpec::Type;
  const Setting d;
  return {
      {"jacobian", T::String, d.jacobian, "RGBDOdometryJacobianFromHybridTerm or ...FromColorTerm", {"hybrid", "color"}},
      {"iterations", T::String, "20,10,5", "iterations per pyramid level, coarse to fine (OdometryOption's default)"},
      {"depth_diff_max", T::Double, default_string(d.depth_diff_max), "m; larger depth jumps are not correspondences (default)"},
      {"max_depth", T::Double, default_string(d.max_depth), "m (OdometryOption's default)"},
      baselines::prior_spec(),
  };
}

Open3dRgbdOdometry::Open3dRgbdOdometry(const Params& p) {
  quiet_open3d();
  setting_.jacobian = p.get_string("jacobian");
  setting_.iterations.clear();
  for (double v : number_list(p.get_string("iterations"), "open3d_rgbd_odometry: iterations"))
    setting_.iterations.push_back(int(v));
  setting_.depth_diff_max = p.get_double("depth_diff_max");
  setting_.max_depth = p.get_double("max_depth");
  setting_.prior = p.get_string("prior");
}

std::unique_ptr<PreparedFrame> Open3dRgbdOdometry::prepare(const RgbdFrame& frame, const Intrinsics&,
                                                           StageTimes& times) const {
  auto out = std::make_unique<RgbdFrameO3d>();
  ScopedStage stage(times, "convert");
  out->rgbd = to_open3d(frame, setting_.max_depth);
  out->keypoints = size_t(cv::countNonZero(cv::Mat(frame.depth.rows, frame.depth.cols, CV_32FC1, out->rgbd.depth_.data_.data())));
  return out;
}

PairResult Open3dRgbdOdometry::register_pair(const PreparedFrame& target_base, const PreparedFrame& source_base,
                                             const PairContext& ctx) const {
  const auto& target = static_cast<const RgbdFrameO3d&>(target_base);
  const auto& source = static_cast<const RgbdFrameO3d&>(source_base);
  PairResult r;
  const open3d::pipelines::odometry::OdometryOption option(setting_.iterations, setting_.depth_diff_max,
                                                           setting_.min_depth, setting_.max_depth);
  const Eigen::Matrix4d init = baselines::starting_pose(ctx, setting_.prior).matrix();
  ScopedStage stage(r.times, "odometry");
  bool success = false;
  Eigen::Matrix4d T;
  Eigen::Matrix6d information;
  // Open3D returns the transform that moves the source frame's points onto the target: T_target_source.
  if (setting_.jacobian == "color")
    std::tie(success, T, information) = open3d::pipelines::odometry::ComputeRGBDOdometry(
        source.rgbd, target.rgbd, to_open3d(*ctx.intrinsics), init,
        open3d::pipelines::odometry::RGBDOdometryJacobianFromColorTerm(), option);
  else
    std::tie(success, T, information) = open3d::pipelines::odometry::ComputeRGBDOdometry(
        source.rgbd, target.rgbd, to_open3d(*ctx.intrinsics), init,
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

Open3dIcp::Open3dIcp(Setting setting, const char* key) : setting_(std::move(setting)) {
  quiet_open3d();
  if (setting_.scales.empty()) throw ConfigError(std::string("method '") + key + "': no scales");
  for (const Scale& s : setting_.scales)
    if (s.voxel <= 0 || s.max_distance <= 0 || s.iterations < 1)
      throw ConfigError(std::string("method '") + key + "': voxels and distances must be positive, iterations >= 1");
}

std::unique_ptr<PreparedFrame> Open3dIcp::prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const {
  auto out = std::make_unique<IcpFrame>();
  o3g::RGBDImage rgbd;
  {
    ScopedStage stage(times, "convert");
    rgbd = to_open3d(frame, setting_.max_depth);
  }
  ScopedStage stage(times, "cloud_normals");
  for (const Scale& s : setting_.scales)
    out->scales.push_back(cloud_of(rgbd, K, s.voxel, setting_.normal_radius_factor * s.voxel));
  out->keypoints = out->scales.back()->points_.size();
  return out;
}

PairResult Open3dIcp::register_pair(const PreparedFrame& target_base, const PreparedFrame& source_base,
                                    const PairContext& ctx) const {
  const auto& target = static_cast<const IcpFrame&>(target_base);
  const auto& source = static_cast<const IcpFrame&>(source_base);
  PairResult r;
  Eigen::Matrix4d T = baselines::starting_pose(ctx, setting_.prior).matrix();
  ScopedStage stage(r.times, setting_.colored ? "colored_icp" : "icp");
  o3r::RegistrationResult res;
  for (size_t i = 0; i < setting_.scales.size(); ++i) {
    const Scale& s = setting_.scales[i];
    const o3g::PointCloud& src = *source.scales[i];
    const o3g::PointCloud& dst = *target.scales[i];
    if (src.points_.size() < 3 || dst.points_.size() < 3) {
      r.failure = "too few points with valid depth at the " + std::to_string(s.voxel) + " m scale";
      return r;
    }
    const o3r::ICPConvergenceCriteria criteria(1e-6, 1e-6, s.iterations);
    res = setting_.colored
              ? o3r::RegistrationColoredICP(src, dst, s.max_distance, T,
                                            o3r::TransformationEstimationForColoredICP(setting_.lambda_geometric), criteria)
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

std::vector<ParamSpec> Open3dIcpPointToPlane::param_specs() {
  using T = ParamSpec::Type;
  return {
      {"voxel", T::Double, "0.02", "voxel down-sampling (m), as the PCL baselines"},
      {"max_correspondence_distance", T::Double, "0.05", "ICP pairing distance (m), as the PCL baselines"},
      {"max_iterations", T::Int, "30", "ICPConvergenceCriteria's default"},
      {"max_depth", T::Double, "4", "drop depth beyond this (m)"},
      baselines::prior_spec(),
  };
}

namespace {
Open3dIcp::Setting point_to_plane_setting(const Params& p) {
  Open3dIcp::Setting s;
  s.scales = {{p.get_double("voxel"), p.get_double("max_correspondence_distance"), p.get_int("max_iterations")}};
  s.max_depth = p.get_double("max_depth");
  s.prior = p.get_string("prior");
  return s;
}

Open3dIcp::Setting colored_setting(const Params& p) {
  Open3dIcp::Setting s;
  s.colored = true;
  const auto voxels = number_list(p.get_string("voxels"), "open3d_colored_icp: voxels");
  const auto iterations = number_list(p.get_string("iterations"), "open3d_colored_icp: iterations");
  if (voxels.size() != iterations.size())
    throw ConfigError("method 'open3d_colored_icp': voxels and iterations need one entry per scale");
  // The tutorial pairs each scale's voxel radius with an equal correspondence distance.
  for (size_t i = 0; i < voxels.size(); ++i) s.scales.push_back({voxels[i], voxels[i], int(iterations[i])});
  s.lambda_geometric = p.get_double("lambda_geometric");
  s.max_depth = p.get_double("max_depth");
  s.prior = p.get_string("prior");
  return s;
}
}  // namespace

Open3dIcpPointToPlane::Open3dIcpPointToPlane(const Params& p) : Open3dIcp(point_to_plane_setting(p), kKey) {}

std::vector<ParamSpec> Open3dColoredIcp::param_specs() {
  using T = ParamSpec::Type;
  return {
      {"voxels", T::String, "0.04,0.02,0.01", "voxel radius per scale, coarse to fine (m); the correspondence distance "
                                             "equals it (colored_pointcloud_registration tutorial)"},
      {"iterations", T::String, "50,30,14", "iterations per scale (the tutorial's)"},
      {"lambda_geometric", T::Double, "0.968", "weight of the geometric term (Park 2017; Open3D's default)"},
      {"max_depth", T::Double, "4", "drop depth beyond this (m)"},
      baselines::prior_spec(),
  };
}

Open3dColoredIcp::Open3dColoredIcp(const Params& p) : Open3dIcp(colored_setting(p), kKey) {}

// ----------------------------------------------------------------------------------------------- global

Open3dGlobal::Open3dGlobal(Setting setting, const char* key) : setting_(std::move(setting)) {
  quiet_open3d();
  if (setting_.voxel <= 0 || setting_.refine_voxel <= 0 || setting_.fpfh_radius <= 0)
    throw ConfigError(std::string("method '") + key + "': voxel sizes and radii must be positive");
}

std::unique_ptr<PreparedFrame> Open3dGlobal::prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const {
  auto out = std::make_unique<GlobalFrame>();
  o3g::RGBDImage rgbd;
  {
    ScopedStage stage(times, "convert");
    rgbd = to_open3d(frame, setting_.max_depth);
  }
  {
    ScopedStage stage(times, "cloud_normals");
    out->coarse = cloud_of(rgbd, K, setting_.voxel, setting_.normal_radius);
    if (!setting_.fgr) out->fine = cloud_of(rgbd, K, setting_.refine_voxel, 2 * setting_.refine_voxel);
  }
  if (out->coarse->points_.size() >= 3) {  // an empty cloud has no normals, and Open3D throws on that
    ScopedStage stage(times, "fpfh");
    out->fpfh = o3r::ComputeFPFHFeature(*out->coarse, o3g::KDTreeSearchParamHybrid(setting_.fpfh_radius, 100));
  }
  out->keypoints = out->coarse->points_.size();
  return out;
}

PairResult Open3dGlobal::register_pair(const PreparedFrame& target_base, const PreparedFrame& source_base,
                                       const PairContext& ctx) const {
  const auto& target = static_cast<const GlobalFrame&>(target_base);
  const auto& source = static_cast<const GlobalFrame&>(source_base);
  PairResult r;
  if (source.coarse->points_.size() < 3 || target.coarse->points_.size() < 3) {
    r.failure = "too few points with valid depth";
    return r;
  }
  r.matches = int(source.coarse->points_.size());
  // Sequential pairs (see the header), so this reseed makes the pair's draws a function of its seed.
  open3d::utility::random::Seed(int(ctx.seed & 0x7fffffff));
  o3r::RegistrationResult res;
  if (setting_.fgr) {
    ScopedStage stage(r.times, "fgr");
    o3r::FastGlobalRegistrationOption option;
    option.maximum_correspondence_distance_ = setting_.fgr_distance;
    res = o3r::FastGlobalRegistrationBasedOnFeatureMatching(*source.coarse, *target.coarse, *source.fpfh, *target.fpfh, option);
    // FGR reports no inliers of its own: count them at its correspondence distance, as RANSAC does.
    res = o3r::EvaluateRegistration(*source.coarse, *target.coarse, setting_.fgr_distance, res.transformation_);
  } else {
    {
      ScopedStage stage(r.times, "ransac");
      const o3r::CorrespondenceCheckerBasedOnEdgeLength edge(setting_.edge_length_ratio);
      const o3r::CorrespondenceCheckerBasedOnDistance distance(setting_.ransac_distance);
      res = o3r::RegistrationRANSACBasedOnFeatureMatching(
          *source.coarse, *target.coarse, *source.fpfh, *target.fpfh, setting_.mutual_filter, setting_.ransac_distance,
          o3r::TransformationEstimationPointToPoint(false), 3, {edge, distance},
          o3r::RANSACConvergenceCriteria(setting_.ransac_iterations, setting_.ransac_confidence));
    }
    r.counts.emplace_back("ransac_inliers", double(res.correspondence_set_.size()));
    ScopedStage stage(r.times, "icp");
    res = o3r::RegistrationICP(*source.fine, *target.fine, setting_.refine_distance, res.transformation_,
                               o3r::TransformationEstimationPointToPlane());
  }
  r.T_target_source = pose_of(res.transformation_);
  r.inliers = int(res.correspondence_set_.size());
  r.fitness = res.inlier_rmse_;
  r.ok = r.inliers >= 3;
  if (!r.ok) r.failure = "global registration found fewer than 3 inliers";
  return r;
}

namespace {
Open3dGlobal::Setting global_setting(const Params& p, bool fgr) {
  Open3dGlobal::Setting s;
  s.fgr = fgr;
  s.voxel = p.get_double("voxel");
  s.normal_radius = 2 * s.voxel;
  s.fpfh_radius = 5 * s.voxel;
  s.max_depth = p.get_double("max_depth");
  if (fgr) {
    s.fgr_distance = 0.5 * s.voxel;
  } else {
    s.ransac_distance = 1.5 * s.voxel;
    s.ransac_iterations = p.get_int("ransac_iterations");
    s.ransac_confidence = p.get_double("ransac_confidence");
    s.refine_voxel = p.get_double("refine_voxel");
    s.refine_distance = 0.4 * s.voxel;
  }
  return s;
}

std::vector<ParamSpec> global_specs(bool fgr) {
  using T = ParamSpec::Type;
  std::vector<ParamSpec> s = {
      {"voxel", T::Double, "0.05", fgr ? "voxel of the FPFH cloud (m); normals 2x, FPFH 5x, FGR distance 0.5x it (tutorial)"
                                       : "voxel of the FPFH cloud (m); normals 2x, FPFH 5x, RANSAC distance 1.5x, ICP "
                                         "distance 0.4x it (global_registration tutorial)"},
      {"max_depth", T::Double, "4", "drop depth beyond this (m)"},
  };
  if (!fgr) {
    s.push_back({"ransac_iterations", T::Int, "100000", "RANSACConvergenceCriteria (tutorial)"});
    s.push_back({"ransac_confidence", T::Double, "0.999", "RANSACConvergenceCriteria (tutorial)"});
    s.push_back({"refine_voxel", T::Double, "0.02", "voxel of the ICP refinement cloud (m)"});
  }
  return s;
}
}  // namespace

std::vector<ParamSpec> Open3dFpfhRansacIcp::param_specs() { return global_specs(false); }
Open3dFpfhRansacIcp::Open3dFpfhRansacIcp(const Params& p) : Open3dGlobal(global_setting(p, false), kKey) {}
std::vector<ParamSpec> Open3dFgr::param_specs() { return global_specs(true); }
Open3dFgr::Open3dFgr(const Params& p) : Open3dGlobal(global_setting(p, true), kKey) {}

}  // namespace rgbd
