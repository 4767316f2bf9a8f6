#pragma once
// Comparison methods from PCL 1.13: frame-to-frame point-to-point ICP, point-to-plane ICP,
// GICP and NDT on voxel-filtered clouds of each depth image, run through the same harness as the
// paper methods. The PCL registration templates live in the blocks (algorithms/blocks/refine/), one per
// translation unit; this file only picks a block and feeds it.
//
// Parameters: PCL's tutorials give none for TUM-like RGB-D data (the ICP tutorial registers a toy
// cloud, the NDT tutorial 10 m laser scans with 1 m cells). We use one set for every local baseline,
// PCL and Open3D alike, so they compare on equal terms: depth to 4 m (Open3D's OdometryOption default),
// every 2nd pixel, a 2 cm voxel grid, 5 cm correspondence distance, 30 iterations. Each is a parameter,
// recorded with the results.
#include <string>
#include <vector>

#include "algorithms/baselines/starting_pose.hpp"
#include "algorithms/blocks/refine/gicp.hpp"
#include "algorithms/blocks/refine/icp_point_to_plane.hpp"
#include "algorithms/blocks/refine/icp_point_to_point.hpp"
#include "algorithms/blocks/refine/ndt.hpp"
#include "harness/method/method_base.hpp"

namespace rgbd {

/// One frame as the chosen PCL block wants it; the kd-trees are built here, once per frame.
struct PclFrame : PreparedFrame {
  std::vector<Eigen::Vector3f> points;              ///< NDT
  std::unique_ptr<blocks::IcpCloud> cloud;          ///< point-to-point ICP, GICP
  std::unique_ptr<blocks::OrientedCloud> oriented;  ///< point-to-plane ICP
  size_t size() const { return cloud ? cloud->size() : oriented ? oriented->size() : points.size(); }
};

class PclLocalRegistration : public MethodBase<PclFrame> {
 public:
  enum class Algorithm { IcpPointToPoint, IcpPointToPlane, Gicp, Ndt };
  struct Setting {
    int pixel_stride = 2;         ///< every n-th pixel in both directions before the voxel grid
    double max_depth = 4.0;       ///< m
    double voxel = 0.02;          ///< m, pcl::VoxelGrid leaf
    double normal_radius = 0.05;  ///< m, point-to-plane only: PCA normals over this radius (2.5 voxels)
    baselines::Prior prior = baselines::Prior::Identity;
    double max_correspondence_distance = 0.05;  ///< m (ICP variants)
    int max_iterations = 30;
    int covariance_neighbours = 20;  ///< GICP: k of the per-point covariances (PCL's default)
    blocks::NdtRefine::Setting ndt;  ///< NDT: surf_ndt's values, chosen on the tune split
    Setting() {
      ndt.resolution = 0.15;
      ndt.step_size = 0.02;
      ndt.transformation_epsilon = 1e-6;
    }
  };

  PclLocalRegistration(Algorithm algorithm, Setting setting);
  /// The parameters an algorithm exposes: the shared ones, then its own.
  static const ParamTable<Setting>& parameters_of(Algorithm algorithm);

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const override;
  bool sequential() const override { return setting_.prior == baselines::Prior::ConstantVelocity; }

 private:
  Algorithm algorithm_;
  Setting setting_;
};

struct PclIcpPointToPoint final : PclLocalRegistration {
  static constexpr const char* kKey = "pcl_icp_point_to_point";
  static constexpr const char* kSummary = "baseline: PCL point-to-point ICP, frame to frame";
  static constexpr const char* kPaper = "Besl & McKay, PAMI 1992; pcl::IterativeClosestPoint (PCL 1.13)";
  static const ParamTable<Setting>& parameters() { return parameters_of(Algorithm::IcpPointToPoint); }
  PclIcpPointToPoint() : PclIcpPointToPoint(Setting{}) {}
  explicit PclIcpPointToPoint(Setting s) : PclLocalRegistration(Algorithm::IcpPointToPoint, std::move(s)) {}
};

struct PclIcpPointToPlane final : PclLocalRegistration {
  static constexpr const char* kKey = "pcl_icp_point_to_plane";
  static constexpr const char* kSummary = "baseline: PCL point-to-plane ICP (linearised least squares), frame to frame";
  static constexpr const char* kPaper =
      "Chen & Medioni, IVC 1992; Low 2004; pcl::IterativeClosestPointWithNormals (PCL 1.13)";
  static const ParamTable<Setting>& parameters() { return parameters_of(Algorithm::IcpPointToPlane); }
  PclIcpPointToPlane() : PclIcpPointToPlane(Setting{}) {}
  explicit PclIcpPointToPlane(Setting s) : PclLocalRegistration(Algorithm::IcpPointToPlane, std::move(s)) {}
};

struct PclGicp final : PclLocalRegistration {
  static constexpr const char* kKey = "pcl_gicp";
  static constexpr const char* kSummary = "baseline: PCL Generalized-ICP, frame to frame";
  static constexpr const char* kPaper =
      "Segal, Haehnel & Thrun, RSS 2009; pcl::GeneralizedIterativeClosestPoint (PCL 1.13)";
  static const ParamTable<Setting>& parameters() { return parameters_of(Algorithm::Gicp); }
  PclGicp() : PclGicp(Setting{}) {}
  explicit PclGicp(Setting s) : PclLocalRegistration(Algorithm::Gicp, std::move(s)) {}
};

struct PclNdt final : PclLocalRegistration {
  static constexpr const char* kKey = "pcl_ndt";
  static constexpr const char* kSummary = "baseline: PCL 3D NDT, frame to frame from identity or constant velocity";
  static constexpr const char* kPaper = "Magnusson, PhD thesis 2009; pcl::NormalDistributionsTransform (PCL 1.13)";
  static const ParamTable<Setting>& parameters() { return parameters_of(Algorithm::Ndt); }
  PclNdt() : PclNdt(Setting{}) {}
  explicit PclNdt(Setting s) : PclLocalRegistration(Algorithm::Ndt, std::move(s)) {}
};

}  // namespace rgbd
