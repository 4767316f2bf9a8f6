#include "harness/report/leaderboard.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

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
  const int c_cached = runs.column("load_cached_fraction");
  struct Acc {
    LeaderboardRow row;
    int lowest_threads = 1 << 30;
    std::map<int, std::vector<double>> fps;
    std::map<int, std::map<std::string, double>> total;  ///< threads -> repeat -> total_s
    std::map<int, std::vector<double>> heap, child;      ///< threads -> per repeat
    std::vector<double> cached;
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
    if (c_cached >= 0) a.cached.push_back(parse_number(r[c_cached]));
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
    a.row.load_cached = median_of_finite(a.cached);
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

namespace {

/// Columns a terminal shows as one character per code point (the table holds "–" and "†").
size_t display_width(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

}  // namespace

/// What fps counts: always the load stage; whether that stage decoded the images or read them back ("" for runs
/// that do not say).
static std::string fps_footnote(const std::vector<LeaderboardRow>& rows) {
  size_t cached = 0, decoded = 0;
  for (const auto& r : rows)
    if (std::isfinite(r.load_cached)) cached += r.load_cached > 0.5, decoded += !(r.load_cached > 0.5);
  if (cached + decoded == 0) return "";  // a folder from before runs.csv said
  return std::string("* fps: frames / wall time, the load stage included; its frames ") +
         (decoded == 0  ? "read from the frame cache (decoded once before the cells)"
          : cached == 0 ? "decoded inside the cells"
                        : "read from the frame cache where runs.csv's load_cached_fraction says so");
}

LeaderboardTable leaderboard_table(const std::vector<LeaderboardRow>& rows) {
  std::set<int> threads, speedup_threads;
  for (const auto& r : rows) {
    for (const auto& [t, _] : r.frames_per_s) threads.insert(t);
    if (std::isfinite(r.speedup)) speedup_threads.insert(r.speedup_threads);
  }
  // One thread count for every speedup: it goes in the header, not in each cell.
  const bool one_count = speedup_threads.size() == 1;
  LeaderboardTable t;
  t.header = {"method", "dataset", "ATE RMSE [cm] (95% interval)", "pairs in bounds"};
  for (int n : threads) t.header.push_back("fps @" + std::to_string(n) + "t");
  t.header.push_back(one_count ? "speedup @" + std::to_string(*speedup_threads.begin()) + "t" : "speedup");
  t.header.push_back("memory [MiB]");
  bool no_interval = false;
  for (const auto& r : rows) {
    std::vector<std::string> c = {r.method, r.dataset};
    std::vector<double> v = {NAN, NAN, r.ate_m * 100, r.pairs_with_gt ? double(r.pairs_gt_ok) / r.pairs_with_gt : NAN};
    std::string ate = std::isfinite(r.ate_m) ? format_fixed(r.ate_m * 100, 2) : "– (" + r.status + ")";
    if (std::isfinite(r.ate_m) && std::isfinite(r.ate_lo_m) && std::isfinite(r.ate_hi_m))
      ate += " (" + format_fixed(r.ate_lo_m * 100, 2) + "-" + format_fixed(r.ate_hi_m * 100, 2) + ")";
    c.push_back(ate);
    c.push_back(std::to_string(r.pairs_gt_ok) + " / " + std::to_string(r.pairs_with_gt));
    for (int n : threads) {
      const auto it = r.frames_per_s.find(n);
      c.push_back(it == r.frames_per_s.end() ? "–" : format_fixed(it->second, 2, "–"));
      v.push_back(it == r.frames_per_s.end() ? NAN : it->second);
    }
    std::string sp = "–";
    if (std::isfinite(r.speedup)) {
      sp = format_fixed(r.speedup, 2) + "x" + (one_count ? "" : " @" + std::to_string(r.speedup_threads) + "t");
      const bool interval = std::isfinite(r.speedup_lo) && std::isfinite(r.speedup_hi);
      sp += interval ? " (" + format_fixed(r.speedup_lo, 2) + "-" + format_fixed(r.speedup_hi, 2) + ")" : " *";
      no_interval = no_interval || !interval;
    }
    c.push_back(sp);
    v.push_back(r.speedup);
    std::string mem = std::isfinite(r.heap_mib) ? "heap " + format_fixed(r.heap_mib, 1) : "–";
    if (std::isfinite(r.child_rss_mib)) mem += " + children " + format_fixed(r.child_rss_mib, 1) + " RSS";
    c.push_back(mem);
    v.push_back(std::isfinite(r.heap_mib) ? r.heap_mib + (std::isfinite(r.child_rss_mib) ? r.child_rss_mib : 0) : NAN);
    t.cells.push_back(c);
    t.values.push_back(v);
  }
  if (no_interval)
    t.footnotes.push_back("* speedup without an interval: fewer than 3 repeats paired at 1 and " +
                          std::string(one_count ? std::to_string(*speedup_threads.begin()) : "N") +
                          " threads (the value is the median of their own ratios)");
  if (const std::string fps = fps_footnote(rows); !fps.empty()) t.footnotes.push_back(fps);
  return t;
}

std::string format_leaderboard(const std::vector<LeaderboardRow>& rows) {
  const LeaderboardTable t = leaderboard_table(rows);
  std::vector<size_t> width(t.header.size());
  for (size_t k = 0; k < width.size(); ++k) {
    width[k] = display_width(t.header[k]);
    for (const auto& c : t.cells) width[k] = std::max(width[k], display_width(c[k]));
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for (size_t k = 0; k < cells.size(); ++k)
      out += k + 1 == cells.size() ? cells[k] : cells[k] + std::string(width[k] + 2 - display_width(cells[k]), ' ');
    return out + "\n";
  };
  std::string out = line(t.header);
  for (const auto& c : t.cells) out += line(c);
  for (const auto& f : t.footnotes) out += f + "\n";
  return out;
}

}  // namespace rgbd
