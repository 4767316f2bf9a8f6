#include "apps/analysis/mesh_index.hpp"

#include <filesystem>

#include "harness/io/atomic_file.hpp"
#include "harness/results/mesh_schema.hpp"

namespace rgbd {

nlohmann::json views_json(const ReviewViews& views) {
  nlohmann::json out = nlohmann::json::array();
  auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json{v.x(), v.y(), v.z()}; };
  for (size_t i = 0; i < views.cameras.size(); ++i) {
    const auto& c = views.cameras[i];
    out.push_back({{"name", views.names.at(i)},
                   {"eye", vec(c.eye)},
                   {"target", vec(c.lookat)},
                   {"up", vec(c.up)},
                   {"fov_y_deg", c.fov_y_deg},
                   {"width", c.width},
                   {"height", c.height},
                   {"z_near", c.z_near}});
  }
  return out;
}

nlohmann::json matrix_json(const Eigen::Isometry3d& T) {
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) m.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return m;
}

std::string indexed(const std::string& path_in_meshes) {
  return path_in_meshes.empty() ? "" : "meshes/" + path_in_meshes;
}

nlohmann::json meshes_json(const MeshFiles& files) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [algorithm, f] : files)
    out[algorithm] = {{"ply", indexed(f.at("ply"))},
                      {"error", f.at("error") == "true" ? nlohmann::json{{"property", "error_m"}} : nlohmann::json()},
                      {"status", f.at("status")},
                      {"note", f.at("note")}};
  return out;
}

void write_mesh_index(const std::string& out_dir, const nlohmann::json& settings, const nlohmann::json& datasets) {
  const nlohmann::json index = {
      {"format", kMeshIndexFormat},
      {"version", kMeshIndexVersion},
      {"frame",
       "every mesh, point map and trajectory is in its dataset's ground-truth world frame; a method's "
       "estimate is placed by GT_0 EST_0^-1 (anchor)"},
      {"paths", "from the results folder (the folder that holds meshes/)"},
      {"error",
       {{"storage", "ply_vertex_property"},
        {"property", "error_m"},
        {"type", "float32"},
        {"definition", "distance (m) of each vertex to the nearest point of the mesh's reference"}}},
      {"settings", settings},
      {"datasets", datasets}};
  write_file_atomic((std::filesystem::path(out_dir) / "index.json").string(), index.dump(1) + "\n");
}

}  // namespace rgbd
