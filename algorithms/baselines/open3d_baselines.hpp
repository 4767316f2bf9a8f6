#pragma once
// Comparison methods from Open3D 0.16, frame to frame through the same harness as the paper
// methods. Open3D stays inside open3d_baselines.cpp / open3d_frame.cpp.
//   open3d_rgbd_odometry      ComputeRGBDOdometry: photometric (Steinbruecker et al. 2011, "color") or
//                             hybrid photometric + geometric (Kerl et al. 2013 style, "hybrid") Jacobian
//   open3d_icp_point_to_plane RegistrationICP with TransformationEstimationPointToPlane
//   open3d_colored_icp        RegistrationColoredICP (Park, Zhou & Koltun, ICCV 2017), multi-scale
//   open3d_fpfh_ransac_icp    FPFH (Rusu 2009) + RegistrationRANSACBasedOnFeatureMatching + point-to-plane ICP
//   open3d_fgr                FastGlobalRegistrationBasedOnFeatureMatching (Zhou, Park & Koltun, ECCV 2016)
// Defaults are those of Open3D's own tutorials (rgbd_odometry, icp_registration, colored_pointcloud_
// registration, global_registration), written out below; the local ones share PCL's 2 cm voxel grid
// and 5 cm correspondence distance so that the libraries compare on equal terms.
//
// Open3D's RANSAC and FGR draw from one process-wide generator (utility::random) behind a mutex, so
// concurrent pairs would interleave their draws. The two global methods therefore run their pairs in
// order on one thread, reseeding that generator from the pair's seed: the same config gives the same
// numbers for any thread count (their per-frame step still runs in parallel).
#include <memory>
#include <string>
#include <vector>

#include "algorithms/baselines/starting_pose.hpp"
#include "harness/method/method_base.hpp"

namespace open3d::geometry {
class PointCloud;
class RGBDImage;
}  // namespace open3d::geometry
namespace open3d::pipelines::registration {
class Feature;
}  // namespace open3d::pipelines::registration

namespace rgbd {

/// What each variant keeps of a frame; Open3D's types stay declared only, its headers in the .cpp.
struct Open3dRgbdFrame : PreparedFrame {
  std::shared_ptr<open3d::geometry::RGBDImage> rgbd;
};
struct Open3dIcpFrame : PreparedFrame {
  std::vector<std::shared_ptr<open3d::geometry::PointCloud>> scales;  ///< one cloud per scale, with normals
};
struct Open3dGlobalFrame : PreparedFrame {
  std::shared_ptr<open3d::geometry::PointCloud> coarse, fine;
  std::shared_ptr<open3d::pipelines::registration::Feature> fpfh;
};

class Open3dRgbdOdometry final : public MethodBase<Open3dRgbdFrame> {
 public:
  static constexpr const char* kKey = "open3d_rgbd_odometry";
  static constexpr const char* kSummary = "baseline: Open3D RGB-D odometry (hybrid or colour Jacobian), frame to frame";
  static constexpr const char* kPaper =
      "Steinbruecker et al. 2011 / Kerl et al. 2013; open3d::pipelines::odometry (0.16)";
  struct Setting {
    enum class Jacobian { Hybrid, Color };
    Jacobian jacobian = Jacobian::Hybrid;    ///< Open3D's default, or the photometric term alone
    std::vector<int> iterations{20, 10, 5};  ///< per pyramid level, coarse to fine (OdometryOption default)
    double depth_diff_max = 0.03;            ///< m, OdometryOption default
    double min_depth = 0.0, max_depth = 4.0;
    baselines::Prior prior = baselines::Prior::Identity;
  };
  static const ParamTable<Setting>& parameters();
  Open3dRgbdOdometry() : Open3dRgbdOdometry(Setting{}) {}
  explicit Open3dRgbdOdometry(Setting setting);
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const override;
  bool sequential() const override { return setting_.prior == baselines::Prior::ConstantVelocity; }

 private:
  Setting setting_;
};

/// Point-to-plane and coloured ICP share one implementation: a list of scales, each a voxel size, a
/// correspondence distance and an iteration budget.
class Open3dIcp : public MethodBase<Open3dIcpFrame> {
 public:
  struct Scale {
    double voxel, max_distance;
    int iterations;
  };
  /// What the two variants' Settings come down to.
  struct Config {
    bool colored = false;
    std::vector<Scale> scales;
    double normal_radius_factor = 2.0;  ///< normals over radius = factor x voxel, at most 30 neighbours (tutorials)
    double lambda_geometric =
        0.968;  ///< coloured ICP: weight of the geometric term (Park 2017 eq. 16; Open3D's default)
    double max_depth = 4.0;
    baselines::Prior prior = baselines::Prior::Identity;
  };
  explicit Open3dIcp(Config config);
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const override;
  bool sequential() const override { return config_.prior == baselines::Prior::ConstantVelocity; }

