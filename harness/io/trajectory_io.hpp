#pragma once
// TUM trajectory files: "timestamp tx ty tz qx qy qz qw".
#include <string>

#include "harness/core/trajectory.hpp"

namespace rgbd {

/// One line with 6 decimals for the stamp (TUM stamps have 6) and 9 for the pose values.
std::string format_tum_pose(double stamp, const Pose& pose);
std::string format_tum_trajectory(const Trajectory& traj);

/// Parses what format_tum_trajectory wrote, so metrics are computed on exactly the numbers in the
/// file, as the TUM scripts would read them.
Trajectory as_written(const Trajectory& traj);

/// Reads a TUM trajectory as evaluate_rpe.py's read_trajectory: lines with NaN or a zero quaternion are
/// skipped (a warning goes to stderr), a repeated stamp keeps the last line. InputError on a malformed
/// line (naming file and line).
Trajectory read_tum_trajectory(const std::string& path);

}  // namespace rgbd
