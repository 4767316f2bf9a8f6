#pragma once
// The mesh review's files in a results folder's meshes/ (`rgbd-bench mesh`, apps/analysis/mesh_results.hpp),
// declared like runs.csv: mesh_stats.csv (one row per mesh), mesher_comparison.csv (paired differences of
// two meshers of one map) and index.json (what a viewer needs to find every mesh, reference, trajectory and
// camera). results/SCHEMA.md prints them.
#include <string>

#include "harness/results/results_schema.hpp"

namespace rgbd {

const TableSchema& mesh_stats_schema();
const TableSchema& mesher_comparison_schema();

/// The metrics mesher_comparison.csv compares (column names of mesh_stats.csv without the reference's prefix).
const std::vector<std::string>& compared_metrics();

/// The index.json section of results/SCHEMA.md.
std::string mesh_index_markdown();

/// index.json's format name and version (written into every index).
inline constexpr const char* kMeshIndexFormat = "rgbd-bench mesh index";
inline constexpr int kMeshIndexVersion = 1;

}  // namespace rgbd
