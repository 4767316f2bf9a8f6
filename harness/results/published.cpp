#include "harness/results/published.hpp"

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "harness/io/markdown_table.hpp"

namespace rgbd {

std::string published_comparison(const std::string& dir, const CsvTable& runs) {
  YAML::Node root;
  try {
    root = YAML::LoadFile((std::filesystem::path(dir) / "config.yaml").string());
  } catch (const YAML::Exception&) {
    return "";  // no config (a hand-made folder): nothing to compare with
  }
  if (!root["published"] || !root["published"].IsSequence()) return "";
  auto col = [&](const std::vector<std::string>& row, const std::string& name) -> std::string {
    const int c = runs.column(name);
    return c < 0 ? std::string() : row[c];
  };
  MarkdownTable t({"method", "dataset", "metric", "published", "ours (median)", "source"}, "lllrrl");
  for (const auto& p : root["published"]) {
    const std::string m = p["method"].as<std::string>(), d = p["dataset"].as<std::string>(),
                      metric = p["metric"].as<std::string>();
    std::vector<double> ours;
    for (const auto& row : runs.rows)
      if (col(row, "method") == m && col(row, "dataset") == d && col(row, "status") == "ok")
        ours.push_back(parse_number(col(row, metric)));
    t.row({m, d, metric, format_fixed(p["value"].as<double>(), 4), format_fixed(median_of_finite(ours), 4, "n/a (not run)"),
           p["source"].as<std::string>()});
  }
  return "## Published figures beside ours\n\n" + t.str();
}

}  // namespace rgbd
