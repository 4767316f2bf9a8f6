#pragma once
// Pose-graph optimisation of all camera poses (paper 004 sec. 6, "graph optimisation"), solved with
// Open3D's GlobalOptimization: Levenberg-Marquardt over SE(3) with line processes on the loop-closure
// edges (Choi, Zhou & Koltun, CVPR 2015), which prunes the closures whose line-process weight falls below
// edge_prune_threshold (the robust loop-closure pruning). Odometry edges are certain, closures uncertain.
// Open3D stays in the .cpp.
#include <vector>

#include <Eigen/Core>

#include "harness/core/pose.hpp"

namespace rgbd::blocks {

using Information = Eigen::Matrix<double, 6, 6>;

struct PoseGraphEdge {
  size_t source = 0, target = 0;  ///< node indices
  Pose T_target_source;           ///< maps source-frame points into the target frame
  Information information = Information::Identity();
  bool loop_closure = false;
};

/// The information matrix of a 3D-3D alignment from its inlier points in the target frame, as Open3D's
/// GetInformationMatrixFromPointClouds: sum of G^T G with G = [[0 z -y 1 0 0] [-z 0 x 0 1 0] [y -x 0 0 0 1]]
/// per point (rotation first, then translation), so its translation block is N * I.
Information information_from_points(const std::vector<Eigen::Vector3d>& target_points);

struct PoseGraphOptimiser {
  struct Setting {
    double max_correspondence_distance = 0.03;  ///< m; scales the line-process term (Open3D's option)
    double edge_prune_threshold = 0.25;         ///< Open3D's default
    double preference_loop_closure = 0.1;       ///< Open3D's default for odometry-style graphs
  };
  struct Result {
    std::vector<Pose> poses;       ///< world poses, node 0 fixed
    size_t loop_closures_kept = 0;
  };
  Setting setting;

  /// `initial`: world poses (camera to world) of the nodes; std::invalid_argument on a bad edge index.
  Result optimise(const std::vector<Pose>& initial, const std::vector<PoseGraphEdge>& edges) const;
};

}  // namespace rgbd::blocks
