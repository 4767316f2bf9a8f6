#include "harness/results/mesh_summary.hpp"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "harness/io/csv.hpp"
#include "harness/results/mesh_schema.hpp"

namespace rgbd {
namespace {

/// The rows of a declared table, each value typed by the schema (empty cells left out).
nlohmann::json typed_rows(const std::string& path, const TableSchema& schema) {
  nlohmann::json rows = nlohmann::json::array();
  if (!std::filesystem::exists(path)) return rows;
  const CsvTable t = read_csv(path);
  for (const auto& r : t.rows) {
    nlohmann::json o = nlohmann::json::object();
    for (size_t c = 0; c < t.header.size() && c < r.size(); ++c) {
      if (r[c].empty()) continue;
      const ColumnSpec* spec = find_column(schema, t.header[c]);
      const bool number = spec && (spec->type == "real" || spec->type == "int");
      o[t.header[c]] = number ? nlohmann::json(parse_number(r[c])) : nlohmann::json(r[c]);
    }
    rows.push_back(o);
  }
  return rows;
}

}  // namespace

nlohmann::json mesh_summary(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path stats = fs::path(dir) / "meshes" / "mesh_stats.csv";
  if (!fs::exists(stats)) return nullptr;
  return {{"meshes", typed_rows(stats.string(), mesh_stats_schema())},
          {"mesher_comparisons",
           typed_rows((fs::path(dir) / "meshes" / "mesher_comparison.csv").string(), mesher_comparison_schema())}};
}

}  // namespace rgbd