 protected:
  Config config_;
};

struct Open3dIcpPointToPlane final : Open3dIcp {
  static constexpr const char* kKey = "open3d_icp_point_to_plane";
  static constexpr const char* kSummary = "baseline: Open3D point-to-plane ICP, frame to frame";
  static constexpr const char* kPaper =
      "Chen & Medioni, IVC 1992; open3d::pipelines::registration::RegistrationICP (0.16)";
  struct Setting {
    double voxel = 0.02;                        ///< m, as the PCL baselines
    double max_correspondence_distance = 0.05;  ///< m, as the PCL baselines
    int max_iterations = 30;                    ///< ICPConvergenceCriteria's default
    double max_depth = 4.0;
    baselines::Prior prior = baselines::Prior::Identity;
  };
  static const ParamTable<Setting>& parameters();
  Open3dIcpPointToPlane() : Open3dIcpPointToPlane(Setting{}) {}
  explicit Open3dIcpPointToPlane(Setting setting);
};

struct Open3dColoredIcp final : Open3dIcp {
  static constexpr const char* kKey = "open3d_colored_icp";
  static constexpr const char* kSummary = "baseline: Open3D coloured ICP, 3 scales (4/2/1 cm), frame to frame";
  static constexpr const char* kPaper = "Park, Zhou & Koltun, ICCV 2017; RegistrationColoredICP (Open3D 0.16)";
  struct Setting {
    std::vector<double> voxels{0.04, 0.02,
                               0.01};         ///< m per scale, coarse to fine; the correspondence distance equals it
    std::vector<int> iterations{50, 30, 14};  ///< per scale (the tutorial's)
    double lambda_geometric = 0.968;
    double max_depth = 4.0;
    baselines::Prior prior = baselines::Prior::Identity;
  };
  static const ParamTable<Setting>& parameters();
  Open3dColoredIcp() : Open3dColoredIcp(Setting{}) {}
  explicit Open3dColoredIcp(Setting setting);
};

/// FPFH + RANSAC + ICP, or FPFH + FGR: global registration, no prior needed.
class Open3dGlobal : public MethodBase<Open3dGlobalFrame> {
 public:
  /// What the two variants' Settings come down to.
  struct Config {
    bool fgr = false;
    double voxel = 0.05;             ///< m, global_registration tutorial
    double normal_radius = 0.10;     ///< 2 x voxel, 30 neighbours
    double fpfh_radius = 0.25;       ///< 5 x voxel, 100 neighbours
    double ransac_distance = 0.075;  ///< 1.5 x voxel
    double edge_length_ratio = 0.9;  ///< CorrespondenceCheckerBasedOnEdgeLength
    bool mutual_filter = true;
    int ransac_iterations = 100000;  ///< RANSACConvergenceCriteria(100000, 0.999)
    double ransac_confidence = 0.999;
    double refine_voxel = 0.02;     ///< ICP refinement on the 2 cm cloud (the tutorial refines on the full one)
    double refine_distance = 0.02;  ///< 0.4 x voxel
    double fgr_distance = 0.025;    ///< 0.5 x voxel, FGR tutorial
    double max_depth = 4.0;
  };
  explicit Open3dGlobal(Config config);
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const override;
  bool sequential() const override { return true; }  // see the file comment: one shared random generator

 protected:
  Config config_;
};

struct Open3dFpfhRansacIcp final : Open3dGlobal {
  static constexpr const char* kKey = "open3d_fpfh_ransac_icp";
  static constexpr const char* kSummary =
      "baseline: Open3D FPFH + RANSAC global registration, point-to-plane ICP refinement";
  static constexpr const char* kPaper =
      "Rusu et al., ICRA 2009 (FPFH); RegistrationRANSACBasedOnFeatureMatching (Open3D 0.16)";
  struct Setting {
    double voxel = 0.05;  ///< FPFH cloud; normals 2x, FPFH 5x, RANSAC distance 1.5x, ICP distance 0.4x it (tutorial)
    double max_depth = 4.0;
    int ransac_iterations = 100000;  ///< RANSACConvergenceCriteria (tutorial)
    double ransac_confidence = 0.999;
    double refine_voxel = 0.02;  ///< ICP refinement cloud
  };
  static const ParamTable<Setting>& parameters();
  Open3dFpfhRansacIcp() : Open3dFpfhRansacIcp(Setting{}) {}
  explicit Open3dFpfhRansacIcp(Setting setting);
};

struct Open3dFgr final : Open3dGlobal {
  static constexpr const char* kKey = "open3d_fgr";
  static constexpr const char* kSummary = "baseline: Open3D Fast Global Registration on FPFH matches";
  static constexpr const char* kPaper =
      "Zhou, Park & Koltun, ECCV 2016; FastGlobalRegistrationBasedOnFeatureMatching (Open3D 0.16)";
  struct Setting {
    double voxel = 0.05;  ///< FPFH cloud; normals 2x, FPFH 5x, FGR distance 0.5x it (tutorial)
    double max_depth = 4.0;
  };
  static const ParamTable<Setting>& parameters();
  Open3dFgr() : Open3dFgr(Setting{}) {}
  explicit Open3dFgr(Setting setting);
};

}  // namespace rgbd
