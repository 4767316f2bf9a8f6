#include "harness/runner/summary.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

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

}  // namespace

std::string comparison_summary(const CsvTable& runs) {
  auto col = [&](const std::vector<std::string>& row, const std::string& name) -> std::string {
    const int c = runs.column(name);
    return c < 0 ? std::string() : row[c];
  };
  std::vector<std::string> methods, datasets;
  auto remember = [](std::vector<std::string>& list, const std::string& v) {
    if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(v);
  };
  // (method, dataset) -> ok rows; failure notes for those without.
  std::map<std::pair<std::string, std::string>, std::vector<const std::vector<std::string>*>> ok;
  std::map<std::pair<std::string, std::string>, std::string> why;
  std::map<std::string, std::string> split;  // dataset -> tune / test / ""
  for (const auto& row : runs.rows) {
    const std::string m = col(row, "method"), d = col(row, "dataset");
    remember(methods, m);
    remember(datasets, d);
    split[d] = col(row, "split");
    if (col(row, "status") == "ok") ok[{m, d}].push_back(&row);
    else why[{m, d}] = col(row, "note");
  }
  if (methods.size() < 2) return "";
  // Per-frame and per-pair times are thread time, so nearly independent of the thread count: shown at the
  // lowest count run (1 where the experiment has a serial run).
  int lowest = 0;
  for (const auto& row : runs.rows) {
    const int t = int(parse_number(col(row, "threads")));
    if (t > 0 && (lowest == 0 || t < lowest)) lowest = t;
  }
  if (lowest == 0) lowest = 1;

  using Rows = std::vector<const std::vector<std::string>*>;
  auto median_where = [&](const Rows& rows, const std::string& name, std::function<bool(int)> threads_ok) {
    std::vector<double> v;
    for (auto* r : rows)
      if (threads_ok(int(parse_number(col(*r, "threads"))))) v.push_back(parse_number(col(*r, name)));
    return median_of_finite(v);
  };
  auto any = [](int) { return true; };
  auto med = [&](const std::string& name, double scale = 1.0) {
    return [=](const Rows& rows) { return scale * median_where(rows, name, any); };
  };
  auto at_threads = [&](const std::string& name, int t) {
    return [=](const Rows& rows) { return median_where(rows, name, [t](int x) { return x == t; }); };
  };
  std::vector<Column> columns = {
      {"ATE RMSE [cm]", 2, false, med("ate_rmse_m", 100), "ate_rmse_lo_m", "ate_rmse_hi_m", 100},
      {"RPE 1 frame trans mean [cm]", 2, false, med("rpe_f_trans_mean_m", 100)},
      {"RPE 1 frame rot mean [deg]", 3, false, med("rpe_f_rot_mean_deg")},
      {"RPE 1 s trans RMSE [cm]", 2, false, med("rpe_s_trans_rmse_m", 100), "rpe_s_trans_rmse_lo_m", "rpe_s_trans_rmse_hi_m", 100},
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
  if (runs.column("child_peak_rss_mib") < 0) columns.pop_back();
  if (runs.column("heap_peak_mib") < 0) columns.pop_back();

  std::string md = "## Comparison summary (medians over repeats; ms: thread time at " + std::to_string(lowest) +
                   (lowest == 1 ? " thread" : " threads") + "; best in bold)\n\n"
                   "Columns with [95% interval] (ATE and RPE 1 s: moving-block bootstrap over the trajectory; pairs "
                   "ok: Wilson): the best is bold only when its interval does not overlap the runner-up's; otherwise "
                   "≈ marks every method whose interval overlaps the best's (a tie at this sample size). The other "
                   "columns have no interval and bold the best value.\n";
  for (const auto& d : datasets) {
    const bool tuned = split[d] == "tune";
    md += "\n### " + d + (tuned ? " † (tune split: defaults were chosen on these frames; fitted numbers)" : "") +
          "\n\n| method |";
    std::string rule = "|---|";
    for (const auto& c : columns) md += " " + c.title + " |", rule += "---:|";
    md += "\n" + rule + "\n";
    std::vector<std::vector<double>> values, los, his;  // per method with ok runs
    std::vector<std::string> shown;
    for (const auto& m : methods) {
      auto it = ok.find({m, d});
      if (it == ok.end()) continue;
      std::vector<double> v, lo, hi;
      for (const auto& c : columns) {
        v.push_back(c.value(it->second));
        const auto& first = *it->second.front();
        lo.push_back(c.lo.empty() ? NAN : c.scale * parse_number(col(first, c.lo)));
        hi.push_back(c.hi.empty() ? NAN : c.scale * parse_number(col(first, c.hi)));
      }
      values.push_back(v), los.push_back(lo), his.push_back(hi);
      shown.push_back(m);
    }
    // Per column: the best method, and with intervals whether the runner-up's interval overlaps its own.
    std::vector<int> best(columns.size(), -1);
    std::vector<bool> separated(columns.size(), true);
    for (size_t c = 0; c < columns.size(); ++c) {
      auto better = [&](size_t i, size_t j) {
        return columns[c].higher_is_better ? values[i][c] > values[j][c] : values[i][c] < values[j][c];
      };
      int runner_up = -1;
      for (size_t i = 0; i < values.size(); ++i) {
        if (!std::isfinite(values[i][c])) continue;
        if (best[c] < 0 || better(i, size_t(best[c]))) runner_up = best[c], best[c] = int(i);
        else if (runner_up < 0 || better(i, size_t(runner_up))) runner_up = int(i);
      }
      if (best[c] >= 0 && runner_up >= 0 && !columns[c].lo.empty()) {
        const size_t b = size_t(best[c]), r = size_t(runner_up);
        // Without both intervals (older results folders) the best is bolded as before.
        separated[c] = !(std::isfinite(los[b][c]) && std::isfinite(los[r][c])) ||
                       !overlap(los[b][c], his[b][c], los[r][c], his[r][c]);
      }
    }
    for (size_t i = 0; i < shown.size(); ++i) {
      md += "| " + shown[i] + " |";
      for (size_t c = 0; c < columns.size(); ++c) {
        std::string cell = format_fixed(values[i][c], columns[c].digits, "–");
        if (std::isfinite(values[i][c]) && std::isfinite(los[i][c]))
          cell += " [" + format_fixed(los[i][c], columns[c].digits) + ", " + format_fixed(his[i][c], columns[c].digits) + "]";
        const int b = best[c];
        const bool is_best = b >= 0 && values.size() > 1 &&
                             format_fixed(values[i][c], columns[c].digits) == format_fixed(values[size_t(b)][c], columns[c].digits);
        const bool tied = b >= 0 && values.size() > 1 && !columns[c].lo.empty() && !separated[c] &&
                          std::isfinite(los[i][c]) && std::isfinite(los[size_t(b)][c]) &&
                          overlap(los[i][c], his[i][c], los[size_t(b)][c], his[size_t(b)][c]);
        if (!columns[c].lo.empty()) md += " " + (tied ? "≈ " + cell : is_best && separated[c] ? "**" + cell + "**" : cell) + " |";
        else md += " " + (is_best ? "**" + cell + "**" : cell) + " |";
      }
      md += "\n";
    }
    for (const auto& m : methods) {
      if (ok.count({m, d})) continue;
      const auto w = why.find({m, d});
      std::string reason = w == why.end() ? std::string("not run") : w->second;
      std::replace(reason.begin(), reason.end(), '|', '/');
      md += "| " + m + " | n/a: " + reason + " |";
      for (size_t c = 1; c < columns.size(); ++c) md += " |";
      md += "\n";
    }
  }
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
  std::string rows;
  for (const auto& m : methods) {
    if (!tune.count(m) || !test.count(m)) continue;
    const Side &a = tune[m], &b = test[m];
    const double ta = ate(a), tb = ate(b);
    const double sa = a.with_gt > 0 ? a.ok / a.with_gt : NAN, sb = b.with_gt > 0 ? b.ok / b.with_gt : NAN;
    rows += "| " + m + " | " + std::to_string(a.ate_by_dataset.size()) + " / " + std::to_string(b.ate_by_dataset.size()) +
            " | " + format_fixed(100 * ta, 2, "–") + " | " + format_fixed(100 * tb, 2, "–") + " | " +
            format_fixed(tb / ta, 2, "–") + " | " + format_fixed(100 * sa, 1, "–") + "% | " + format_fixed(100 * sb, 1, "–") +
            "% | " + format_fixed(100 * (sb - sa), 1, "–") + " |\n";
  }
  if (rows.empty()) return "";
  return "## Tune split vs test split (experiments/splits.yaml)\n\n"
         "Defaults chosen by measuring were chosen on the tune split only; the test split is other stretches of "
         "recordings and other scenes. ATE: the median over the split's datasets of each dataset's median RMSE over "
         "repeats and thread counts; success: pairs within the thresholds over all of the split's pairs. A ratio above "
         "1 is the generalisation gap: the method does worse on data its defaults never saw (datasets differ in "
         "difficulty too, so read it beside the per-dataset tables).\n\n"
         "| method | datasets tune / test | ATE tune [cm] | ATE test [cm] | test / tune | success tune | success test | "
         "test - tune [points] |\n|---|---:|---:|---:|---:|---:|---:|---:|\n" + rows;
}

}  // namespace rgbd
