#pragma once
// Internal to the mesh report (mesh_report.cpp): the tables and findings of meshes/meshes.md, each computed
// from meshes/mesh_stats.csv, mesher_comparison.csv, index.json and the folder's runs.csv.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/io/csv.hpp"

namespace rgbd::mesh_tables {

/// The cell of `column` in `row` of `table` ("" where the table has no such column).
std::string at(const CsvTable& table, const std::vector<std::string>& row, const std::string& column);

/// The folder's mesh review files, read once.
struct MeshFiles {
  CsvTable stats, comparisons, runs;
  nlohmann::json index;  ///< null without meshes/index.json
  std::string cell(const std::vector<std::string>& row, const std::string& column) const;  ///< of `stats`
  /// The rows of `dataset` in file order.
  std::vector<const std::vector<std::string>*> rows_of(const std::string& dataset) const;
};
MeshFiles read_mesh_files(const std::string& results_dir);

/// The datasets of mesh_stats.csv, in file order.
std::vector<std::string> datasets_of(const MeshFiles& f);

/// Scores against a reference (ref: each map's own; true: the true surface seen), every row that has them.
std::string scores_table(const MeshFiles& f, const std::string& dataset, const std::string& prefix);
/// Completion against the every-frame reference.
std::string completion_table(const MeshFiles& f, const std::string& dataset);
/// Which mesher lies closer, per method, with the paired intervals (mesher_comparison.csv), and a count.
std::string mesher_comparison_text(const MeshFiles& f, const std::string& dataset);
/// Whether F-score at 2 cm orders the methods as their trajectories' errors do (runs.csv's ATE intervals).
std::string ordering_text(const MeshFiles& f, const std::string& dataset, const std::string& mesher);
/// Size, openness and time of every mesh of the dataset.
std::string statistics_table(const MeshFiles& f, const std::string& dataset);
/// The metrics' time beside each mesher's, over every dataset; Poisson's spread between repeats.
std::string cost_text(const MeshFiles& f);
/// A value in metres as cm with its interval: "0.86 [0.85, 0.88]" (no interval where the bounds are empty).
std::string cm_with_interval(const MeshFiles& f, const std::vector<std::string>& row, const std::string& name);

}  // namespace rgbd::mesh_tables
