#include "harness/report/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/metrics/uncertainty.hpp"

namespace rgbd {
namespace {

/// The gated metrics: lower is better, except the success rate.
const std::vector<std::string> kMetrics = {"ate_rmse_m", "rpe_f_trans_mean_m", "rpe_f_rot_mean_deg",
                                           "rpe_s_trans_rmse_m", "success_rate"};
bool higher_is_better(const std::string& m) { return m == "success_rate"; }

struct Tolerance {
  double relative = 0.02;
  std::map<std::string, double> absolute = {{"ate_rmse_m", 0.001},
                                            {"rpe_f_trans_mean_m", 0.0005},
                                            {"rpe_f_rot_mean_deg", 0.02},
                                            {"rpe_s_trans_rmse_m", 0.001},
                                            {"success_rate", 0.02}};
  double min_speedup = 1.25;  // a lost parallel loop (~1.0x) fails; load noise on 2 vCPUs (down to 1.36x) does not
  /// Time per frame and per pair as a ratio to the reference method's on the same dataset, in the same run:
  /// a ratio may grow by at most this share (the expectations file states the value and its measurement).
  std::string time_reference;
  double time_ratio = 0.15;
  std::string time_why;  ///< the measurement that justifies time_ratio, kept when re-recording
};

/// The gated times: the process's CPU time per frame (load included) and per pair, each over the reference's CPU
/// time per pair. CPU time, because on a shared machine other processes stretch wall time by far more than the
/// slowdowns to catch; the reference's pairs (compute alone) as the yardstick, because its per-frame step is
/// little more than loading, whose time follows the disk and the page cache rather than the CPU.
const std::vector<std::pair<std::string, std::string>> kTimes = {{"frame_time_ratio", "frame_cpu_ms"},
                                                                 {"pair_time_ratio", "pair_cpu_ms"}};
const char* const kYardstick = "pair_cpu_ms";

struct Cell {
  std::string method, dataset;
  std::map<int, std::vector<const std::vector<std::string>*>> by_threads;  ///< ok rows per thread count
};

std::vector<Cell> cells_of(const CsvTable& runs) {
  std::vector<Cell> cells;
  const int m = runs.column("method"), d = runs.column("dataset"), t = runs.column("threads"),
            s = runs.column("status");
  for (const auto& row : runs.rows) {
    auto it = std::find_if(cells.begin(), cells.end(),
                           [&](const Cell& c) { return c.method == row[m] && c.dataset == row[d]; });
    if (it == cells.end()) it = cells.insert(cells.end(), Cell{row[m], row[d], {}});
    if (row[s] == "ok") it->by_threads[int(parse_number(row[t]))].push_back(&row);
  }
  return cells;
}

double median_of(const CsvTable& runs, const std::vector<const std::vector<std::string>*>& rows,
                 const std::string& col) {
  std::vector<double> v;
  for (auto* r : rows) v.push_back(parse_number((*r)[runs.column(col)]));
  return median_of_finite(v);
}

Tolerance read_tolerance(const YAML::Node& root) {
  Tolerance t;
  if (const auto tol = root["tolerance"]) {
    if (tol["relative"]) t.relative = tol["relative"].as<double>();
    if (tol["absolute"])
      for (const auto& kv : tol["absolute"]) t.absolute[kv.first.as<std::string>()] = kv.second.as<double>();
  }
  if (root["min_speedup"]) t.min_speedup = root["min_speedup"].as<double>();
  if (const auto time = root["time"]) {
    if (time["reference"]) t.time_reference = time["reference"].as<std::string>();
    if (time["tolerance"]) t.time_ratio = time["tolerance"].as<double>();
    if (time["tolerance_why"]) t.time_why = time["tolerance_why"].as<std::string>();
  }
  return t;
}

YAML::Node load(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

/// Serial over 2-thread wall time: the median over the repeats of each repeat's own ratio. The plan runs a
/// repeat's serial and 2-thread cells back to back (run_experiment.cpp), so each ratio compares two runs under
/// the same load; a burst of load on a shared machine spoils one or two ratios, which the median drops, where
/// the ratio of the two medians lets one burst decide it. Without a repeat column (or no repeat run at both
/// thread counts) the ratio of the medians.
double gate_speedup(const CsvTable& runs, const std::vector<const std::vector<std::string>*>& serial,
                    const std::vector<const std::vector<std::string>*>& parallel) {
  const int rep = runs.column("repeat"), total = runs.column("total_s");
  std::vector<double> s_times, p_times;
  if (rep >= 0)
    for (const auto* s : serial)
      for (const auto* p : parallel)
        if ((*s)[rep] == (*p)[rep])
          s_times.push_back(parse_number((*s)[total])), p_times.push_back(parse_number((*p)[total]));
  if (s_times.empty()) return median_of(runs, serial, "total_s") / median_of(runs, parallel, "total_s");
  return paired_speedup(s_times, p_times, 1, 0).value;  // no resampling: the gate reads the value alone
}

/// `column` of the cell's serial runs over the reference's yardstick in the serial run of the same repeat (the two ran
/// minutes apart in one process), and the median of those ratios; NaN without a common repeat. Serial runs only: on
/// 2 threads the same work costs some 10% more CPU time (measured in the gate), and a median over both thread counts
/// would flip between the two levels.
double time_ratio(const CsvTable& runs, const Cell& cell, const Cell& reference, const std::string& column) {
  const int rep = runs.column("repeat"), c = runs.column(column), y = runs.column(kYardstick);
  if (c < 0 || y < 0) return NAN;
  const auto serial = cell.by_threads.find(1), ref = reference.by_threads.find(1);
  if (serial == cell.by_threads.end() || ref == reference.by_threads.end()) return NAN;
  std::vector<double> ratios;
  for (const auto* a : serial->second)
    for (const auto* b : ref->second)
      if (rep < 0 || (*a)[rep] == (*b)[rep]) ratios.push_back(parse_number((*a)[c]) / parse_number((*b)[y]));
  return median_of_finite(ratios);
}

const Cell* find_cell(const std::vector<Cell>& cells, const std::string& method, const std::string& dataset) {
  auto it = std::find_if(cells.begin(), cells.end(),
                         [&](const Cell& c) { return c.method == method && c.dataset == dataset; });
  return it == cells.end() ? nullptr : &*it;
}

}  // namespace

namespace {

/// The gate's table, and its count of failing rows.
struct GateTable {
  MarkdownTable table{{"method", "dataset", "metric", "expected", "measured", "delta", "allowed", "verdict"},
                      "lllrrrrl"};
  size_t failures = 0;

