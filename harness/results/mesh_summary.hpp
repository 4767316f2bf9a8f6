#pragma once
// summary.json's "meshes" key: the mesh review's scores (meshes/mesh_stats.csv and mesher_comparison.csv),
// so a script reads the reconstruction metrics and their intervals where it reads every other number.
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace rgbd {

/// {"meshes": [...one object per mesh_stats.csv row, numbers as numbers...], "mesher_comparisons": [...]};
/// null when the folder has no meshes/mesh_stats.csv.
nlohmann::json mesh_summary(const std::string& results_dir);

}  // namespace rgbd
