#include "harness/report/leaderboard.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <random>
#include <set>
#include <sstream>

#include "harness/core/error.hpp"
#include "harness/metrics/stats.hpp"
#include "harness/metrics/uncertainty.hpp"

namespace rgbd {

std::vector<LeaderboardRow> leaderboard(const CsvTable& runs) {
  auto col = [&](const char* name) {
    const int c = runs.column(name);
    if (c < 0) throw InputError(std::string("runs.csv: no column '") + name + "'");
    return c;
  };
  const int c_method = col("method"), c_dataset = col("dataset"), c_threads = col("threads"), c_status = col("status"),
            c_ate = col("ate_rmse_m"), c_ok = col("pairs_gt_ok"), c_gt = col("pairs_with_gt"),
            c_fps = col("frames_per_s"), c_total = col("total_s");
  const int c_lo = runs.column("ate_rmse_lo_m"), c_hi = runs.column("ate_rmse_hi_m"), c_rep = runs.column("repeat");
  const int c_heap = runs.column("heap_peak_mib"), c_child = runs.column("child_peak_rss_mib");  // older folders: none
  struct Acc {
    LeaderboardRow row;
    int lowest_threads = 1 << 30;
    std::map<int, std::vector<double>> fps;
    std::map<int, std::map<std::string, double>> total;  ///< threads -> repeat -> total_s
    std::map<int, std::vector<double>> heap, child;       ///< threads -> per repeat
  };
  std::map<std::pair<std::string, std::string>, Acc> by;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& r : runs.rows) {
    const auto key = std::make_pair(r[c_method], r[c_dataset]);
    if (!by.count(key)) order.push_back(key);
    Acc& a = by[key];
    const int threads = std::stoi(r[c_threads]);
    a.fps[threads].push_back(parse_number(r[c_fps]));
    a.heap[threads].push_back(c_heap >= 0 ? parse_number(r[c_heap]) : NAN);
    a.child[threads].push_back(c_child >= 0 ? parse_number(r[c_child]) : NAN);
    a.total[threads][c_rep >= 0 ? r[c_rep] : std::to_string(a.total[threads].size())] = parse_number(r[c_total]);
    if (threads < a.lowest_threads) {  // accuracy from the serial run: deterministic for any thread count
      a.lowest_threads = threads;
      a.row.method = r[c_method];
      a.row.dataset = r[c_dataset];
      a.row.status = r[c_status];
      a.row.ate_m = parse_number(r[c_ate]);
      a.row.ate_lo_m = c_lo >= 0 ? parse_number(r[c_lo]) : NAN;
      a.row.ate_hi_m = c_hi >= 0 ? parse_number(r[c_hi]) : NAN;
      a.row.pairs_gt_ok = int(std::lround(std::isfinite(parse_number(r[c_ok])) ? parse_number(r[c_ok]) : 0));
      a.row.pairs_with_gt = int(std::lround(std::isfinite(parse_number(r[c_gt])) ? parse_number(r[c_gt]) : 0));
    }
  }
  std::vector<LeaderboardRow> rows;
  for (const auto& key : order) {
    Acc& a = by[key];
    for (auto& [t, v] : a.fps) a.row.frames_per_s[t] = median_of_finite(v);
    a.row.heap_mib = median_of_finite(a.heap[a.lowest_threads]);
    a.row.child_rss_mib = median_of_finite(a.child[a.lowest_threads]);
    a.row.speedup = a.row.speedup_lo = a.row.speedup_hi = NAN;
    if (a.total.size() > 1 && a.total.begin()->first == 1) {
      const auto& [tmax, totals] = *a.total.rbegin();
      std::vector<double> serial, parallel;  // paired by repeat
      for (const auto& [repeat, t1] : a.total.begin()->second)
        if (const auto p = totals.find(repeat); p != totals.end()) serial.push_back(t1), parallel.push_back(p->second);
      const PairedSpeedup s = paired_speedup(serial, parallel, 1);
      a.row.speedup = s.value;
      a.row.speedup_threads = tmax;
      a.row.speedup_lo = s.interval.lo, a.row.speedup_hi = s.interval.hi;
    }
    rows.push_back(a.row);
  }
  // Datasets in runs.csv's order, each sorted by ATE (runs without one last).
  std::map<std::string, size_t> dataset_order;
  for (const auto& key : order) dataset_order.try_emplace(key.second, dataset_order.size());
  std::stable_sort(rows.begin(), rows.end(), [&](const LeaderboardRow& x, const LeaderboardRow& y) {
    if (x.dataset != y.dataset) return dataset_order[x.dataset] < dataset_order[y.dataset];
    const bool fx = std::isfinite(x.ate_m), fy = std::isfinite(y.ate_m);
    if (fx != fy) return fx;
    return fx && x.ate_m < y.ate_m;
  });
  return rows;
}

std::string format_leaderboard(const std::vector<LeaderboardRow>& rows) {
  std::set<int> threads;
  for (const auto& r : rows)
    for (const auto& [t, _] : r.frames_per_s) threads.insert(t);
  size_t wm = 6, wd = 7;
  for (const auto& r : rows) wm = std::max(wm, r.method.size()), wd = std::max(wd, r.dataset.size());
  std::ostringstream o;
  o << std::left << std::setw(int(wm) + 2) << "method" << std::setw(int(wd) + 2) << "dataset" << std::setw(30)
    << "ATE RMSE [cm] (95% interval)" << std::setw(16) << "pairs in bounds";
  for (int t : threads) o << std::setw(12) << ("fps @" + std::to_string(t) + "t");
  o << std::setw(28) << "speedup" << "memory [MiB]\n";
  for (const auto& r : rows) {
    std::string ate = std::isfinite(r.ate_m) ? format_fixed(r.ate_m * 100, 2) : "– (" + r.status + ")";
    if (std::isfinite(r.ate_m) && std::isfinite(r.ate_lo_m) && std::isfinite(r.ate_hi_m))
      ate += " (" + format_fixed(r.ate_lo_m * 100, 2) + "-" + format_fixed(r.ate_hi_m * 100, 2) + ")";
    o << std::left << std::setw(int(wm) + 2) << r.method << std::setw(int(wd) + 2) << r.dataset << std::setw(30) << ate
      << std::setw(16) << (std::to_string(r.pairs_gt_ok) + " / " + std::to_string(r.pairs_with_gt));
    for (int t : threads) {
      const auto it = r.frames_per_s.find(t);
      o << std::setw(12) << (it == r.frames_per_s.end() ? "–" : format_fixed(it->second, 2, "–"));
    }
    std::string sp = "–";
    if (std::isfinite(r.speedup)) {
      sp = format_fixed(r.speedup, 2) + "x (" + std::to_string(r.speedup_threads) + "t";
      sp += std::isfinite(r.speedup_lo) ? "; " + format_fixed(r.speedup_lo, 2) + "-" + format_fixed(r.speedup_hi, 2) + ")"
                                        : "; < 3 repeats, no interval)";
    }
    std::string mem = std::isfinite(r.heap_mib) ? "heap " + format_fixed(r.heap_mib, 1) : "–";
    if (std::isfinite(r.child_rss_mib)) mem += " + children " + format_fixed(r.child_rss_mib, 1) + " RSS";
    o << std::setw(28) << sp << mem << "\n";
  }
  return o.str();
}

}  // namespace rgbd
