#pragma once
// The fused map of a run, the cell step of an experiment's `map:` section (harness/runner/cell_step.hpp):
// paper 000's rule (a frame joins the map when the camera moved more than min_translation),
// voxel-downsampled, written as maps/*.ply, and optionally paper 003's greedy-projection mesh
// (maps/*_mesh.ply). It lives here, not in the runner, because fusing clouds needs the point-cloud blocks.
#include <optional>
#include <string>

#include "apps/analysis/mesh_review_settings.hpp"
#include "harness/runner/cell_step.hpp"

namespace rgbd {

/// The `map:` section's settings (apps/analysis parses them; the runner only keeps the section).
struct MapSettings {
  double min_translation = 0.10, voxel = 0.02, max_depth = 4.0;
  int pixel_stride = 4;
  std::string mesh;           ///< "" (none) or "greedy_projection" (paper 003 Fig. 8): maps/*_mesh.ply
  double mesh_radius = 0.06;  ///< m, greedy projection's longest edge
  /// `rgbd-bench mesh`'s TSDF baseline (map.tsdf; none when absent) and review settings (map.review).
  std::optional<blocks::TsdfIntegration::Setting> tsdf;
  ReviewSettings review;
};

/// Parses a `map:` section's YAML text; ConfigError prefixed with `where` for an unknown key or a bad value.
/// The step itself uses neither `tsdf` nor `review`; they are checked here so that a bad one stops the run.
MapSettings parse_map_settings(const std::string& yaml, const std::string& where);

/// Fuses the cell's estimated trajectory into a map at `path` and records its points, frames and
/// triangles in the cell.
void write_fused_map(const MapSettings& m, const Sequence& seq, CellResult& cell, const std::string& path);

/// Registers the analysis layer's cell steps ("map") for the runner.
void register_analysis_steps(CellStepRegistry& steps);

}  // namespace rgbd
