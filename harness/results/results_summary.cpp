#include "harness/results/results_summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "harness/io/atomic_file.hpp"
#include "harness/metrics/stats.hpp"
#include "harness/metrics/uncertainty.hpp"
#include "harness/results/mesh_summary.hpp"
#include "harness/results/results_schema.hpp"

namespace rgbd {
namespace {

using Row = std::vector<std::string>;

/// The accuracy columns and their interval columns (results/SCHEMA.md).
const std::vector<std::array<const char*, 3>> kWithInterval = {
    {"ate_rmse_m", "ate_rmse_lo_m", "ate_rmse_hi_m"},
    {"success_rate", "success_rate_lo", "success_rate_hi"},
    {"rpe_f_trans_rmse_m", "rpe_f_trans_rmse_lo_m", "rpe_f_trans_rmse_hi_m"},
    {"rpe_s_trans_rmse_m", "rpe_s_trans_rmse_lo_m", "rpe_s_trans_rmse_hi_m"}};

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json results_summary(const CsvTable& runs, uint64_t seed) {
  auto col = [&](const Row& r, const std::string& name) {
    const int c = runs.column(name);
    return c < 0 ? std::string() : r[c];
  };
  auto value = [&](const Row& r, const std::string& name) { return parse_number(col(r, name)); };
  // (method, dataset) in runs.csv's order, then threads.
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::map<int, std::vector<const Row*>>> ok;
  std::map<std::pair<std::string, std::string>, std::string> split;
  std::map<std::tuple<std::string, std::string, int>, int> failed;
  for (const auto& r : runs.rows) {
    const auto key = std::make_pair(col(r, "method"), col(r, "dataset"));
    if (!ok.count(key)) order.push_back(key), ok[key];
    split[key] = col(r, "split");
    const int threads = std::atoi(col(r, "threads").c_str());
    if (col(r, "status") == "ok") ok[key][threads].push_back(&r);
    else ++failed[{key.first, key.second, threads}];
  }
  nlohmann::json cells = nlohmann::json::array(), speedups = nlohmann::json::array();
  for (const auto& key : order) {
    for (const auto& [threads, rows] : ok[key]) {
      nlohmann::json c{{"method", key.first}, {"dataset", key.second}, {"split", split[key]}, {"threads", threads},
                       {"repeats_ok", rows.size()}, {"repeats_failed", failed[{key.first, key.second, threads}]}};
      // Deterministic columns: every declared one the rows have, from the first repeat; a repeat that
      // disagrees would be a determinism bug, and is said so rather than averaged away.
      for (const auto& h : runs.header) {
        const ColumnSpec* spec = find_column(runs_schema(), h);
        if (!spec || !spec->deterministic || spec->type == "text" || h.find("_lo") != std::string::npos ||
            h.find("_hi") != std::string::npos || h == "threads" || h == "repeat")
          continue;
        const double v = value(*rows.front(), h);
        if (!std::isfinite(v)) continue;
        bool same = true;
        for (const auto* r : rows) same = same && (value(*r, h) == v || (!std::isfinite(value(*r, h)) && !std::isfinite(v)));
        c["accuracy"][h] = same ? nlohmann::json(v) : nlohmann::json{{"first_repeat", v}, {"differs_between_repeats", true}};
      }
      for (const auto& [name, lo, hi] : kWithInterval)
        if (c.contains("accuracy") && c["accuracy"].contains(name))
          c["interval"][name] = {number_or_null(value(*rows.front(), lo)), number_or_null(value(*rows.front(), hi))};
      for (const char* m : {"total_s", "frames_per_s", "frame_ms_median", "pair_ms_median", "peak_rss_mib"}) {
        std::vector<double> v;
        for (const auto* r : rows)
          if (std::isfinite(value(*r, m))) v.push_back(value(*r, m));
        if (v.empty()) continue;
        c["measured"][m] = {{"median", median(v)}, {"min", *std::min_element(v.begin(), v.end())},
                            {"max", *std::max_element(v.begin(), v.end())}, {"repeats", v.size()}};
      }
      cells.push_back(c);
    }
    const auto& by_threads = ok[key];
    if (by_threads.size() < 2 || by_threads.begin()->first != 1) continue;
    for (const auto& [threads, rows] : by_threads) {
      if (threads == 1) continue;
      std::vector<double> serial, parallel;
      for (const auto* s : by_threads.at(1))
        for (const auto* p : rows)
          if (col(*s, "repeat") == col(*p, "repeat")) serial.push_back(value(*s, "total_s")), parallel.push_back(value(*p, "total_s"));
      const PairedSpeedup sp = paired_speedup(serial, parallel, seed);
      speedups.push_back({{"method", key.first}, {"dataset", key.second}, {"split", split[key]}, {"threads", threads},
                          {"speedup", number_or_null(sp.value)}, {"lo", number_or_null(sp.interval.lo)},
                          {"hi", number_or_null(sp.interval.hi)}, {"paired_repeats", sp.repeats}});
    }
  }
  return {{"results_schema_version", kResultsSchemaVersion},
          {"speedup_definition", "median over the repeats of each repeat's own serial / parallel total_s ratio; "
                                 "95% percentile bootstrap over the repeats (null with fewer than 3 paired)"},
          {"cells", cells},
          {"speedups", speedups}};
}

void write_results_summary(const std::string& dir) {
  const auto runs = std::filesystem::path(dir) / "runs.csv";
  if (!std::filesystem::exists(runs)) return;
  nlohmann::json summary = results_summary(read_csv(runs.string()));
  if (auto meshes = mesh_summary(dir); !meshes.is_null()) summary["meshes"] = std::move(meshes);
  write_file_atomic((std::filesystem::path(dir) / "summary.json").string(), summary.dump(1) + "\n");
}

}  // namespace rgbd
