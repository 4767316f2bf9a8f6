#pragma once
// Internal to the mesh review: meshes/index.json's pieces (results/SCHEMA.md, harness/results/mesh_schema.hpp).
#include <map>
#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "apps/analysis/mesh_pictures.hpp"

namespace rgbd {

nlohmann::json views_json(const ReviewViews& views);
nlohmann::json matrix_json(const Eigen::Isometry3d& T);
using MeshFiles = std::map<std::string, std::map<std::string, std::string>>;  ///< algorithm -> ply, error, status, note

/// index.json's `meshes`: {ALGORITHM: MESH}, MESH = {"ply", "error": {"property": "error_m"} or null, "status",
/// "note"}, paths from the results folder.
nlohmann::json meshes_json(const MeshFiles& files);

/// A path under meshes/ as the index writes it: from the results folder.
std::string indexed(const std::string& path_in_meshes);
/// The index of one folder from the review's settings and its datasets' entries, {NAME: DATASET} (written
/// atomically to out_dir/index.json).
void write_mesh_index(const std::string& out_dir, const nlohmann::json& settings, const nlohmann::json& datasets);

}  // namespace rgbd
