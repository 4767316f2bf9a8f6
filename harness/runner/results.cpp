#include "harness/runner/results.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/metrics/stats.hpp"
#include "harness/results/results_schema.hpp"

namespace rgbd {
namespace {

std::string num(double v, int digits = 6) { return format_fixed(v, digits); }

/// Six significant digits, for diagnostics of any magnitude.
std::string general(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::map<std::string, std::string> key_columns(const CellKey& k) {
  auto row = entry_columns(MethodSpec{k.method, k.method_key, {}, k.sweep}, k.dataset, k.split);
  row["threads"] = std::to_string(k.threads);
  row["repeat"] = std::to_string(k.repeat);
  return row;
}

/// The machine a cell ran on (a cluster's node name; the report lists them).
std::string node_name() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  return host;
}

void put_stats(std::map<std::string, std::string>& row, const std::string& prefix, const ErrorStats& s,
               const std::string& unit) {
  row[prefix + "rmse" + unit] = num(s.rmse);
  row[prefix + "mean" + unit] = num(s.mean);
  row[prefix + "median" + unit] = num(s.median);
  row[prefix + "std" + unit] = num(s.std);
  row[prefix + "min" + unit] = num(s.min);
  row[prefix + "max" + unit] = num(s.max);
}

}  // namespace

const std::vector<std::string>& run_columns() {
  static const std::vector<std::string> cols = {"method",
                                                "method_key",
                                                "dataset",
                                                "split",
                                                "threads",
                                                "repeat",
                                                "status",
                                                "frames",
                                                "frames_failed",
                                                "pairs",
                                                "pairs_method_ok",
                                                "pairs_with_gt",
                                                "pairs_gt_ok",
                                                "success_rate",
                                                "success_rate_lo",
                                                "success_rate_hi",
                                                "ate_pairs",
                                                "ate_rmse_m",
                                                "ate_rmse_lo_m",
                                                "ate_rmse_hi_m",
                                                "ate_mean_m",
                                                "ate_median_m",
                                                "ate_std_m",
                                                "ate_min_m",
                                                "ate_max_m",
                                                "rpe_f_pairs",
                                                "rpe_f_trans_rmse_m",
                                                "rpe_f_trans_rmse_lo_m",
                                                "rpe_f_trans_rmse_hi_m",
                                                "rpe_f_trans_mean_m",
                                                "rpe_f_rot_rmse_deg",
                                                "rpe_f_rot_mean_deg",
                                                "rpe_s_pairs",
                                                "rpe_s_trans_rmse_m",
                                                "rpe_s_trans_rmse_lo_m",
                                                "rpe_s_trans_rmse_hi_m",
                                                "rpe_s_trans_mean_m",
                                                "rpe_s_rot_rmse_deg",
                                                "rpe_s_rot_mean_deg",
                                                "pair_trans_err_median_cm",
                                                "pair_rot_err_median_deg",
                                                "matches_mean",
                                                "inliers_mean",
                                                "frame_ms_median",
                                                "frame_ms_p90",
                                                "pair_ms_median",
                                                "pair_ms_p90",
                                                "frame_phase_s",
                                                "pair_phase_s",
                                                "total_s",
                                                "frames_per_s",
                                                "start_rss_mib",
                                                "peak_rss_mib",
                                                "trajectory",
                                                "node",
                                                "note"};
  return cols;
}

ResultsFolder::ResultsFolder(std::string dir, std::string revision, bool write_tables)
    : dir_(std::move(dir)), revision_(std::move(revision)), write_tables_(write_tables) {
  std::filesystem::create_directories(std::filesystem::path(dir_) / "trajectories");
}

std::string CellKey::id() const {
  return method + "__" + dataset + "__t" + std::to_string(threads) + "_r" + std::to_string(repeat);
}

const char* cell_state_name(CellState s) {
  switch (s) {
    case CellState::Missing:
      return "missing";
    case CellState::Failed:
      return "failed";
    case CellState::Finished:
      return "finished";
  }
  return "?";
}

std::string ResultsFolder::trajectory_name(const CellKey& k) { return "trajectories/" + k.id() + ".txt"; }
std::string ResultsFolder::cell_name(const CellKey& k) { return "cells/" + k.id() + ".json"; }
std::string ResultsFolder::map_name(const CellKey& k) { return "maps/" + k.id() + ".ply"; }

namespace {

using Row = std::map<std::string, std::string>;

/// frames.csv: one frame's outcome, diagnostics and stage times.
Row frame_row(const CellKey& key, const FrameRecord& f) {
  Row fr = key_columns(key);
  fr["frame"] = std::to_string(f.index);
  fr["stamp"] = num(f.stamp);
  fr["ok"] = f.ok ? "1" : "0";
  fr["failure"] = f.failure;
  fr["keypoints"] = std::to_string(f.keypoints);
  for (const auto& [name, v] : f.counts) fr["count." + name] = num(v);
  for (const auto& [stage, ms] : f.times.ms) fr["ms." + stage] = num(ms, 3);
  return fr;
}

/// pairs.csv: one pair's estimate judged against ground truth, its diagnostics and stage times.
Row pair_row(const CellKey& key, const PairRecord& p) {
  Row pr = key_columns(key);
  pr["target"] = std::to_string(p.target);
  pr["source"] = std::to_string(p.source);
  pr["target_stamp"] = num(p.target_stamp);
  pr["source_stamp"] = num(p.source_stamp);
  pr["method_ok"] = p.result.ok ? "1" : "0";
  pr["failure"] = p.result.failure;
  pr["matches"] = std::to_string(p.result.matches);
  pr["inliers"] = std::to_string(p.result.inliers);
  pr["fitness_m"] = num(p.result.fitness);
  pr["has_gt"] = p.has_gt ? "1" : "0";
  pr["trans_err_cm"] = p.has_gt && p.result.ok ? num(p.error.trans_cm, 4) : "";  // a failed pair has no error
  pr["rot_err_deg"] = p.has_gt && p.result.ok ? num(p.error.rot_deg, 4) : "";
  pr["gt_ok"] = p.gt_success ? "1" : "0";
  pr["gt_outliers"] = p.gt_outliers >= 0 ? std::to_string(p.gt_outliers) : "";
  for (const auto& [name, value] : p.result.counts) pr["count." + name] = general(value);
  for (const auto& [stage, ms] : p.result.times.ms) pr["ms." + stage] = num(ms, 3);
  return pr;
}

/// The pairs' counts: registered by the method's own flag (reported, never trusted), with ground truth,
/// within the thresholds of it (with the Wilson interval), the median pair errors, matches, outliers.
void put_pair_counts(Row& row, const CellResult& c) {
  size_t method_ok = 0, with_gt = 0, gt_ok = 0;
  double matches = 0, inliers = 0;
  long outliers = 0, outliers_counted = 0;
  std::vector<double> terr, rerr;
  for (const auto& p : c.pairs) {
    method_ok += p.result.ok;
    with_gt += p.has_gt;
    gt_ok += p.gt_success;
    matches += p.result.matches;
    inliers += p.result.inliers;
    if (p.has_gt && p.result.ok) {  // over the pairs the method estimated: a failure is no identity estimate
      terr.push_back(p.error.trans_cm);
      rerr.push_back(p.error.rot_deg);
    }
    if (p.gt_outliers >= 0) outliers += p.gt_outliers, ++outliers_counted;
  }
  row["pairs"] = std::to_string(c.pairs.size());
  row["pairs_method_ok"] = std::to_string(method_ok);
  row["pairs_with_gt"] = std::to_string(with_gt);
  row["pairs_gt_ok"] = std::to_string(gt_ok);
  row["success_rate"] = with_gt ? num(double(gt_ok) / double(with_gt), 4) : "";
  if (with_gt) {  // Wilson score interval (harness/metrics/uncertainty.hpp)
    const Interval w = wilson_interval(gt_ok, with_gt);
    row["success_rate_lo"] = num(w.lo, 4);
    row["success_rate_hi"] = num(w.hi, 4);
  }
  if (!terr.empty()) {
    row["pair_trans_err_median_cm"] = num(summarize(terr).median, 4);
    row["pair_rot_err_median_deg"] = num(summarize(rerr).median, 4);
  }
  if (!c.pairs.empty()) {
    row["matches_mean"] = num(matches / c.pairs.size(), 1);
    row["inliers_mean"] = num(inliers / c.pairs.size(), 1);
  }
  if (outliers_counted) row["gt_outliers_total"] = std::to_string(outliers);
}

/// ATE and RPE (TUM tools' semantics, docs/metrics.md) with their bootstrap intervals, and the ATE
/// of the chained pairs before a global step.
void put_trajectory_metrics(Row& row, const CellResult& c) {
  auto put_interval = [&](const std::string& name, const std::optional<Interval>& i) {
    if (!i || !std::isfinite(i->lo)) return;
    row[name + "_lo_m"] = num(i->lo);
    row[name + "_hi_m"] = num(i->hi);
  };
  if (c.ate) {
    row["ate_pairs"] = std::to_string(c.ate->error.count);
    put_stats(row, "ate_", c.ate->error, "_m");
  }
  put_interval("ate_rmse", c.ate_rmse_ci);
  put_interval("rpe_f_trans_rmse", c.rpe_f_trans_rmse_ci);
  put_interval("rpe_s_trans_rmse", c.rpe_s_trans_rmse_ci);
  auto put_rpe = [&](const std::string& p, const std::optional<RpeResult>& r) {
    if (!r) return;
    row[p + "pairs"] = std::to_string(r->trans.count);
    row[p + "trans_rmse_m"] = num(r->trans.rmse);
    row[p + "trans_mean_m"] = num(r->trans.mean);
    row[p + "rot_rmse_deg"] = num(r->rot.rmse * 180.0 / M_PI);
    row[p + "rot_mean_deg"] = num(r->rot.mean * 180.0 / M_PI);
  };
  put_rpe("rpe_f_", c.rpe_frame);
  put_rpe("rpe_s_", c.rpe_second);
  if (c.ate_chained) row["ate_chained_rmse_m"] = num(c.ate_chained->error.rmse);
}

/// Thread times per frame and pair (medians, 90th percentiles, per stage), the phases' wall times.
void put_times(Row& row, const CellResult& c) {
  StageTimes frame_times, pair_times;
  std::map<std::string, std::vector<double>> frame_stage_ms, pair_stage_ms;
  std::vector<double> frame_ms, pair_ms;
  for (const auto& f : c.frames) {
    frame_times.merge(f.times);
    if (!f.ok) continue;
    frame_ms.push_back(f.times.total());
    for (const auto& [stage, ms] : f.times.ms) frame_stage_ms[stage].push_back(ms);
  }
  for (const auto& p : c.pairs) {
    pair_times.merge(p.result.times);
    pair_ms.push_back(p.result.times.total());
    for (const auto& [stage, ms] : p.result.times.ms) pair_stage_ms[stage].push_back(ms);
  }
  row["frame_ms_median"] = num(quantile(frame_ms, 0.5), 3);
  row["frame_ms_p90"] = num(quantile(frame_ms, 0.9), 3);
  row["pair_ms_median"] = num(quantile(pair_ms, 0.5), 3);
  row["pair_ms_p90"] = num(quantile(pair_ms, 0.9), 3);
  for (const auto& [stage, v] : frame_stage_ms) {
    row["p50_ms_frame." + stage] = num(quantile(v, 0.5), 3);
    row["p90_ms_frame." + stage] = num(quantile(v, 0.9), 3);
  }
  for (const auto& [stage, v] : pair_stage_ms) {
    row["p50_ms_pair." + stage] = num(quantile(v, 0.5), 3);
    row["p90_ms_pair." + stage] = num(quantile(v, 0.9), 3);
  }
  // Stage times: thread time summed over frames / pairs, divided by their count.
  for (const auto& [stage, ms] : frame_times.ms)
    row["ms_per_frame." + stage] = num(ms / std::max<size_t>(1, c.frames.size()), 3);
  for (const auto& [stage, ms] : pair_times.ms)
    row["ms_per_pair." + stage] = num(ms / std::max<size_t>(1, c.pairs.size()), 3);
  row["frame_phase_s"] = num(c.frame_phase_s, 4);
  row["pair_phase_s"] = num(c.pair_phase_s, 4);
  row["total_s"] = num(c.total_s, 4);
  row["frames_per_s"] = c.total_s > 0 ? num(double(c.frames.size()) / c.total_s, 3) : "";
  row["load_cached_fraction"] = num(c.load_cached_fraction, 3);
  if (!c.frames.empty()) row["frame_cpu_ms"] = num(c.frame_cpu_s * 1000 / double(c.frames.size()), 3);
  if (!c.pairs.empty()) row["pair_cpu_ms"] = num(c.pair_cpu_s * 1000 / double(c.pairs.size()), 3);
}

void put_memory(Row& row, const CellResult& c) {
  row["start_rss_mib"] = num(c.start_rss_mib, 1);
  row["peak_rss_mib"] = c.peak_rss_mib ? num(*c.peak_rss_mib, 1) : "";
  if (c.peak_rss_mib && !c.peak_is_cell_only) row["peak_rss_scope"] = "process";
  row["heap_peak_mib"] = num(c.heap_peak_mib, 1);
  if (c.children) {
    row["child_peak_rss_mib"] = num(c.children->peak_rss_mib, 1);
    row["child_cpu_s"] = num(c.children->cpu_s, 3);
    row["child_processes"] = std::to_string(c.children->processes);
  }
}

/// runs.csv: the cell's summary (counts, ATE, RPE, pair errors, times, memory, map, global step).
Row run_row(const CellKey& key, const CellResult& c, size_t dataset_frames) {
  Row row = key_columns(key);
  size_t frames_failed = 0;
  for (const auto& f : c.frames) frames_failed += f.ok ? 0 : 1;
  row["status"] = "ok";
  row["frames"] = std::to_string(dataset_frames);
  row["frames_failed"] = std::to_string(frames_failed);
  put_pair_counts(row, c);
  put_trajectory_metrics(row, c);
  put_times(row, c);
  put_memory(row, c);
  if (c.global) {
    row["global_phase_s"] = num(c.global_phase_s, 4);
    for (const auto& [name, value] : c.global->counts) row["global." + name] = general(value);
    for (const auto& [stage, ms] : c.global->times.ms) row["ms_global." + stage] = num(ms, 3);
  }
  row["trajectory"] = ResultsFolder::trajectory_name(key);
  if (c.map_frames) {
    row["map"] = ResultsFolder::map_name(key);
    row["map_points"] = std::to_string(c.map_points);
    row["map_frames"] = std::to_string(c.map_frames);
    row["map_triangles"] = std::to_string(c.map_triangles);
  }
  row["node"] = node_name();
  row["note"] = c.metrics_note;
  return row;
}

}  // namespace

void ResultsFolder::add_cell(const CellKey& key, const CellResult& c, size_t dataset_frames) {
  write_file_atomic((std::filesystem::path(dir_) / trajectory_name(key)).string(), format_tum_trajectory(c.trajectory));
  nlohmann::json cell{{"revision", revision_}, {"run", run_row(key, c, dataset_frames)}};
  std::vector<Row> pairs, frames;
  for (const auto& f : c.frames) frames.push_back(frame_row(key, f));
  for (const auto& p : c.pairs) pairs.push_back(pair_row(key, p));
  cell["pairs"] = pairs;
  cell["frames"] = frames;
  // The declared contract (results_schema.cpp): a column written but not declared, or a required one
  // left out, is the writer's bug and stops here, before any table holds it.
  check_row(runs_schema(), cell["run"].get<Row>());
  for (const auto& p : pairs) check_row(pairs_schema(), p);
  for (const auto& f : frames) check_row(frames_schema(), f);
  runs_.push_back(cell["run"].get<Row>());
  pairs_.insert(pairs_.end(), pairs.begin(), pairs.end());
  frames_.insert(frames_.end(), frames.begin(), frames.end());
  // The cell's own record, written before the tables: a run killed in between restores it from here.
  std::filesystem::create_directories(std::filesystem::path(dir_) / "cells");
  write_file_atomic((std::filesystem::path(dir_) / cell_name(key)).string(), cell.dump() + "\n");
  flush();
}

CellState ResultsFolder::record_state(const CellKey& key, const std::vector<std::string>& outputs,
                                      nlohmann::json* record) const {
  namespace fs = std::filesystem;
  const fs::path d(dir_);
  std::ifstream in(d / cell_name(key));
  if (!in) return CellState::Missing;
  try {
    auto cell = nlohmann::json::parse(in);
    if (cell.at("revision").get<std::string>() != revision_) return CellState::Missing;
    const auto run = cell.at("run").get<std::map<std::string, std::string>>();
    auto at = [&](const char* k) {
      const auto it = run.find(k);
      return it == run.end() ? std::string() : it->second;
    };
    if (at("method") != key.method || at("dataset") != key.dataset || at("threads") != std::to_string(key.threads) ||
        at("repeat") != std::to_string(key.repeat))
      return CellState::Missing;
    CellState state = CellState::Failed;
    if (at("status") == "ok") {
      if (!fs::exists(d / trajectory_name(key))) return CellState::Missing;
      for (const auto& file : outputs)
        if (!fs::exists(d / file)) return CellState::Missing;
      state = CellState::Finished;
    }
    if (record) *record = std::move(cell);
    return state;
  } catch (const std::exception&) {
    return CellState::Missing;  // unreadable record (an older format, a damaged file): the cell runs again
  }
}

bool ResultsFolder::restore(const CellKey& key, const std::vector<std::string>& outputs, bool include_failed) {
  nlohmann::json cell;
  const CellState state = record_state(key, outputs, &cell);
  if (state == CellState::Missing || (state == CellState::Failed && !include_failed)) return false;
  try {
    const auto run = cell.at("run").get<std::map<std::string, std::string>>();
    std::vector<std::map<std::string, std::string>> pairs, frames;
    for (const auto& p : cell.at("pairs")) pairs.push_back(p.get<std::map<std::string, std::string>>());
    for (const auto& f : cell.at("frames")) frames.push_back(f.get<std::map<std::string, std::string>>());
    pairs_.insert(pairs_.end(), pairs.begin(), pairs.end());
    frames_.insert(frames_.end(), frames.begin(), frames.end());
    runs_.push_back(run);
    if (state == CellState::Failed) ++failed_runs_;
  } catch (const std::exception&) {
    return false;
  }
  flush();
  return true;
}

void ResultsFolder::add_failed_run(const CellKey& key, const std::string& reason) {
  auto row = key_columns(key);
  row["status"] = "failed";
  row["node"] = node_name();
  row["note"] = reason;
  check_row(runs_schema(), row);
  runs_.push_back(row);
  ++failed_runs_;
  const nlohmann::json cell{
      {"revision", revision_}, {"run", row}, {"pairs", nlohmann::json::array()}, {"frames", nlohmann::json::array()}};
  std::filesystem::create_directories(std::filesystem::path(dir_) / "cells");
  write_file_atomic((std::filesystem::path(dir_) / cell_name(key)).string(), cell.dump() + "\n");
  flush();
}

void ResultsFolder::add_missing_run(const CellKey& key, const std::string& reason) {
  auto row = key_columns(key);
  row["status"] = "missing";
  row["note"] = reason;
  runs_.push_back(row);
  flush();
}

void ResultsFolder::flush() const {
  if (write_tables_) write_tables();
}

void ResultsFolder::write_tables() const {
  const std::filesystem::path d(dir_);
  write_file_atomic((d / "runs.csv").string(), to_csv(table_from_rows(runs_, run_columns())));
  const std::vector<std::string> keys = {"method", "method_key", "dataset", "threads", "repeat"};
  auto with = [&](std::vector<std::string> extra) {
    auto cols = keys;
    cols.insert(cols.end(), extra.begin(), extra.end());
    return cols;
  };
  write_file_atomic(
      (d / "pairs.csv").string(),
      to_csv(table_from_rows(
          pairs_, with({"target", "source", "target_stamp", "source_stamp", "method_ok", "failure", "matches",
                        "inliers", "fitness_m", "has_gt", "trans_err_cm", "rot_err_deg", "gt_ok", "gt_outliers"}))));
  write_file_atomic((d / "frames.csv").string(),
                    to_csv(table_from_rows(frames_, with({"frame", "stamp", "ok", "failure", "keypoints"}))));
}

}  // namespace rgbd
