#pragma once
// Pose-graph optimisation of all camera poses (paper 004 sec. 6, "graph optimisation"): Levenberg-Marquardt
// over SE(3) with line processes on the loop-closure edges (Choi, Zhou & Koltun, CVPR 2015), which prunes
// the closures whose line process falls below edge_prune_threshold (the robust loop-closure pruning).
// Odometry edges are certain, closures uncertain. The same objective, linearisation, damping schedule and
// stopping rules as Open3D's GlobalOptimizationLevenbergMarquardt, whose results it reproduces
// (tests/test_pose_graph.cpp), but with the normal equations held and factorised sparse: Open3D assembles
// them as a dense 6n x 6n matrix, which costs time and memory in the square of the frames.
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
  /// When an optimisation stops (Open3D's GlobalOptimizationConvergenceCriteria defaults).
  struct Criteria {
    int max_iterations = 100;
    double min_relative_increment = 1e-6;
    double min_relative_residual_increment = 1e-6;
    double min_right_term = 1e-6;
    double min_residual = 1e-6;
    int max_lm_tries = 20;  ///< damped solves per iteration before it gives up
    double upper_scale_factor = 2. / 3.;
    double lower_scale_factor = 1. / 3.;
  };
  struct Result {
    std::vector<Pose> poses;  ///< world poses, node 0 fixed
    size_t loop_closures_kept = 0;
  };
  Setting setting;
  Criteria criteria;

  /// `initial`: world poses (camera to world) of the nodes; std::invalid_argument on a bad edge index.
  Result optimise(const std::vector<Pose>& initial, const std::vector<PoseGraphEdge>& edges) const;
};

}  // namespace rgbd::blocks
