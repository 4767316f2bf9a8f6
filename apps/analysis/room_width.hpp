#pragma once
// Paper 002, Table 1: the width between opposite walls of a reconstructed room, measured at 10 places and
// compared with the real width (the paper's rooms: 7 m and 10 m; its model: the robot turning in place).
// Here on synthetic rooms with exact walls: `rgbd-bench room-width RESULTS` takes each method's fused map
// of each synthetic room in the folder (experiments/paper002_table1.yaml: a 7 m x 10 m room, so both of
// the paper's widths come from one sequence) and measures it as a person with a tape would:
//   1. segments the map's planes by sequential RANSAC (blocks::PlaneFit::segment), with no knowledge of
//      where the walls are;
//   2. uses the ground truth only to say which real wall a plane is: the map is placed by the first
//      frame's true pose (a rigid move, which changes no distance), and a plane is wall W if its normal is
//      within max_wall_tilt_deg of W's and its inliers' centroid within max_wall_offset of W (the largest
//      such plane, if several);
//   3. at `places` positions evenly spread along the real wall (away from floor, ceiling and corners by
//      `margin`), takes both planes' inliers within a slice across the room and measures their
//      centroids' distance along the mean normal.
// A place where a wall has no plane, or a slice no inlier, is unmeasured (NaN, with the reason), and
// counted in the report. Writes room_width.csv and room_width.md, the paper's values beside.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "harness/synth/scene.hpp"

namespace rgbd {

struct RoomWidthSetting {
  int places = 10;                   ///< measurements per wall pair (paper 002 Table 1: 10)
  double margin = 0.50;              ///< m, left out next to floor, ceiling and the side walls
  double slice = 0.40;               ///< m, width of the slice around each place
  int max_planes = 12;               ///< planes segmented per map (four walls, floor, ceiling, furniture)
  double min_plane_fraction = 0.01;  ///< a plane holds at least this share of the map's points (and 200)
  double max_wall_tilt_deg = 10;     ///< labelling: normal within this of the real wall's
  double max_wall_offset = 1.0;      ///< m, labelling: inlier centroid within this of the real wall
};

struct WidthMeasurement {
  std::string walls;  ///< "x" (the walls at x min / max: the room's width) or "y" (its length)
  double real_m = 0;
  int place = 0;          ///< 1..places
  double along_m = 0;     ///< position of the place along the wall, scene frame
  double measured_m = 0;  ///< NaN where unmeasured (`why`)
  size_t points_a = 0, points_b = 0;
  std::string why;  ///< why unmeasured; empty when measured
};

/// The measurements for the room's two wall pairs, from map points placed in the scene frame by the first
/// true pose (the scene is used to label planes and place the slices, never to select wall points).
std::vector<WidthMeasurement> measure_room_widths(const std::vector<Eigen::Vector3d>& points, const synth::Scene& scene,
                                                  const RoomWidthSetting& setting = {});

/// How many of a folder's synthetic-room maps were measured, and how many not (each named in room_width.md).
struct RoomWidthCounts {
  size_t measured = 0, failed = 0;
};

/// Every method's map of every synthetic room in the results folder; writes room_width.csv and
/// room_width.md there.
RoomWidthCounts room_width_report(const std::string& results_dir, const std::string& data_root,
                                  const RoomWidthSetting& setting = {});

}  // namespace rgbd
