#pragma once
// `rgbd-bench mesh`: surfaces of the fused maps of a results folder (or of one cloud file) for
// qualitative review. Per map and algorithm: a binary PLY mesh, a PNG preview (three fixed
// views), and a row of meshes/mesh_stats.csv (size, boundary, components, time, peak memory, and on
// synthetic scenes the mesh-to-ground-truth distance); meshes/meshes.md puts every method's mesh of a
// scene side by side, and report.md gains the same section.
#include <cstdint>
#include <string>
#include <vector>

#include "harness/report/mesh_report.hpp"  // mesh_report_section, write_mesh_page

namespace rgbd {

struct MeshOptions {
  std::vector<std::string> algorithms = {"advancing_front"};  ///< advancing_front | scale_space | poisson
  double max_edge = 0.10;                ///< m, longest triangle edge (advancing front, scale space)
  bool preview = true;                   ///< PNG previews (need an X display: xvfb-run)
  size_t distance_samples = 200000;      ///< surface samples for the ground-truth distance
  uint64_t seed = 1;                     ///< surface sampling and CGAL's generator (Delaunay insertion order)
  std::vector<double> viewpoint = {0, 0, 0};  ///< a single cloud's sensor position (normal orientation)
};

struct MeshSummary {
  size_t meshed = 0, failed = 0;
  std::string out_dir;
};

/// Every maps/<method>__<dataset>__t<T>_r<R>.ply of the folder (the lowest thread count's first repeat of
/// each method and dataset: a deterministic run's maps are identical), normals oriented towards the
/// cameras of trajectories/ with the same name. Ground truth from config.yaml's synthetic datasets.
/// A map that fails is recorded as failed in mesh_stats.csv with the reason, and the others go on.
MeshSummary mesh_results(const std::string& results_dir, const MeshOptions& options, const std::string& data_root);

/// One cloud file, meshed into out_dir (normals oriented towards options.viewpoint).
MeshSummary mesh_cloud(const std::string& cloud_path, const std::string& out_dir, const MeshOptions& options);

/// Checks algorithm names (ConfigError listing the accepted ones).
void check_mesh_algorithms(const std::vector<std::string>& names);

}  // namespace rgbd
