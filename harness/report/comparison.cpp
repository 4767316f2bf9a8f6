#include "harness/report/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "harness/io/markdown_table.hpp"

namespace rgbd {
namespace {

struct Column {
  std::string title;
  int digits;
  bool higher_is_better;
  std::function<double(const std::vector<const std::vector<std::string>*>&)> value;  ///< NaN = not available
  std::string lo, hi;  ///< runs.csv columns of its 95% interval (accuracy is the same in every repeat); "" = none
  double scale = 1;
};

bool overlap(double lo_a, double hi_a, double lo_b, double hi_b) { return lo_a <= hi_b && lo_b <= hi_a; }

using CsvRow = std::vector<std::string>;
using Rows = std::vector<const CsvRow*>;

/// runs.csv grouped for the comparison: methods and datasets in order of appearance, the ok runs of each
/// (method, dataset), the failure note of those without, each dataset's split, the lowest thread count.
struct Comparison {
  const CsvTable& runs;
  std::vector<std::string> methods, datasets;
  std::map<std::pair<std::string, std::string>, Rows> ok;
  std::map<std::pair<std::string, std::string>, std::string> why;
  std::map<std::string, std::string> split;  ///< dataset -> tune / test / ""
  int lowest = 1;

  std::string col(const CsvRow& row, const std::string& name) const {
    const int c = runs.column(name);
    return c < 0 ? std::string() : row[c];
  }
};

Comparison group_runs(const CsvTable& runs) {
  Comparison g{runs, {}, {}, {}, {}, {}, 0};
  auto remember = [](std::vector<std::string>& list, const std::string& v) {
    if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(v);
  };
  for (const auto& row : runs.rows) {
    const std::string m = g.col(row, "method"), d = g.col(row, "dataset");
    remember(g.methods, m);
    remember(g.datasets, d);
    g.split[d] = g.col(row, "split");
    if (g.col(row, "status") == "ok")
      g.ok[{m, d}].push_back(&row);
    else
      g.why[{m, d}] = g.col(row, "note");
    // Per-frame and per-pair times are thread time, so nearly independent of the thread count: shown at
    // the lowest count run (1 where the experiment has a serial run).
    const int t = int(parse_number(g.col(row, "threads")));
    if (t > 0 && (g.lowest == 0 || t < g.lowest)) g.lowest = t;
  }
  if (g.lowest == 0) g.lowest = 1;
  return g;
}

std::vector<Column> comparison_columns(const Comparison& g) {
  auto median_where = [&g](const Rows& rows, const std::string& name, std::function<bool(int)> threads_ok) {
    std::vector<double> v;
    for (auto* r : rows)
      if (threads_ok(int(parse_number(g.col(*r, "threads"))))) v.push_back(parse_number(g.col(*r, name)));
    return median_of_finite(v);
  };
  auto med = [=](const std::string& name, double scale = 1.0) {
    return [=](const Rows& rows) { return scale * median_where(rows, name, [](int) { return true; }); };
  };
  auto at_threads = [=](const std::string& name, int t) {
    return [=](const Rows& rows) { return median_where(rows, name, [t](int x) { return x == t; }); };
  };
  const int lowest = g.lowest;
  std::vector<Column> columns = {
      {"ATE RMSE [cm]", 2, false, med("ate_rmse_m", 100), "ate_rmse_lo_m", "ate_rmse_hi_m", 100},
      {"RPE 1 frame trans mean [cm]", 2, false, med("rpe_f_trans_mean_m", 100)},
      {"RPE 1 frame rot mean [deg]", 3, false, med("rpe_f_rot_mean_deg")},
      {"RPE 1 s trans RMSE [cm]", 2, false, med("rpe_s_trans_rmse_m", 100), "rpe_s_trans_rmse_lo_m",
       "rpe_s_trans_rmse_hi_m", 100},
      {"RPE 1 s rot RMSE [deg]", 3, false, med("rpe_s_rot_rmse_deg")},
      {"pairs ok [%]", 1, true, med("success_rate", 100), "success_rate_lo", "success_rate_hi", 100},
      {"ms / frame median", 1, false, at_threads("frame_ms_median", lowest)},
      {"ms / frame p90", 1, false, at_threads("frame_ms_p90", lowest)},
      {"ms / pair median", 1, false, at_threads("pair_ms_median", lowest)},
      {"ms / pair p90", 1, false, at_threads("pair_ms_p90", lowest)},
      {"frames / s, 1 thread", 2, true, at_threads("frames_per_s", 1)},
      {"frames / s, 2 threads", 2, true, at_threads("frames_per_s", 2)},
      {"peak RSS [MiB]", 0, false, med("peak_rss_mib")},
      {"heap peak [MiB]", 1, false, med("heap_peak_mib")},
      {"children's peak RSS [MiB]", 0, false, med("child_peak_rss_mib")},
  };
  // Memory columns only where the folder records them (older folders: no heap; in-process methods: no children).
  if (g.runs.column("child_peak_rss_mib") < 0) columns.pop_back();
  if (g.runs.column("heap_peak_mib") < 0) columns.pop_back();
  return columns;
}

/// One dataset's values: per shown method (those with ok runs) each column's value and interval.
struct DatasetValues {
  std::vector<std::string> shown;
  std::vector<std::vector<double>> values, los, his;
};

DatasetValues dataset_values(const Comparison& g, const std::vector<Column>& columns, const std::string& d) {
  DatasetValues out;
  for (const auto& m : g.methods) {
    auto it = g.ok.find({m, d});
    if (it == g.ok.end()) continue;
    std::vector<double> v, lo, hi;
    for (const auto& c : columns) {
      v.push_back(c.value(it->second));
      const auto& first = *it->second.front();
      lo.push_back(c.lo.empty() ? NAN : c.scale * parse_number(g.col(first, c.lo)));
      hi.push_back(c.hi.empty() ? NAN : c.scale * parse_number(g.col(first, c.hi)));
    }
    out.values.push_back(v), out.los.push_back(lo), out.his.push_back(hi);
    out.shown.push_back(m);
  }
  return out;
}

/// Column c's best method (-1: none), and with intervals whether the runner-up's interval overlaps its own.
std::pair<int, bool> best_of_column(const DatasetValues& v, const Column& column, size_t c) {
  auto better = [&](size_t i, size_t j) {
    return column.higher_is_better ? v.values[i][c] > v.values[j][c] : v.values[i][c] < v.values[j][c];
  };
  int best = -1, runner_up = -1;
  for (size_t i = 0; i < v.values.size(); ++i) {
    if (!std::isfinite(v.values[i][c])) continue;
    if (best < 0 || better(i, size_t(best)))
      runner_up = best, best = int(i);
    else if (runner_up < 0 || better(i, size_t(runner_up)))
      runner_up = int(i);
  }
  bool separated = true;
  if (best >= 0 && runner_up >= 0 && !column.lo.empty()) {
    const size_t b = size_t(best), r = size_t(runner_up);
    // Without both intervals (older results folders) the best is bolded as before.
    separated = !(std::isfinite(v.los[b][c]) && std::isfinite(v.los[r][c])) ||
                !overlap(v.los[b][c], v.his[b][c], v.los[r][c], v.his[r][c]);
  }
  return {best, separated};
}

/// Method i's cell of column c: the value with its interval, bold when best (and, with intervals,
/// separated from the runner-up), ≈ when its interval overlaps an unseparated best's.
std::string comparison_cell(const DatasetValues& v, const Column& column, size_t i, size_t c, int b, bool separated) {
  std::string cell = format_fixed(v.values[i][c], column.digits, "–");
  if (std::isfinite(v.values[i][c]) && std::isfinite(v.los[i][c]))
    cell += " [" + format_fixed(v.los[i][c], column.digits) + ", " + format_fixed(v.his[i][c], column.digits) + "]";
  const bool is_best =
      b >= 0 && v.values.size() > 1 &&
      format_fixed(v.values[i][c], column.digits) == format_fixed(v.values[size_t(b)][c], column.digits);
  if (column.lo.empty()) return is_best ? "**" + cell + "**" : cell;
  const bool tied = b >= 0 && v.values.size() > 1 && !separated && std::isfinite(v.los[i][c]) &&
                    std::isfinite(v.los[size_t(b)][c]) &&
                    overlap(v.los[i][c], v.his[i][c], v.los[size_t(b)][c], v.his[size_t(b)][c]);
  return tied ? "≈ " + cell : is_best && separated ? "**" + cell + "**" : cell;
}

std::string dataset_table(const Comparison& g, const std::vector<Column>& columns, const std::string& d) {
  const std::string& split = g.split.at(d);
  const std::string note = split == "tune" ? " † (tune split: defaults were chosen on these frames; fitted numbers)"
                           : split == "mixed" ? " ‡ (mixed: frames from both splits; partly fitted numbers)"
                                              : "";
  std::string md = "\n### " + d + note + "\n\n";
  std::vector<std::string> header = {"method"};
  for (const auto& c : columns) header.push_back(c.title);
  MarkdownTable t(header, "l" + std::string(columns.size(), 'r'));
  const DatasetValues v = dataset_values(g, columns, d);
  std::vector<std::pair<int, bool>> best;
  for (size_t c = 0; c < columns.size(); ++c) best.push_back(best_of_column(v, columns[c], c));
  for (size_t i = 0; i < v.shown.size(); ++i) {
    std::vector<std::string> cells = {v.shown[i]};
    for (size_t c = 0; c < columns.size(); ++c)
      cells.push_back(comparison_cell(v, columns[c], i, c, best[c].first, best[c].second));
    t.row(cells);
  }
  for (const auto& m : g.methods) {
    if (g.ok.count({m, d})) continue;
    const auto w = g.why.find({m, d});
    std::string reason = w == g.why.end() ? std::string("not run") : w->second;
    std::replace(reason.begin(), reason.end(), '|', '/');
    std::vector<std::string> cells(header.size());
    cells[0] = m;
    cells[1] = "n/a: " + reason;
    t.row(cells);
  }
  return md + t.str();
}

}  // namespace

std::string comparison_summary(const CsvTable& runs) {
  const Comparison g = group_runs(runs);
  if (g.methods.size() < 2) return "";
  const std::vector<Column> columns = comparison_columns(g);
  std::string md = "## Comparison summary (medians over repeats; ms: thread time at " + std::to_string(g.lowest) +
                   (g.lowest == 1 ? " thread" : " threads") +
                   "; best in bold)\n\n"
                   "Columns with [95% interval] (ATE and RPE 1 s: moving-block bootstrap over the trajectory; pairs "
                   "ok: Wilson): the best is bold only when its interval does not overlap the runner-up's; otherwise "
                   "≈ marks every method whose interval overlaps the best's (a tie at this sample size). The other "
                   "columns have no interval and bold the best value.\n";
  for (const auto& d : g.datasets) md += dataset_table(g, columns, d);
  return md;
}

std::string split_summary(const CsvTable& runs) {
  auto col = [&](const std::vector<std::string>& row, const std::string& name) -> std::string {
    const int c = runs.column(name);
    return c < 0 ? std::string() : row[c];
  };
  struct Side {
    std::map<std::string, std::vector<double>> ate_by_dataset;  ///< per dataset, the repeats' ATE
    double ok = 0, with_gt = 0;
  };
  std::vector<std::string> methods;
  std::map<std::string, Side> tune, test;
  for (const auto& row : runs.rows) {
    if (col(row, "status") != "ok") continue;
    const std::string m = col(row, "method"), sp = col(row, "split");
    if (sp != "tune" && sp != "test") continue;
    if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
    Side& side = (sp == "tune" ? tune : test)[m];
    side.ate_by_dataset[col(row, "dataset")].push_back(parse_number(col(row, "ate_rmse_m")));
    side.ok += parse_number(col(row, "pairs_gt_ok"));
    side.with_gt += parse_number(col(row, "pairs_with_gt"));
  }
  // The median over datasets of each dataset's median ATE: one number per split, robust to one odd set.
  auto ate = [](const Side& s) {
    std::vector<double> per;
    for (const auto& [d, v] : s.ate_by_dataset) per.push_back(median_of_finite(v));
    return median_of_finite(per);
  };
  MarkdownTable t({"method", "datasets tune / test", "ATE tune [cm]", "ATE test [cm]", "test / tune", "success tune",
                   "success test", "test - tune [points]"},
                  "lrrrrrrr");
  for (const auto& m : methods) {
    if (!tune.count(m) || !test.count(m)) continue;
    const Side &a = tune[m], &b = test[m];
    const double ta = ate(a), tb = ate(b);
    const double sa = a.with_gt > 0 ? a.ok / a.with_gt : NAN, sb = b.with_gt > 0 ? b.ok / b.with_gt : NAN;
    t.row({m, std::to_string(a.ate_by_dataset.size()) + " / " + std::to_string(b.ate_by_dataset.size()),
           format_fixed(100 * ta, 2, "–"), format_fixed(100 * tb, 2, "–"), format_fixed(tb / ta, 2, "–"),
           format_fixed(100 * sa, 1, "–") + "%", format_fixed(100 * sb, 1, "–") + "%",
           format_fixed(100 * (sb - sa), 1, "–")});
  }
  if (!t.rows()) return "";
  return "## Tune split vs test split (experiments/splits.yaml)\n\n"
         "Defaults chosen by measuring were chosen on the tune split only; the test split is other stretches of "
         "recordings and other scenes. ATE: the median over the split's datasets of each dataset's median RMSE over "
         "repeats and thread counts; success: pairs within the thresholds over all of the split's pairs. A ratio above "
         "1 is the generalisation gap: the method does worse on data its defaults never saw (datasets differ in "
         "difficulty too, so read it beside the per-dataset tables).\n\n" +
         t.str();
}

}  // namespace rgbd
