#include "harness/results/published.hpp"

#include "harness/io/markdown_table.hpp"

namespace rgbd {

std::string published_comparison(const std::vector<PublishedFigure>& published, const CsvTable& runs) {
  if (published.empty()) return "";
  auto col = [&](const std::vector<std::string>& row, const std::string& name) -> std::string {
    const int c = runs.column(name);
    return c < 0 ? std::string() : row[c];
  };
  MarkdownTable t({"method", "dataset", "metric", "published", "ours (median)", "source"}, "lllrrl");
  for (const auto& p : published) {
    std::vector<double> ours;
    for (const auto& row : runs.rows)
      if (col(row, "method") == p.method && col(row, "dataset") == p.dataset && col(row, "status") == "ok")
        ours.push_back(parse_number(col(row, p.metric)));
    t.row({p.method, p.dataset, p.metric, format_fixed(p.value, 4),
           format_fixed(median_of_finite(ours), 4, "n/a (not run)"), p.source});
  }
  return "## Published figures beside ours\n\n" + t.str();
}

}  // namespace rgbd
