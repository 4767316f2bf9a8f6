#pragma once
// `rgbd-bench mesh`: surfaces of the fused maps of a results folder (or of one cloud file), judged against
// references built from the true poses, with pictures a reviewer compares methods by.
// Per dataset of the folder (apps/analysis/mesh_truth.hpp for the references):
//   - the every-frame reference and each method's map meshed by each CGAL algorithm asked for and, when the
//     experiment declares map.tsdf, by Open3D's TSDF from the same frames; each method's reference (its
//     frames, true poses) by the contact sheets' mesher and the TSDF;
//   - every mesh judged against its own reference, the every-frame reference and, on synthetic scenes, the
//     true surface the cameras saw (accuracy, completion, precision / recall / F-score at 1, 2, 5 cm, block
//     bootstrap intervals): meshes/mesh_stats.csv, mesher_comparison.csv, summary.json;
//   - binary PLYs with each vertex's distance to its reference (`error_m`), the placed maps, references and
//     trajectories, contact sheets (shaded and error heatmap, shared cameras) and the top-down slice, and
//     meshes/index.json, which lists them all (results/SCHEMA.md);
//   - meshes/meshes.md, and report.md's Meshes section, with the tables and the pictures.
#include <cstdint>
#include <string>
#include <vector>

#include "harness/report/mesh_report.hpp"  // mesh_report_section, write_mesh_page

namespace rgbd {

struct MeshOptions {
  std::vector<std::string> algorithms = {"advancing_front"};  ///< advancing_front | scale_space | poisson
  double max_edge = 0.10;                     ///< m, longest triangle edge (advancing front, scale space)
  bool preview = true;                        ///< pictures (need an X display: xvfb-run)
  size_t distance_samples = 200000;           ///< surface samples for the exact distance to a box room (gt_*)
  uint64_t seed = 1;                          ///< surface sampling, the bootstrap and CGAL's generator
  int threads = 2;                            ///< nearest-neighbour queries and visibility (same numbers for any count)
  std::vector<double> viewpoint = {0, 0, 0};  ///< a single cloud's sensor position (normal orientation)
};

struct MeshSummary {
  size_t meshed = 0, failed = 0;
  std::string out_dir;
};

/// Every maps/<method>__<dataset>__t<T>_r<R>.ply of the folder (the lowest thread count's first repeat of
/// each method and dataset: a deterministic run's maps are identical), placed by its trajectory. A dataset
/// without ground truth is meshed without references; a map or mesher that fails is recorded as failed with
/// the reason, and the others go on. The review's settings: the folder's config.yaml, map.review / map.tsdf.
MeshSummary mesh_results(const std::string& results_dir, const MeshOptions& options, const std::string& data_root);

/// One cloud file, meshed into out_dir (normals oriented towards options.viewpoint); no reference.
MeshSummary mesh_cloud(const std::string& cloud_path, const std::string& out_dir, const MeshOptions& options);

/// Checks algorithm names (ConfigError listing the accepted ones).
void check_mesh_algorithms(const std::vector<std::string>& names);

}  // namespace rgbd
