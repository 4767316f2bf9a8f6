#include "algorithms/baselines/pcl_baselines.hpp"

#include <cmath>

#include "algorithms/blocks/features/normals.hpp"
#include "algorithms/blocks/filters/voxel_grid.hpp"
#include "algorithms/blocks/points/pcl_cloud.hpp"
#include "harness/core/error.hpp"

namespace rgbd {
namespace {

using Algorithm = PclLocalRegistration::Algorithm;

const char* key_of(Algorithm a) {
  switch (a) {
    case Algorithm::IcpPointToPoint:
      return PclIcpPointToPoint::kKey;
    case Algorithm::IcpPointToPlane:
      return PclIcpPointToPlane::kKey;
    case Algorithm::Gicp:
      return PclGicp::kKey;
    case Algorithm::Ndt:
      return PclNdt::kKey;
  }
  return "?";
}

}  // namespace

const ParamTable<PclLocalRegistration::Setting>& PclLocalRegistration::parameters_of(Algorithm a) {
  auto make = [](Algorithm a) {
    ParamTable<Setting> t(key_of(a));
    t.add("pixel_stride", RGBD_FIELD(pixel_stride), "every n-th depth pixel before the voxel grid", tuned::kDesign,
          Range::at_least(1))
        .add("max_depth", RGBD_FIELD(max_depth), "drop depth beyond this (m; Open3D OdometryOption's default)",
             tuned::kLibrary, Range::above(0))
        .add("voxel", RGBD_FIELD(voxel), "voxel-grid leaf of both clouds (m)", tuned::kDesign, Range::above(0));
    baselines::add_prior(t);
    if (a != Algorithm::Ndt) {
      t.add("max_correspondence_distance", RGBD_FIELD(max_correspondence_distance),
            "ICP pairing distance (m); also the inlier distance reported", tuned::kDesign, Range::above(0))
          .add("max_iterations", RGBD_FIELD(max_iterations), "ICP iterations (PCL's criteria also stop it)",
               tuned::kDesign, Range::at_least(0));
    }
    if (a == Algorithm::IcpPointToPlane)
      t.add("normal_radius", RGBD_FIELD(normal_radius), "PCA normal radius (m)", tuned::kDesign, Range::above(0));
    if (a == Algorithm::Gicp)
      t.add("covariance_neighbours", RGBD_FIELD(covariance_neighbours),
            "k nearest neighbours per point covariance (Segal 2009 sec. III.B; PCL's default)", tuned::kLibrary,
            Range::at_least(3));
    if (a == Algorithm::Ndt) {
      t.add("ndt_resolution", RGBD_FIELD(ndt.resolution),
            "NDT cell side (m); surf_ndt's tuned value (PCL's tutorial uses 1 m for laser scans)", tuned::kTuneSplit,
            Range::above(0))
          .add("ndt_step_size", RGBD_FIELD(ndt.step_size), "More-Thuente maximum step (m); surf_ndt's tuned value",
               tuned::kTuneSplit, Range::above(0))
          .add("ndt_epsilon", RGBD_FIELD(ndt.transformation_epsilon),
               "convergence: transform change below this; surf_ndt's tuned value", tuned::kTuneSplit, Range::above(0))
          .add("ndt_iterations", RGBD_FIELD(ndt.max_iterations), "iteration cap (PCL's default)", tuned::kLibrary,
               Range::at_least(0));
    }
    return t;
  };
  static const ParamTable<Setting> tables[] = {make(Algorithm::IcpPointToPoint), make(Algorithm::IcpPointToPlane),
                                               make(Algorithm::Gicp), make(Algorithm::Ndt)};
  return tables[int(a)];
}

PclLocalRegistration::PclLocalRegistration(Algorithm algorithm, Setting setting)
    : algorithm_(algorithm), setting_(parameters_of(algorithm).validated(std::move(setting))) {}

std::unique_ptr<PreparedFrame> PclLocalRegistration::prepare(const RgbdFrame& frame, const Intrinsics& K,
                                                             StageTimes& times) const {
  auto out = std::make_unique<PclFrame>();
  blocks::ColorCloud::Ptr cloud;
  {
    ScopedStage stage(times, "cloud");
    cloud = blocks::voxel_downsample(blocks::rgbd_to_cloud(frame, K, setting_.pixel_stride, setting_.max_depth),
                                     setting_.voxel);
  }
  std::vector<Eigen::Vector3f> points = blocks::xyz_of(*cloud);
  if (algorithm_ == Algorithm::IcpPointToPlane) {
    std::vector<Eigen::Vector3f> kept, normals;
    {
      ScopedStage stage(times, "normals");
      const auto n = blocks::estimate_normals(cloud, setting_.normal_radius);
      for (size_t i = 0; i < points.size(); ++i) {
        const auto& q = (*n)[i];
        if (!std::isfinite(q.normal_x)) continue;  // isolated point: no plane, no residual
        kept.push_back(points[i]);
        normals.emplace_back(q.normal_x, q.normal_y, q.normal_z);
      }
    }
    ScopedStage stage(times, "kdtree");
    out->oriented = std::make_unique<blocks::OrientedCloud>(kept, normals);
  } else if (algorithm_ == Algorithm::Ndt) {
    out->points = std::move(points);
  } else {
    ScopedStage stage(times, "kdtree");
    out->cloud = std::make_unique<blocks::IcpCloud>(points);
  }
  out->keypoints = out->size();
  return out;
}

PairResult PclLocalRegistration::register_frames(const Frame& target, const Frame& source,
                                                 const PairContext& ctx) const {
  PairResult r;
  if (source.size() < 3 || target.size() < 3) {
    r.failure = "too few points with valid depth (" + std::to_string(source.size()) + " source, " +
                std::to_string(target.size()) + " target)";
    return r;
  }
  const Pose guess = baselines::starting_pose(ctx, setting_.prior);
  r.matches = int(source.size());
  blocks::LocalRegistrationSetting local;
  local.max_correspondence_distance = setting_.max_correspondence_distance;
  local.max_iterations = setting_.max_iterations;
  blocks::LocalRegistrationResult a;
  if (algorithm_ == Algorithm::Ndt) {
    ScopedStage stage(r.times, "ndt");
    const auto n = blocks::NdtRefine{setting_.ndt}.align(source.points, target.points, guess);
    a.transform = n.transform, a.converged = n.converged, a.rmse = std::sqrt(n.fitness);
    r.counts.emplace_back("ndt_iterations", n.iterations);
  } else if (algorithm_ == Algorithm::IcpPointToPlane) {
    ScopedStage stage(r.times, "icp");
    a = blocks::IcpPointToPlane{local}.align(*source.oriented, *target.oriented, guess);
  } else if (algorithm_ == Algorithm::Gicp) {
    ScopedStage stage(r.times, "gicp");
    blocks::Gicp gicp;
    static_cast<blocks::LocalRegistrationSetting&>(gicp.setting) = local;
    gicp.setting.covariance_neighbours = setting_.covariance_neighbours;
    a = gicp.align(*source.cloud, *target.cloud, guess);
  } else {
    ScopedStage stage(r.times, "icp");
    a = blocks::IcpPointToPoint{local}.align(*source.cloud, *target.cloud, guess);
  }
  r.T_target_source = a.transform, r.inliers = a.inliers, r.fitness = a.rmse;
  // PCL's hasConverged() is reported, not trusted: the harness judges every pair against ground truth.
  r.ok = true;
  r.counts.emplace_back("library_converged", a.converged ? 1 : 0);
  return r;
}

}  // namespace rgbd