  void row(const std::string& m, const std::string& d, const std::string& metric, double e, double v, double allowed,
           const std::string& verdict) {
    table.row({m, d, metric, format_cell(e), format_cell(v),
               std::isfinite(e) && std::isfinite(v) ? format_cell(v - e) : "–", format_cell(allowed), verdict});
    if (verdict.rfind("FAIL", 0) == 0) ++failures;
  }
};

/// Each gated metric of the cell's serial runs against its expectation, and every other thread count against the
/// serial value (determinism: they must agree exactly).
void check_accuracy(GateTable& gate, const CsvTable& runs, const YAML::Node& cell, const Cell& c,
                    const Tolerance& tol) {
  const auto& serial = c.by_threads.at(1);
  for (const auto& metric : kMetrics) {
    if (!cell[metric]) continue;
    const double e = cell[metric].as<double>(), v = median_of(runs, serial, metric);
    const double allowed =
        std::max(tol.absolute.count(metric) ? tol.absolute.at(metric) : 0.0, tol.relative * std::abs(e));
    const double worse = higher_is_better(metric) ? e - v : v - e;
    std::string verdict = "ok";
    if (!std::isfinite(v))
      verdict = "FAIL: not measured";
    else if (worse > allowed)
      verdict = "FAIL: regressed";
    else if (-worse > allowed)
      verdict = "ok (improved: record with --update)";
    gate.row(c.method, c.dataset, metric, e, v, allowed, verdict);
    for (const auto& [threads, rows] : c.by_threads) {
      const double vt = median_of(runs, rows, metric);
      if (threads != 1 && !(vt == v || (std::isnan(vt) && std::isnan(v))))
        gate.row(c.method, c.dataset, metric + " @ " + std::to_string(threads) + " threads", v, vt, 0,
                 "FAIL: differs from the serial run");
    }
  }
}

/// The serial / 2-thread speedup against the cell's minimum, where the expectation sets one.
void check_speedup(GateTable& gate, const CsvTable& runs, const YAML::Node& cell, const Cell& c) {
  const double min_speedup =
      cell["min_speedup"] && !cell["min_speedup"].IsNull() ? cell["min_speedup"].as<double>() : NAN;
  if (!std::isfinite(min_speedup)) return;
  const std::string what = "speedup (2 threads)";
  if (std::thread::hardware_concurrency() < 2) {
    gate.row(c.method, c.dataset, what, min_speedup, NAN, NAN, "skipped: this machine has 1 core");
  } else if (!c.by_threads.count(2)) {
    gate.row(c.method, c.dataset, what, min_speedup, NAN, NAN, "FAIL: no 2-thread run in the results");
  } else {
    const double s = gate_speedup(runs, c.by_threads.at(1), c.by_threads.at(2));
    gate.row(c.method, c.dataset, what, min_speedup, s, NAN,
             s >= min_speedup ? "ok (minimum)" : "FAIL: below the minimum");
  }
}

/// Time per frame and per pair as ratios to the time reference's on the same dataset, against the expectation.
void check_times(GateTable& gate, const CsvTable& runs, const YAML::Node& cell, const Cell& c, const Cell* reference,
                 const Tolerance& tol) {
  for (const auto& [key, column] : kTimes) {
    if (!cell[key]) continue;
    const double e = cell[key].as<double>(), allowed = e * tol.time_ratio;
    const double v = reference ? time_ratio(runs, c, *reference, column) : NAN;
    std::string verdict = "ok";
    if (!reference)
      verdict = "FAIL: no run of the time reference " + tol.time_reference;
    else if (!std::isfinite(v))
      verdict = "FAIL: not measured";
    else if (v - e > allowed)
      verdict = "FAIL: slower against " + tol.time_reference;
    else if (e - v > allowed)
      verdict = "ok (faster: record with --update)";
    gate.row(c.method, c.dataset, key, e, v, allowed, verdict);
  }
}

}  // namespace

CheckOutcome check_results(const std::string& results_dir, const std::string& expectations_path) {
  const CsvTable runs = read_csv((std::filesystem::path(results_dir) / "runs.csv").string());
  const YAML::Node root = load(expectations_path);
  const Tolerance tol = read_tolerance(root);
  const auto cells = cells_of(runs);
  GateTable gate;
  std::set<std::pair<std::string, std::string>> expected_cells;
  for (const auto& cell : root["cells"]) {
    const std::string m = cell["method"].as<std::string>(), d = cell["dataset"].as<std::string>();
    expected_cells.insert({m, d});
    const Cell* c = find_cell(cells, m, d);
    if (!c || !c->by_threads.count(1)) {
      gate.row(m, d, "run", NAN, NAN, NAN, "FAIL: no successful serial run in the results");
      continue;
    }
    check_accuracy(gate, runs, cell, *c, tol);
    check_speedup(gate, runs, cell, *c);
    check_times(gate, runs, cell, *c, find_cell(cells, tol.time_reference, d), tol);
  }
  for (const auto& c : cells)
    if (!expected_cells.count({c.method, c.dataset}))
      gate.row(c.method, c.dataset, "run", NAN, NAN, NAN, "FAIL: no expectation recorded (run check --update)");
  CheckOutcome out;
  out.failures = gate.failures;
  out.table = gate.table.str();
  return out;
}

void update_expectations(const std::string& results_dir, const std::string& expectations_path) {
  const CsvTable runs = read_csv((std::filesystem::path(results_dir) / "runs.csv").string());
  Tolerance tol;
  std::string experiment = std::filesystem::path(results_dir).filename().string();
  // A cell's own speedup bound (with the reason it differs) survives re-recording.
  std::map<std::pair<std::string, std::string>, std::pair<double, std::string>> own_speedup;
  if (std::filesystem::exists(expectations_path)) {
    const YAML::Node old = load(expectations_path);
    tol = read_tolerance(old);
    if (old["experiment"]) experiment = old["experiment"].as<std::string>();
    for (const auto& cell : old["cells"])
      if (cell["min_speedup_why"])
        own_speedup[{cell["method"].as<std::string>(), cell["dataset"].as<std::string>()}] = {
            cell["min_speedup"].as<double>(), cell["min_speedup_why"].as<std::string>()};
  }
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "experiment" << YAML::Value << experiment;
  y << YAML::Key << "tolerance" << YAML::Value << YAML::BeginMap << YAML::Key << "relative" << YAML::Value
    << tol.relative << YAML::Key << "absolute" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : tol.absolute) y << YAML::Key << k << YAML::Value << v;
  y << YAML::EndMap << YAML::EndMap;
  y << YAML::Key << "min_speedup" << YAML::Value << tol.min_speedup;
  if (!tol.time_reference.empty())
    y << YAML::Key << "time" << YAML::Value << YAML::BeginMap << YAML::Key << "reference" << YAML::Value
      << tol.time_reference << YAML::Key << "tolerance" << YAML::Value << format_cell(tol.time_ratio, 3) << YAML::Key
      << "tolerance_why" << YAML::Value << tol.time_why << YAML::EndMap;
  y << YAML::Key << "cells" << YAML::Value << YAML::BeginSeq;
  const auto cells = cells_of(runs);
  for (const auto& c : cells) {
    if (!c.by_threads.count(1))
      throw InputError(results_dir + ": " + c.method + " on " + c.dataset + " has no successful serial run to record");
    y << YAML::BeginMap << YAML::Key << "method" << YAML::Value << c.method << YAML::Key << "dataset" << YAML::Value
      << c.dataset;
    for (const auto& metric : kMetrics) {
      const double v = median_of(runs, c.by_threads.at(1), metric);
      if (std::isfinite(v)) y << YAML::Key << metric << YAML::Value << format_cell(v);
    }
    const Cell* reference = find_cell(cells, tol.time_reference, c.dataset);
    for (const auto& [key, column] : kTimes) {
      const double v = reference && reference != &c ? time_ratio(runs, c, *reference, column) : NAN;
      if (std::isfinite(v)) y << YAML::Key << key << YAML::Value << format_cell(v);
    }
    const auto own = own_speedup.find({c.method, c.dataset});
    if (own == own_speedup.end()) {
      y << YAML::Key << "min_speedup" << YAML::Value << tol.min_speedup << YAML::EndMap;
    } else {
      y << YAML::Key << "min_speedup" << YAML::Value << own->second.first << YAML::Key << "min_speedup_why"
        << YAML::Value << own->second.second << YAML::EndMap;
    }
  }
  y << YAML::EndSeq << YAML::EndMap;
  write_file_atomic(
      expectations_path,
      "# Expectations of the CI regression gate, recorded with `rgbd-bench check RESULTS THIS_FILE --update`.\n"
      "# Runs are deterministic: accuracy reproduces exactly, on any machine with AVX2 (synthetic frames are rendered\n"
      "# with Embree's kernels capped at AVX2, harness/synth/raycaster.hpp); tolerances absorb library-version "
      "differences.\n"
      "# min_speedup: serial / 2-thread wall time, the median over the repeats of each repeat's own ratio\n"
      "# (frame-parallel methods); a cell's own bound, given with min_speedup_why, is kept when re-recording.\n"
      "# The floor guards against a lost parallel loop (about 1.0x), not against slow code: on a shared 2-vCPU runner "
      "load\n"
      "# noise alone drove cells to 1.36x, 1.42x and 1.54x in three CI runs whose code scales 1.5-2.2x when quiet, so "
      "a\n"
      "# floor above 1.3 fails on noise, so the floor cannot see a method that became slower at every thread count.\n"
      "# time: that slowdown. frame_time_ratio / pair_time_ratio: the cell's CPU time per frame (load included) and\n"
      "# per pair (runs.csv frame_cpu_ms, pair_cpu_ms) over the time reference's CPU time per pair on the same\n"
      "# dataset, per repeat of the serial runs of one run, their median; a ratio may grow by `tolerance` of its\n"
      "# recorded value, justified by the gate's own repeat spread (tolerance_why).\n" +
          std::string(y.c_str()) + "\n");
}

}  // namespace rgbd
