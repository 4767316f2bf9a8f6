#pragma once
// What `rgbd-bench mesh` does with a results folder's maps beyond meshing them, declared in the experiment's
// `map:` section (parsed with it, so a bad value stops the run before any cell):
//   map.tsdf    the TSDF baseline (blocks/meshing/tsdf.hpp): integrated from the frames each map fused;
//   map.review  the reconstruction metrics (harness/metrics/reconstruction.hpp) and the pictures.
// The thresholds are the field's, fixed: 1, 2 and 5 cm (Tanks and Temples' F-score; NICE-SLAM's 5 cm
// completion ratio).
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "algorithms/blocks/meshing/tsdf.hpp"

namespace rgbd {

struct ReviewSettings {
  std::string sheet_mesher = "advancing_front";  ///< the contact sheets' mesher (the others stay in the tables)
  double samples_per_m2 = 20000;  ///< surface samples per square metre (mean spacing 1 / (2 sqrt(density)) = 3.5 mm)
  double accuracy_samples_per_m2 = 5000;          ///< of them, the ones accuracy starts from (mesh_scoring.hpp)
  double block_m = 0.5;                           ///< edge of the bootstrap's spatial blocks
  int resamples = 1000;                           ///< bootstrap resamples
  double heatmap_max_m = 0.05;                    ///< top of the heatmaps' colour scale (farther saturates)
  int poisson_repeats = 2;                        ///< Poisson meshes each map this many times and records the spread
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< the world's up (TUM's motion capture and the synthetic room: z)
  std::map<std::string, double> slice_m;          ///< dataset -> height of the top-down slice (world, along `up`)
  int panel_width = 320, panel_height = 240;      ///< one view of a contact sheet, pixels
};

/// map.review; ConfigError naming `where` and the key for an unknown key or a bad value.
ReviewSettings parse_review_settings(const YAML::Node& node, const std::string& where);

/// map.tsdf (Open3D's reconstruction-system defaults where a key is absent).
blocks::TsdfIntegration::Setting parse_tsdf_settings(const YAML::Node& node, const std::string& where);

}  // namespace rgbd
