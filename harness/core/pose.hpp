#pragma once
// Poses are Eigen::Isometry3d. T_a_b maps coordinates in frame b into frame a (so T_world_cam is a
// camera pose, and T_prev_cur moves the current cloud into the previous frame: paper 002's M_10).
#include <Eigen/Geometry>

namespace rgbd {

using Pose = Eigen::Isometry3d;

/// TUM order: tx ty tz qx qy qz qw. The quaternion is normalised (as evaluate_rpe.py's transform44).
Pose pose_from_tum(double tx, double ty, double tz, double qx, double qy, double qz, double qw);

/// Rotation angle of a pose in radians: arccos(clip((tr R - 1) / 2, -1, 1)), as evaluate_rpe.py.
double rotation_angle(const Pose& T);

/// Nearest rotation to a 3x3 matrix (polar decomposition via SVD, det +1).
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& M);

}  // namespace rgbd
