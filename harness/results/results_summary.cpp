#include "harness/results/results_summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "harness/io/atomic_file.hpp"
#include "harness/metrics/stats.hpp"
#include "harness/metrics/uncertainty.hpp"
#include "harness/results/mesh_summary.hpp"
#include "harness/results/results_schema.hpp"
#include "harness/results/splits.hpp"

namespace rgbd {
namespace {

using Row = std::vector<std::string>;
using Key = std::pair<std::string, std::string>;  ///< (method, dataset)

/// The accuracy columns and their interval columns (results/SCHEMA.md).
const std::vector<std::array<const char*, 3>> kWithInterval = {
    {"ate_rmse_m", "ate_rmse_lo_m", "ate_rmse_hi_m"},
    {"success_rate", "success_rate_lo", "success_rate_hi"},
    {"rpe_f_trans_rmse_m", "rpe_f_trans_rmse_lo_m", "rpe_f_trans_rmse_hi_m"},
    {"rpe_s_trans_rmse_m", "rpe_s_trans_rmse_lo_m", "rpe_s_trans_rmse_hi_m"}};

/// The measured columns summarised per cell (median over the repeats, with their range).
const char* const kMeasured[] = {"total_s",      "frames_per_s",  "frame_ms_median", "pair_ms_median",
                                 "peak_rss_mib", "frame_phase_s", "pair_phase_s",    "global_phase_s"};

/// The marks tables put after a dataset of a split, and the footnote each mark carries.
nlohmann::json split_marks() { return {{"tune", split_mark("tune")}, {"mixed", split_mark("mixed")}}; }
nlohmann::json split_note_texts() { return {{"tune", tune_split_note()}, {"mixed", mixed_split_note()}}; }

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// A table's rows with typed access by column name.
struct Table {
  const CsvTable& t;
  std::string col(const Row& r, const std::string& name) const {
    const int c = t.column(name);
    return c < 0 ? std::string() : r[c];
  }
  double value(const Row& r, const std::string& name) const { return parse_number(col(r, name)); }
};

/// runs.csv's ok rows by (method, dataset) in runs.csv's order, then by threads; its splits and failures.
struct RunGroups {
  std::vector<Key> order;
  std::map<Key, std::map<int, std::vector<const Row*>>> ok;
  std::map<Key, std::string> split;
  std::map<std::tuple<std::string, std::string, int>, int> failed;
};

RunGroups group_runs(const Table& runs) {
  RunGroups g;
  for (const auto& r : runs.t.rows) {
    const Key key{runs.col(r, "method"), runs.col(r, "dataset")};
    if (!g.ok.count(key)) g.order.push_back(key), g.ok[key];
    g.split[key] = runs.col(r, "split");
    const int threads = std::atoi(runs.col(r, "threads").c_str());
    if (runs.col(r, "status") == "ok")
      g.ok[key][threads].push_back(&r);
    else
      ++g.failed[{key.first, key.second, threads}];
  }
  return g;
}

/// Deterministic columns: every declared one the rows have, from the first repeat; a repeat that
/// disagrees would be a determinism bug, and is said so rather than averaged away.
void add_accuracy(const Table& runs, const std::vector<const Row*>& rows, nlohmann::json& c) {
  for (const auto& h : runs.t.header) {
    const ColumnSpec* spec = find_column(runs_schema(), h);
    if (!spec || !spec->deterministic || spec->type == "text" || h.find("_lo") != std::string::npos ||
        h.find("_hi") != std::string::npos || h == "threads" || h == "repeat")
      continue;
    const double v = runs.value(*rows.front(), h);
    if (!std::isfinite(v)) continue;
    bool same = true;
    for (const auto* r : rows)
      same = same && (runs.value(*r, h) == v || (!std::isfinite(runs.value(*r, h)) && !std::isfinite(v)));
    c["accuracy"][h] =
        same ? nlohmann::json(v) : nlohmann::json{{"first_repeat", v}, {"differs_between_repeats", true}};
  }
  for (const auto& [name, lo, hi] : kWithInterval)
    if (c.contains("accuracy") && c["accuracy"].contains(name))
      c["interval"][name] = {number_or_null(runs.value(*rows.front(), lo)),
                             number_or_null(runs.value(*rows.front(), hi))};
}

/// Measurements: the median over the repeats with their range; stages: each ms_per_frame.* and
/// ms_per_pair.* column's median over the repeats (report.md's stage table, the stage plot).
void add_measured(const Table& runs, const std::vector<const Row*>& rows, nlohmann::json& c) {
  for (const char* m : kMeasured) {
    std::vector<double> v;
    for (const auto* r : rows)
      if (std::isfinite(runs.value(*r, m))) v.push_back(runs.value(*r, m));
    if (v.empty()) continue;
    c["measured"][m] = {{"median", median(v)},
                        {"min", *std::min_element(v.begin(), v.end())},
                        {"max", *std::max_element(v.begin(), v.end())},
                        {"repeats", v.size()}};
  }
  for (const auto& h : runs.t.header) {
    if (h.rfind("ms_per_frame.", 0) != 0 && h.rfind("ms_per_pair.", 0) != 0) continue;
    std::vector<double> v;
    for (const auto* r : rows) v.push_back(runs.value(*r, h));
    if (const double m = median_of_finite(v); std::isfinite(m)) c["stage_ms"][h] = m;
  }
}

nlohmann::json speedup_entries(const Table& runs, const RunGroups& g, const Key& key, uint64_t seed) {
  nlohmann::json out = nlohmann::json::array();
  const auto& by_threads = g.ok.at(key);
  if (by_threads.size() < 2 || by_threads.begin()->first != 1) return out;
  for (const auto& [threads, rows] : by_threads) {
    if (threads == 1) continue;
    std::vector<double> serial, parallel;
    for (const auto* s : by_threads.at(1))
      for (const auto* p : rows)
        if (runs.col(*s, "repeat") == runs.col(*p, "repeat"))
          serial.push_back(runs.value(*s, "total_s")), parallel.push_back(runs.value(*p, "total_s"));
    const PairedSpeedup sp = paired_speedup(serial, parallel, seed);
    out.push_back({{"method", key.first},
                   {"dataset", key.second},
                   {"split", g.split.at(key)},
                   {"threads", threads},
                   {"speedup", number_or_null(sp.value)},
                   {"lo", number_or_null(sp.interval.lo)},
                   {"hi", number_or_null(sp.interval.hi)},
                   {"paired_repeats", sp.repeats}});
  }
  return out;
}

/// Per dataset in the table's order: its split (the table's `split` column) and its name as tables print it.
nlohmann::json dataset_entries(const Table& table) {
  nlohmann::json out = nlohmann::json::array();
  std::set<std::string> seen;
  for (const auto& r : table.t.rows) {
    const std::string d = table.col(r, "dataset"), split = table.col(r, "split");
    if (d.empty() || !seen.insert(d).second) continue;
    out.push_back({{"dataset", d}, {"split", split}, {"marked", marked_dataset(d, split)}});
  }
  return out;
}

/// A sweep's values in the order a reader expects: numbers by value (then by text); values that are not
/// all numbers (an option's names) as the experiment lists them.
template <class Value>
void order_values(std::vector<Value>& values) {
  for (const auto& v : values)
    if (std::isnan(parse_number(v.value))) return;
  std::stable_sort(values.begin(), values.end(), [](const Value& a, const Value& b) {
    const double x = parse_number(a.value), y = parse_number(b.value);
    return x != y ? x < y : a.value < b.value;
  });
}

struct SweepValue {
  std::string value;
  std::vector<const Row*> rows;
};
struct Sweep {
  std::string key, parameter;
  std::vector<SweepValue> values;  ///< first appearance order
};

/// The tuning score of every swept (method key, parameter): per value its ATE RMSE on each column (the
/// entry's label before the dataset where it is a variant, and the dataset), the score (the median over the
/// columns of its ATE relative to the best ATE any value reached there; only where it ran on every
/// column) and its pairs within the thresholds over every finished run.
nlohmann::json sweep_entries(const Table& runs) {
  std::vector<Sweep> sweeps;
  for (const auto& r : runs.t.rows) {
    if (runs.col(r, "sweep_parameter").empty()) continue;
    const std::string key = runs.col(r, "method_key"), parameter = runs.col(r, "sweep_parameter");
    auto s = std::find_if(sweeps.begin(), sweeps.end(),
                          [&](const Sweep& x) { return x.key == key && x.parameter == parameter; });
    if (s == sweeps.end()) s = sweeps.insert(sweeps.end(), Sweep{key, parameter, {}});
    const std::string value = runs.col(r, "sweep_value");
    auto v = std::find_if(s->values.begin(), s->values.end(), [&](const SweepValue& x) { return x.value == value; });
    if (v == s->values.end()) v = s->values.insert(s->values.end(), SweepValue{value, {}});
    v->rows.push_back(&r);
  }
  auto column_of = [&](const Row& r) {
    const std::string of = runs.col(r, "sweep_of");
    return (of != runs.col(r, "method_key") ? of + " " : std::string()) + runs.col(r, "dataset");
  };
  nlohmann::json out = nlohmann::json::array();
  for (auto& s : sweeps) {
    std::vector<std::string> columns;
    for (const auto& v : s.values)
      for (const auto* r : v.rows)
        if (std::find(columns.begin(), columns.end(), column_of(*r)) == columns.end()) columns.push_back(column_of(*r));
    order_values(s.values);
    std::vector<std::vector<double>> ate(s.values.size(), std::vector<double>(columns.size(), NAN));
    for (size_t i = 0; i < s.values.size(); ++i)
      for (const auto* r : s.values[i].rows)
        if (runs.col(*r, "status") == "ok") {
          const size_t k = std::find(columns.begin(), columns.end(), column_of(*r)) - columns.begin();
          ate[i][k] = runs.value(*r, "ate_rmse_m");  // deterministic: every repeat and thread count alike
        }
    std::vector<double> best(columns.size(), NAN);
    for (size_t k = 0; k < columns.size(); ++k)
      for (const auto& per : ate)
        if (std::isfinite(per[k]) && !(per[k] >= best[k])) best[k] = per[k];
    nlohmann::json values = nlohmann::json::array();
    for (size_t i = 0; i < s.values.size(); ++i) {
      std::vector<double> relative;
      for (size_t k = 0; k < columns.size(); ++k)
        if (std::isfinite(ate[i][k]) && std::isfinite(best[k]) && best[k] > 0) relative.push_back(ate[i][k] / best[k]);
      double ok = 0, with_gt = 0;
      for (const auto* r : s.values[i].rows)
        if (runs.col(*r, "status") == "ok")
          ok += runs.value(*r, "pairs_gt_ok"), with_gt += runs.value(*r, "pairs_with_gt");
      nlohmann::json a = nlohmann::json::array();
      for (double x : ate[i]) a.push_back(number_or_null(x));
      const bool complete = relative.size() == columns.size() && !relative.empty();
      values.push_back({{"value", s.values[i].value},
                        {"ate_rmse_m", a},
                        {"score", number_or_null(complete ? median(relative) : NAN)},
                        {"pairs_gt_ok", number_or_null(ok)},
                        {"pairs_with_gt", number_or_null(with_gt)}});
    }
    out.push_back({{"method_key", s.key}, {"parameter", s.parameter}, {"columns", columns}, {"values", values}});
  }
  return out;
}

/// Per method in the table's order: the median over its rows of each count.* column, where given.
nlohmann::json pair_count_entries(const Table& pairs) {
  nlohmann::json out = nlohmann::json::array();
  std::vector<std::string> methods;
  for (const auto& r : pairs.t.rows)
    if (std::find(methods.begin(), methods.end(), pairs.col(r, "method")) == methods.end())
      methods.push_back(pairs.col(r, "method"));
  for (const auto& m : methods) {
    nlohmann::json counts = nlohmann::json::object();
    for (const auto& h : pairs.t.header) {
      if (h.rfind("count.", 0) != 0) continue;
      std::vector<double> v;
      for (const auto& r : pairs.t.rows)
        if (pairs.col(r, "method") == m && !pairs.col(r, h).empty()) v.push_back(pairs.value(r, h));
      if (!v.empty()) counts[h] = {{"median", number_or_null(median(v))}, {"pairs", v.size()}};
    }
    out.push_back({{"method", m}, {"counts", counts}});
  }
  return out;
}

/// A pairwise folder's per-method figures over every drawn pair (all datasets and magnitudes): ground-truth
/// outliers left and correspondences kept (sums), pairs estimated and within the thresholds, the median
/// translation and rotation error of the estimated pairs and the median time; and the outliers and
/// correspondences per method and dataset.
nlohmann::json pairwise_entries(const Table& pw) {
  std::vector<std::string> methods, datasets;
  for (const auto& r : pw.t.rows) {
    if (pw.col(r, "magnitude").empty()) continue;
    if (std::find(methods.begin(), methods.end(), pw.col(r, "method")) == methods.end())
      methods.push_back(pw.col(r, "method"));
    if (std::find(datasets.begin(), datasets.end(), pw.col(r, "dataset")) == datasets.end())
      datasets.push_back(pw.col(r, "dataset"));
  }
  std::sort(datasets.begin(), datasets.end());
  auto sum_of = [&](const std::string& m, const std::string* d, const char* col) {  // counts: integers
    long long s = 0;
    for (const auto& r : pw.t.rows)
      if (!pw.col(r, "magnitude").empty() && pw.col(r, "method") == m && (!d || pw.col(r, "dataset") == *d) &&
          !pw.col(r, col).empty())
        s += std::stoll(pw.col(r, col));
    return s;
  };
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : methods) {
    std::map<std::string, std::vector<double>> given;
    size_t n = 0, ok = 0, success = 0;
    for (const auto& r : pw.t.rows) {
      if (pw.col(r, "magnitude").empty() || pw.col(r, "method") != m) continue;
      ++n, ok += pw.col(r, "ok") == "1", success += pw.col(r, "success") == "1";
      for (const char* c : {"trans_err_cm", "rot_err_deg", "ms"})
        if (!pw.col(r, c).empty() && !std::isnan(pw.value(r, c))) given[c].push_back(pw.value(r, c));
    }
    nlohmann::json per_dataset = nlohmann::json::array();
    for (const auto& d : datasets)
      per_dataset.push_back(
          {{"dataset", d}, {"outliers", sum_of(m, &d, "gt_outliers")}, {"kept", sum_of(m, &d, "kept")}});
    nlohmann::json entry{{"method", m},
                         {"pairs", n},
                         {"ok", ok},
                         {"success", success},
                         {"outliers", sum_of(m, nullptr, "gt_outliers")},
                         {"kept", sum_of(m, nullptr, "kept")},
                         {"datasets", per_dataset}};
    for (const char* c : {"trans_err_cm", "rot_err_deg", "ms"})
      entry[std::string(c) + "_median"] = number_or_null(given[c].empty() ? NAN : median(given[c]));
    out.push_back(entry);
  }
  return out;
}

}  // namespace

