#include "harness/results/results_schema.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/results/mesh_schema.hpp"

namespace rgbd {
namespace {

constexpr bool kSame = true;    // deterministic: the same config gives the same value on any machine
constexpr bool kTimed = false;  // a measurement that never repeats exactly (time, memory, machine)

std::vector<ColumnSpec> key_columns(const std::string& what) {
  const std::string by = "key_columns (harness/runner/results.cpp)";
  return {{"method", "text", "", kSame,
           "the method's label in the experiment (the registry key unless a label is given)", by},
          {"method_key", "text", "", kSame, "the registry key of the method", by},
          {"dataset", "text", "", kSame, "the dataset's name in the experiment", by},
          {"split", "text", "", kSame,
           "tune, test or empty: experiments/splits.yaml's class of the dataset; tune rows are marked with a dagger "
           "and never decide a verdict",
           by},
          {"threads", "int", "", kSame, "threads of " + what, by},
          {"repeat", "int", "", kSame, "repeat index, 0-based", by},
          {"sweep_of", "text", "", kSame,
           "a swept method entry's label before the expansion (methods[].sweep; empty elsewhere)", by},
          {"sweep_parameter", "text", "", kSame, "the parameter the entry sweeps", by},
          {"sweep_value", "text", "", kSame, "its value in this row, as written in the experiment", by}};
}

std::vector<ColumnSpec> with_keys(const std::string& what, std::vector<ColumnSpec> rest) {
  auto cols = key_columns(what);
  cols.insert(cols.end(), rest.begin(), rest.end());
  return cols;
}

std::vector<ColumnSpec> concat(std::vector<ColumnSpec> a, const std::vector<ColumnSpec>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::string kRun = "run_row (harness/runner/results.cpp)";
const std::string kPair = "pair_row (harness/runner/results.cpp)";
const std::string kFrame = "frame_row (harness/runner/results.cpp)";

// runs.csv's columns in their order: what the cell estimated and how well (outcome, ATE, RPE, pairs), then what
// it cost and what it wrote (times, memory, trajectory, map, stage columns).
std::vector<ColumnSpec> run_accuracy_columns() {
  return {{"status", "text", "", kSame, "ok, failed (note says why) or missing (planned, never run)", kRun},
          {"frames", "int", "", kSame, "frames of the dataset the cell ran on (after stride and range)", kRun},
          {"frames_failed", "int", "", kSame, "frames whose per-frame step failed", kRun},
          {"pairs", "int", "", kSame, "frame pairs registered", kRun},
          {"pairs_method_ok", "int", "", kSame,
           "pairs the method itself reported as registered (its own flag: reported, never trusted)", kRun},
          {"pairs_with_gt", "int", "", kSame, "pairs with ground truth for both frames", kRun},
          {"pairs_gt_ok", "int", "", kSame, "pairs within the experiment's success thresholds of ground truth", kRun},
          {"success_rate", "real", "", kSame, "pairs_gt_ok / pairs_with_gt", kRun},
          {"success_rate_lo", "real", "", kSame, "lower end of the success rate's 95% Wilson interval", kRun},
          {"success_rate_hi", "real", "", kSame, "upper end of the success rate's 95% Wilson interval", kRun},
          {"ate_pairs", "int", "", kSame, "poses associated with ground truth for the ATE (|dt| < 0.02 s)", kRun},
          {"ate_rmse_m", "real", "m", kSame,
           "ATE RMSE after Horn alignment without scale, as evaluate_ate.py (docs/metrics.md)", kRun},
          {"ate_rmse_lo_m", "real", "m", kSame,
           "lower end of the ATE RMSE's 95% moving-block bootstrap interval (seeded)", kRun},
          {"ate_rmse_hi_m", "real", "m", kSame, "upper end of the same interval", kRun},
          {"ate_mean_m", "real", "m", kSame, "mean ATE residual", kRun},
          {"ate_median_m", "real", "m", kSame, "median ATE residual", kRun},
          {"ate_std_m", "real", "m", kSame, "standard deviation of the ATE residuals", kRun},
          {"ate_min_m", "real", "m", kSame, "smallest ATE residual", kRun},
          {"ate_max_m", "real", "m", kSame, "largest ATE residual", kRun},
          {"rpe_f_pairs", "int", "", kSame, "pose pairs of the RPE at a delta of 1 frame", kRun},
          {"rpe_f_trans_rmse_m", "real", "m", kSame,
           "RPE translational RMSE, delta 1 frame, as evaluate_rpe.py --fixed_delta", kRun},
          {"rpe_f_trans_rmse_lo_m", "real", "m", kSame, "lower end of its 95% block bootstrap interval", kRun},
          {"rpe_f_trans_rmse_hi_m", "real", "m", kSame, "upper end of the same interval", kRun},
          {"rpe_f_trans_mean_m", "real", "m", kSame,
           "RPE mean translational error, delta 1 frame (the script's default output)", kRun},
          {"rpe_f_rot_rmse_deg", "real", "deg", kSame, "RPE rotational RMSE, delta 1 frame", kRun},
          {"rpe_f_rot_mean_deg", "real", "deg", kSame, "RPE mean rotational error, delta 1 frame", kRun},
          {"rpe_s_pairs", "int", "", kSame, "pose pairs of the RPE at a delta of 1 s", kRun},
          {"rpe_s_trans_rmse_m", "real", "m", kSame, "RPE translational RMSE, delta 1 s", kRun},
          {"rpe_s_trans_rmse_lo_m", "real", "m", kSame, "lower end of its 95% block bootstrap interval", kRun},
          {"rpe_s_trans_rmse_hi_m", "real", "m", kSame, "upper end of the same interval", kRun},
          {"rpe_s_trans_mean_m", "real", "m", kSame, "RPE mean translational error, delta 1 s", kRun},
          {"rpe_s_rot_rmse_deg", "real", "deg", kSame, "RPE rotational RMSE, delta 1 s", kRun},
          {"rpe_s_rot_mean_deg", "real", "deg", kSame, "RPE mean rotational error, delta 1 s", kRun},
          {"pair_trans_err_median_cm", "real", "cm", kSame,
           "median over the pairs the method estimated of the relative pose's translation error against ground truth "
           "(a failed pair has none)",
           kRun},
          {"pair_rot_err_median_deg", "real", "deg", kSame,
           "median over the pairs the method estimated of the relative pose's rotation error", kRun},
          {"matches_mean", "real", "", kSame, "mean matches per pair as the method reports them", kRun},
          {"inliers_mean", "real", "", kSame, "mean inliers per pair as the method reports them", kRun}};
}

std::vector<ColumnSpec> run_cost_columns() {
  return {
      {"frame_ms_median", "real", "ms", kTimed, "median thread time of the per-frame step", kRun},
      {"frame_ms_p90", "real", "ms", kTimed, "90th percentile of the same", kRun},
      {"pair_ms_median", "real", "ms", kTimed, "median thread time of register_pair", kRun},
      {"pair_ms_p90", "real", "ms", kTimed, "90th percentile of the same", kRun},
      {"frame_phase_s", "real", "s", kTimed, "wall time of the per-frame phase", kRun},
      {"pair_phase_s", "real", "s", kTimed, "wall time of the pair phase", kRun},
      {"total_s", "real", "s", kTimed,
       "wall time of the cell, loading included (speedup = serial total_s / parallel total_s, per repeat)", kRun},
      {"frames_per_s", "real", "1/s", kTimed, "frames / total_s", kRun},
      {"frame_cpu_ms", "real", "ms", kTimed,
       "the process's CPU time (user + system, every thread) in the frame phase, per frame: what the CI gate "
       "compares, since other processes on the cores do not inflate it",
       kRun},
      {"pair_cpu_ms", "real", "ms", kTimed, "the same in the pair phase, per pair", kRun},
      {"load_cached_fraction", "real", "", kTimed,
       "share of the cell's image loads read back from the frame cache instead of decoded (0: every image decoded "
       "inside the cell; the load stage stays in total_s either way)",
       kRun},
      {"start_rss_mib", "real", "MiB", kTimed, "the process's resident set when the cell started", kRun},
      {"peak_rss_mib", "real", "MiB", kTimed,
       "peak resident set during the cell (reset per cell where the kernel allows)", kRun},
      {"peak_rss_scope", "text", "", kTimed,
       "'process' when the kernel could not reset the peak, so it covers the whole process", kRun},
      {"heap_peak_mib", "real", "MiB", kTimed,
       "peak of live heap bytes during the cell above their start (glibc mallinfo2, sampled every 5 ms): the "
       "method's own memory plus the runner's frames in flight",
       kRun},
      {"child_peak_rss_mib", "real", "MiB", kTimed,
       "a subprocess method's child processes: per worker the largest peak resident set of its children, summed "
       "over workers",
       kRun},
      {"child_cpu_s", "real", "s", kTimed, "a subprocess method's child processes: user + system CPU time, summed",
       kRun},
      {"child_processes", "int", "", kTimed,
       "a subprocess method's child processes started for the cell (restarts included)", kRun},
      {"trajectory", "text", "", kSame, "the TUM trajectory file of the cell, relative to the folder", kRun},
      {"node", "text", "", kTimed, "host name of the machine that ran the cell", kRun},
      {"note", "text", "", kSame, "why a cell failed, or a metrics note", kRun},
      {"ate_chained_rmse_m", "real", "m", kSame, "ATE RMSE of the chained pairs before the method's global step", kRun},
      {"global_phase_s", "real", "s", kTimed, "wall time of the global step (optimise)", kRun},
      {"gt_outliers_total", "int", "", kSame,
       "correspondences off by more than the experiment's outlier_cm under the true motion, summed over pairs", kRun},
      {"map", "text", "", kSame, "the fused map's PLY file, relative to the folder", kRun},
      {"map_points", "int", "", kSame, "points of the fused map", kRun},
      {"map_frames", "int", "", kSame, "frames inserted into the fused map", kRun},
      {"map_triangles", "int", "", kSame, "triangles of the map's mesh (map: {mesh: ...})", kRun},
      {"p50_ms_frame.", "real", "ms", kTimed, "median thread time of the per-frame stage NAME", kRun},
      {"p90_ms_frame.", "real", "ms", kTimed, "90th percentile of the per-frame stage NAME", kRun},
      {"p50_ms_pair.", "real", "ms", kTimed, "median thread time of the pair stage NAME", kRun},
      {"p90_ms_pair.", "real", "ms", kTimed, "90th percentile of the pair stage NAME", kRun},
      {"ms_per_frame.", "real", "ms", kTimed, "thread time of the per-frame stage NAME summed over frames, per frame",
       kRun},
      {"ms_per_pair.", "real", "ms", kTimed, "thread time of the pair stage NAME summed over pairs, per pair", kRun},
      {"ms_global.", "real", "ms", kTimed, "time of the global step's stage NAME", kRun},
      {"global.", "real", "", kSame, "the global step's own count NAME (e.g. micp's clouds_accepted)", kRun}};
}

}  // namespace

const TableSchema& runs_schema() {
  static const TableSchema t{"runs.csv",
                             with_keys("the cell", concat(run_accuracy_columns(), run_cost_columns())),
                             {"method", "method_key", "dataset", "split", "threads", "repeat", "status"}};
  return t;
}

const TableSchema& pairs_schema() {
  static const TableSchema t{
      "pairs.csv",
      with_keys(
          "the cell",
          {{"target", "int", "", kSame, "index of the target frame", kPair},
           {"source", "int", "", kSame, "index of the source frame", kPair},
           {"target_stamp", "real", "s", kSame, "the target frame's stamp", kPair},
           {"source_stamp", "real", "s", kSame, "the source frame's stamp", kPair},
           {"method_ok", "flag", "", kSame, "the method's own verdict (reported, never trusted)", kPair},
           {"failure", "text", "", kSame, "why the method failed the pair", kPair},
           {"matches", "int", "", kSame, "matches the method reports", kPair},
           {"inliers", "int", "", kSame, "inliers the method reports", kPair},
           {"fitness_m", "real", "m", kSame, "the method's own residual (e.g. ICP inlier RMSE)", kPair},
           {"has_gt", "flag", "", kSame, "both frames have ground truth", kPair},
           {"trans_err_cm", "real", "cm", kSame,
            "translation error of the relative pose against ground truth; empty where the method gave no estimate",
            kPair},
           {"rot_err_deg", "real", "deg", kSame,
            "rotation error of the relative pose against ground truth; empty where the method gave no estimate", kPair},
           {"gt_ok", "flag", "", kSame, "within the experiment's success thresholds", kPair},
           {"gt_outliers", "int", "", kSame,
            "the method's correspondences off by more than outlier_cm under the true motion", kPair},
           {"count.", "real", "", kSame, "the method's diagnostic count NAME for the pair", kPair},
           {"ms.", "real", "ms", kTimed, "thread time of the pair stage NAME", kPair}}),
      {"method", "method_key", "dataset", "split", "threads", "repeat", "target", "source"}};
  return t;
}

const TableSchema& frames_schema() {
  static const TableSchema t{
      "frames.csv",
      with_keys("the cell", {{"frame", "int", "", kSame, "frame index in the dataset (after stride and range)", kFrame},
                             {"stamp", "real", "s", kSame, "the frame's stamp", kFrame},
                             {"ok", "flag", "", kSame, "the per-frame step succeeded", kFrame},
                             {"failure", "text", "", kSame, "why it failed", kFrame},
                             {"keypoints", "int", "", kSame,
                              "what the method keeps per frame (keypoints, or points of its cloud)", kFrame},
                             {"count.", "real", "", kSame, "the method's per-frame count NAME", kFrame},
                             {"ms.", "real", "ms", kTimed, "thread time of the per-frame stage NAME", kFrame}}),
      {"method", "method_key", "dataset", "split", "threads", "repeat", "frame"}};
  return t;
}

const std::vector<const TableSchema*>& results_schemas() {
  static const std::vector<const TableSchema*> all = {&runs_schema(), &pairs_schema(), &frames_schema(),
                                                      &mesh_stats_schema(), &mesher_comparison_schema()};
  return all;
}

const ColumnSpec* find_column(const TableSchema& table, const std::string& column) {
  for (const auto& c : table.columns)
    if (c.name.back() == '.' ? column.size() > c.name.size() && column.rfind(c.name, 0) == 0 : c.name == column)
      return &c;
  return nullptr;
}

void check_row(const TableSchema& table, const std::map<std::string, std::string>& row) {
  for (const auto& [name, value] : row)
    if (!find_column(table, name))
      throw std::logic_error(table.file + ": column '" + name +
                             "' is not declared in harness/results/results_schema.cpp");
  for (const auto& r : table.required)
    if (!row.count(r)) throw std::logic_error(table.file + ": a row lacks the required column '" + r + "'");
}

std::string schema_markdown() {
  std::string md =
      "# Results schema (version " + std::to_string(kResultsSchemaVersion) +
      ")\n\nGenerated by `rgbd-bench schema --markdown` from `harness/results/results_schema.cpp`; do not edit by "
      "hand (a CTest checks that this file is current). A name ending in `.` is a family: one column per "
      "NAME after the dot. *Same on any machine*: the column repeats exactly for the same config (accuracy, "
      "counts); the others are measurements (times, memory, the machine) that never repeat exactly.\n";
  for (const auto* t : results_schemas()) {
    md += "\n## " + t->file + "\n\nRequired in every row: ";
    for (size_t i = 0; i < t->required.size(); ++i) md += (i ? ", `" : "`") + t->required[i] + "`";
    MarkdownTable table({"column", "type", "unit", "same on any machine", "definition", "filled by"}, "llllll");
    for (const auto& c : t->columns)
      table.row({"`" + c.name + (c.name.back() == '.' ? "NAME" : "") + "`", c.type, c.unit,
                 c.deterministic ? "yes" : "no", c.definition, c.filled_by});
    md += ".\n\n" + table.str();
  }
  md += mesh_index_markdown();
  return md;
}

nlohmann::json schema_json() {
  nlohmann::json j;
  j["version"] = kResultsSchemaVersion;
  j["tables"] = nlohmann::json::array();
  for (const auto* t : results_schemas()) {
    nlohmann::json tj{{"file", t->file}, {"required", t->required}, {"columns", nlohmann::json::array()}};
    for (const auto& c : t->columns)
      tj["columns"].push_back({{"name", c.name},
                               {"family", c.name.back() == '.'},
                               {"type", c.type},
                               {"unit", c.unit},
                               {"deterministic", c.deterministic},
                               {"definition", c.definition},
                               {"filled_by", c.filled_by}});
    j["tables"].push_back(tj);
  }
  return j;
}

std::map<std::string, std::string> sweep_columns(const SweepPoint& sweep) {
  if (sweep.parameter.empty()) return {};
  return {{"sweep_of", sweep.of}, {"sweep_parameter", sweep.parameter}, {"sweep_value", sweep.value}};
}

std::map<std::string, std::string> entry_columns(const MethodSpec& entry, const std::string& dataset,
                                                 const std::string& split) {
  std::map<std::string, std::string> row = {
      {"method", entry.label}, {"method_key", entry.key}, {"dataset", dataset}, {"split", split}};
  row.merge(sweep_columns(entry.sweep));
  return row;
}

namespace {

/// Before version 2 a sweep lived in its labels only (`LABEL@P=V`, parsed by the scripts in two grammars).
bool has_unswept_sweep_labels(const CsvTable& runs) {
  const int method = runs.column("method");
  if (method < 0 || runs.column("sweep_of") >= 0) return false;
  for (const auto& row : runs.rows)
    if (row.at(size_t(method)).find('@') != std::string::npos) return true;
  return false;
}

}  // namespace

std::string results_schema_problem(const std::string& dir) {
  namespace fs = std::filesystem;
  int version = 0;
  if (std::ifstream in(fs::path(dir) / "meta.json"); in) {
    try {
      const auto m = nlohmann::json::parse(in);
      if (m.contains("results_schema_version")) version = m.at("results_schema_version").get<int>();
    } catch (const std::exception&) {
      // an unreadable meta.json says nothing of the schema: judged by runs.csv below
    }
  }
  if (version > kResultsSchemaVersion)
    return dir + ": written by results schema version " + std::to_string(version) + ", newer than this build's " +
           std::to_string(kResultsSchemaVersion) + ": rebuild rgbd-bench";
  if (version < 2 && fs::exists(fs::path(dir) / "runs.csv")) {
    const CsvTable runs = read_csv((fs::path(dir) / "runs.csv").string());
    if (version == 0 && runs.column("split") < 0)
      return dir +
             ": an older results folder (runs.csv has no 'split' column, before schema version 1): re-run its "
             "experiment to read it";
    if (has_unswept_sweep_labels(runs))
      return dir +
             ": an older results folder (a sweep written before schema version 2: its labels carry the swept "
             "value, runs.csv has no sweep_of column): re-run its experiment to read it";
  }
  return "";
}

}  // namespace rgbd
