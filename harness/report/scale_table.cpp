#include "harness/report/scale_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include "harness/core/error.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/metrics/stats.hpp"

namespace rgbd {
namespace {

struct Column {
  const char* name;
  const char* heading;
};
constexpr Column kColumns[] = {{"frame_phase_s", "frames [s]"},
                               {"pair_phase_s", "pairs [s]"},
                               {"global_phase_s", "global [s]"},
                               {"total_s", "total [s]"},
                               {"heap_peak_mib", "heap peak [MiB]"}};

struct Cell {
  long frames;
  const std::vector<std::string>* row;
};

std::string cell_state(const CsvTable& runs, const std::vector<std::string>& row) {
  if (row[runs.column("status")] == "ok") return "ok";
  const int note = runs.column("note");
  return note >= 0 && row[note].find("timeout") != std::string::npos ? "timed out" : "failed";
}

/// The exponent of one column over the finished lengths with a positive value; "–" with fewer than two.
std::string exponent_cell(const CsvTable& runs, const std::vector<Cell>& finished, int column) {
  std::vector<double> n, y;
  for (const auto& c : finished)
    if (const double v = parse_number((*c.row)[column]); std::isfinite(v) && v > 0) {
      n.push_back(double(c.frames));
      y.push_back(v);
    }
  const double b = n.size() >= 2 ? growth_exponent(n, y) : NAN;
  if (!std::isfinite(b)) return "\u2013";
  const std::string text = format_fixed(b, 2);
  return b > kScaleExponentLimit ? "**" + text + "**" : text;
}

}  // namespace

std::string scale_table_markdown(const CsvTable& runs) {
  for (const char* needed : {"method", "dataset", "status"})
    if (runs.column(needed) < 0) throw InputError(std::string("runs.csv: no column '") + needed + "'");
  std::map<std::string, std::vector<Cell>> by_method;  // in name order, as the rows print
  std::vector<std::string> order;
  const std::regex length(R"(.*_n(\d+)$)");
  for (const auto& row : runs.rows) {
    std::smatch m;
    if (!std::regex_match(row[runs.column("dataset")], m, length)) continue;
    const std::string& method = row[runs.column("method")];
    if (!by_method.count(method)) order.push_back(method);
    by_method[method].push_back({std::stol(m[1]), &row});
  }
  std::vector<std::string> header{"method", "frames", "state"};
  for (const auto& c : kColumns) header.push_back(c.heading);
  MarkdownTable table(header, "lll" + std::string(std::size(kColumns), 'r'));
  for (const auto& method : order) {
    auto& cells = by_method[method];
    std::stable_sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.frames < b.frames; });
    std::vector<Cell> finished;
    std::string sizes;
    for (const auto& c : cells) {
      const std::string state = cell_state(runs, *c.row);
      std::vector<std::string> out{method, std::to_string(c.frames), state};
      for (const auto& col : kColumns) {
        const int i = runs.column(col.name);
        out.push_back(format_cell(i < 0 ? NAN : parse_number((*c.row)[i]), 1));
      }
      table.row(out);
      if (state == "ok") {
        finished.push_back(c);
        sizes += (sizes.empty() ? "" : ", ") + std::to_string(c.frames);
      }
    }
    std::vector<std::string> fit{method, "exponent", "over " + (sizes.empty() ? "no finished size" : sizes)};
    for (const auto& col : kColumns) {
      const int i = runs.column(col.name);
      fit.push_back(i < 0 ? "\u2013" : exponent_cell(runs, finished, i));
    }
    table.row(fit);
  }
  return "# Cost against the sequence length\n\nWritten by `rgbd-bench scale-table` from `runs.csv` of this folder "
         "(`scripts/scale.sh`). Exponents above " +
         format_fixed(kScaleExponentLimit, 1) +
         " in bold; a size that timed out or failed is left out of its method's fit.\n\n" + table.str();
}

}  // namespace rgbd
