// Point-to-plane ICP (Chen & Medioni, IVC 1992) as an out-of-tree plug-in: a frame becomes a voxel-
// filtered cloud with normals and a kd-tree (prepare), a pair is one point-to-plane ICP from the
// harness's initial guess or the identity (register_pair). Built only from the installed package's
// blocks, and exported with one macro.
#include <cmath>

#include <algorithms/blocks/features/normals.hpp>
#include <algorithms/blocks/filters/voxel_grid.hpp>
#include <algorithms/blocks/points/pcl_cloud.hpp>
#include <algorithms/blocks/refine/icp_point_to_plane.hpp>
#include <harness/method/plugin/export.hpp>

namespace {

using namespace rgbd;

struct OrientedFrame : PreparedFrame {
  std::unique_ptr<blocks::OrientedCloud> cloud;
};

class PluginPointToPlaneIcp final : public RegistrationMethod {
 public:
  static constexpr const char* kKey = "plugin_point_to_plane_icp";
  static constexpr const char* kSummary = "example plug-in: point-to-plane ICP on a voxel-filtered cloud";
  static constexpr const char* kPaper = "Chen & Medioni, IVC 1992 (examples/plugin_icp)";
  struct Setting {
    int pixel_stride = 2;
    double voxel = 0.02, normal_radius = 0.05, max_depth = 4.0;
    blocks::LocalRegistrationSetting icp;
  };
  static const ParamTable<Setting>& parameters() {
    static const auto table =
        ParamTable<Setting>(kKey)
            .add("pixel_stride", RGBD_FIELD(pixel_stride), "use every n-th pixel", tuned::kDesign, Range::at_least(1))
            .add("voxel", RGBD_FIELD(voxel), "voxel grid leaf (m)", tuned::kDesign, Range::above(0))
            .add("normal_radius", RGBD_FIELD(normal_radius), "normal estimation radius (m)", tuned::kDesign,
                 Range::above(0))
            .add("max_depth", RGBD_FIELD(max_depth), "ignore depth beyond this (m)", tuned::kDesign, Range::above(0))
            .add("max_correspondence_distance", RGBD_FIELD(icp.max_correspondence_distance), "ICP pairing distance (m)",
                 tuned::kDesign, Range::above(0))
            .add("max_iterations", RGBD_FIELD(icp.max_iterations), "ICP iterations", tuned::kDesign,
                 Range::at_least(1));
    return table;
  }
  PluginPointToPlaneIcp() : PluginPointToPlaneIcp(Setting{}) {}
  explicit PluginPointToPlaneIcp(Setting s) : setting_(parameters().validated(std::move(s))) {}

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K,
                                         StageTimes& times) const override {
    ScopedStage stage(times, "cloud_normals");
    const auto cloud = blocks::voxel_downsample(
        blocks::rgbd_to_cloud(frame, K, setting_.pixel_stride, setting_.max_depth), setting_.voxel);
    const auto normals = blocks::estimate_normals(cloud, setting_.normal_radius);
    std::vector<Eigen::Vector3f> points, directions;
    for (size_t i = 0; i < cloud->size(); ++i) {
      const auto& n = (*normals)[i];
      if (!std::isfinite(n.normal_x)) continue;
      points.emplace_back((*cloud)[i].x, (*cloud)[i].y, (*cloud)[i].z);
      directions.emplace_back(n.normal_x, n.normal_y, n.normal_z);
    }
    auto out = std::make_unique<OrientedFrame>();
    out->cloud = std::make_unique<blocks::OrientedCloud>(points, directions);
    out->keypoints = points.size();
    return out;
  }

  PairResult register_pair(const PreparedFrame& t, const PreparedFrame& s, const PairContext& ctx) const override {
    const auto& target = static_cast<const OrientedFrame&>(t);
    const auto& source = static_cast<const OrientedFrame&>(s);
    PairResult r;
    if (source.cloud->size() < 3 || target.cloud->size() < 3) {
      r.failure = "too few points with a normal";
      return r;
    }
    ScopedStage stage(r.times, "icp");
    const auto a = blocks::IcpPointToPlane{setting_.icp}.align(*source.cloud, *target.cloud,
                                                               ctx.initial_guess.value_or(Pose::Identity()));
    r.ok = true;
    r.T_target_source = a.transform;
    r.matches = int(source.cloud->size());
    r.inliers = a.inliers;
    r.fitness = a.rmse;
    return r;
  }

 private:
  Setting setting_;
};

}  // namespace

RGBD_BENCH_PLUGIN(PluginPointToPlaneIcp)