nlohmann::json results_summary(const CsvTable& runs_table, uint64_t seed) {
  const Table runs{runs_table};
  const RunGroups g = group_runs(runs);
  nlohmann::json cells = nlohmann::json::array(), speedups = nlohmann::json::array();
  for (const auto& key : g.order) {
    for (const auto& [threads, rows] : g.ok.at(key)) {
      nlohmann::json c{
          {"method", key.first},
          {"dataset", key.second},
          {"split", g.split.at(key)},
          {"threads", threads},
          {"repeats_ok", rows.size()},
          {"repeats_failed",
           g.failed.count({key.first, key.second, threads}) ? g.failed.at({key.first, key.second, threads}) : 0}};
      add_accuracy(runs, rows, c);
      add_measured(runs, rows, c);
      cells.push_back(c);
    }
    for (auto& s : speedup_entries(runs, g, key, seed)) speedups.push_back(std::move(s));
  }
  nlohmann::json out{{"results_schema_version", kResultsSchemaVersion},
                     {"speedup_definition",
                      "median over the repeats of each repeat's own serial / parallel total_s ratio; "
                      "95% percentile bootstrap over the repeats (null with fewer than 3 paired)"},
                     {"cells", cells},
                     {"speedups", speedups},
                     {"datasets", dataset_entries(runs)},
                     {"split_marks", split_marks()},
                     {"split_notes", split_note_texts()}};
  const nlohmann::json sweeps = sweep_entries(runs);
  if (!sweeps.empty()) out["sweeps"] = sweeps;
  return out;
}

void write_results_summary(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path runs = fs::path(dir) / "runs.csv", pairs = fs::path(dir) / "pairs.csv",
                 pairwise = fs::path(dir) / "pairwise.csv";
  if (!fs::exists(runs) && !fs::exists(pairwise)) return;
  nlohmann::json out;
  if (fs::exists(runs)) {
    out = results_summary(read_csv(runs.string()), 1);
    if (fs::exists(pairs)) {
      const CsvTable table = read_csv(pairs.string());
      out["pairs"] = pair_count_entries(Table{table});
    }
  } else {
    const CsvTable table = read_csv(pairwise.string());
    out = {{"results_schema_version", kResultsSchemaVersion},
           {"datasets", dataset_entries(Table{table})},
           {"split_marks", split_marks()},
           {"split_notes", split_note_texts()},
           {"pairwise", pairwise_entries(Table{table})}};
  }
  if (auto meshes = mesh_summary(dir); !meshes.is_null()) out["meshes"] = std::move(meshes);
  write_file_atomic((fs::path(dir) / "summary.json").string(), out.dump(1) + "\n");
}

}  // namespace rgbd
