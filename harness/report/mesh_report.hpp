#pragma once
// The "Meshes" section of a report, read from <results>/meshes/mesh_stats.csv, which `rgbd-bench mesh`
// (apps/analysis/mesh_results.hpp) writes. Reading the table needs no meshing library, so the report
// layer shows meshes without linking CGAL.
#include <string>

namespace rgbd {

/// The "Meshes" section of a report, from <results_dir>/meshes/mesh_stats.csv; "" if there is none.
/// image_prefix: the previews' folder as seen from the report ("meshes/" from report.md).
std::string mesh_report_section(const std::string& results_dir, const std::string& image_prefix = "meshes/");

/// Writes <results_dir>/meshes/meshes.md (the section above, images beside it) if there are mesh stats.
void write_mesh_page(const std::string& results_dir);

}  // namespace rgbd
