#pragma once
// Paper 002, Table 1: the width between opposite walls of a reconstructed room, measured at 10 places and
// compared with the real width (the paper's rooms: 7 m and 10 m; its model: the robot turning in place).
// Here on synthetic rooms with exact walls: `rgbd-bench room-width RESULTS` takes each method's fused map
// of each synthetic room in the folder (experiments/paper002_table1.yaml: a 7 m x 10 m room, so both of
// the paper's widths come from one sequence), places it in the scene by the first frame's true pose, and
// for each pair of opposite walls
//   1. keeps the map points within `band` of each wall and away from floor, ceiling and corners,
//   2. fits a plane to each wall by RANSAC (blocks::PlaneFit), keeping its inliers,
//   3. at `places` positions evenly spread along the wall, takes the inliers of both walls within a
//      slice across the room and measures their centroids' distance along the mean wall normal.
// The measurement needs no ground truth but the wall's rough position: a plane's distance is invariant
// to where the map is placed. Writes room_width.csv and room_width.md, the paper's values beside.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "harness/synth/scene.hpp"

namespace rgbd {

struct RoomWidthSetting {
  int places = 10;          ///< measurements per wall pair (paper 002 Table 1: 10)
  double band = 0.30;       ///< m, points this close to the expected wall belong to it
  double margin = 0.50;     ///< m, left out next to floor, ceiling and the side walls
  double slice = 0.40;      ///< m, width of the slice around each place
};

struct WidthMeasurement {
  std::string walls;  ///< "x" (the walls at x min / max: the room's width) or "y" (its length)
  double real_m = 0;
  int place = 0;               ///< 1..places
  double along_m = 0;          ///< position of the place along the wall, scene frame
  double measured_m = 0;       ///< NaN where a slice held no inlier on one of the walls
  size_t points_a = 0, points_b = 0;
};

/// The measurements for the room's two wall pairs, from map points already in the scene frame.
std::vector<WidthMeasurement> measure_room_widths(const std::vector<Eigen::Vector3d>& points,
                                                  const synth::Scene& scene, const RoomWidthSetting& setting = {});

/// Every method's map of every synthetic room in the results folder; writes room_width.csv and
/// room_width.md there. Returns the number of maps measured.
size_t room_width_report(const std::string& results_dir, const std::string& data_root,
                         const RoomWidthSetting& setting = {});

}  // namespace rgbd
