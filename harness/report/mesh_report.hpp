#pragma once
// The mesh review's pages, read from <results>/meshes/ (mesh_stats.csv, mesher_comparison.csv, index.json),
// which `rgbd-bench mesh` (apps/analysis/mesh_results.hpp) writes, and the folder's runs.csv. Reading the
// tables needs no meshing library, so the report layer shows meshes without linking CGAL.
#include <string>

namespace rgbd {

/// report.md's "Meshes" section: F-scores per map and mesher, links to meshes/meshes.md and to the contact
/// sheets and slices; "" without mesh_stats.csv. image_prefix: meshes/ as seen from the report ("meshes/").
std::string mesh_report_section(const std::string& results_dir, const std::string& image_prefix = "meshes/");

/// Writes <results_dir>/meshes/meshes.md (how the meshes are judged, per dataset the pictures, the scores
/// against each reference, which mesher lies closer, whether the meshes order the methods as their
/// trajectories do, the mesh statistics; the cost) if there are mesh stats.
void write_mesh_page(const std::string& results_dir);

}  // namespace rgbd
