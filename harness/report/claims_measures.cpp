#include "harness/report/claims_measures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/metrics/stats.hpp"
#include "harness/metrics/uncertainty.hpp"
#include "harness/results/experiment.hpp"
#include "harness/results/splits.hpp"

namespace rgbd {

namespace claims_measure_detail {

namespace fs = std::filesystem;

/// A results folder as the measures read it: which unit and split each dataset belongs to (from its
/// config.yaml), and its tables, each read once.
class Folder {
 public:
  Folder(const std::string& dir, const std::vector<std::string>& units) : dir_(dir), units_(units) {
    const auto config = fs::path(dir) / "config.yaml";
    std::ifstream in(config);
    if (!in) throw InputError(config.string() + ": missing (the folder's experiment, which names its datasets)");
    std::stringstream text;
    text << in.rdbuf();
    for (const auto& d : parse_experiment(text.str(), config.string(), "", "").datasets) {
      unit_[d.name] = dataset_unit(d);
      split_[d.name] = dataset_split(d);
    }
  }

  /// The group a dataset's rows go to: its unit when units were asked for ("" for a unit not asked for),
  /// else the dataset itself with its split's mark.
  std::string group(const std::string& dataset) const {
    const auto it = unit_.find(dataset);
    if (it == unit_.end()) return "";
    if (units_.empty()) return dataset + split_mark(split_.at(dataset)) + " (" + it->second + ")";
    return std::find(units_.begin(), units_.end(), it->second) != units_.end() ? it->second : "";
  }

  const CsvTable& table(const std::string& name) {
    auto it = tables_.find(name);
    if (it == tables_.end()) it = tables_.emplace(name, read_csv_or_gz((fs::path(dir_) / name).string())).first;
    return it->second;
  }

  std::string name() const { return fs::path(dir_).filename().string(); }
  const std::string& dir() const { return dir_; }
  const std::vector<std::string>& units() const { return units_; }

 private:
  std::string dir_;
  std::vector<std::string> units_;
  std::map<std::string, std::string> unit_, split_;
  std::map<std::string, CsvTable> tables_;
};

/// A table's rows by column name.
struct Rows {
  const CsvTable& t;
  std::string where;
  int col(const std::string& name) const {
    const int c = t.column(name);
    if (c < 0) throw InputError(where + ": no column '" + name + "'");
    return c;
  }
  const std::string& at(size_t row, const std::string& name) const { return t.rows[row][size_t(col(name))]; }
  double num(size_t row, const std::string& name) const { return parse_number(at(row, name)); }
  bool has(const std::string& name) const { return t.column(name) >= 0; }
};

/// Per group: the values that go into it and what was left out.
struct Acc {
  std::vector<double> values;
  size_t unmeasured = 0, failed_a = 0, failed_b = 0, paired = 0;
};
using Groups = std::map<std::string, Acc>;

/// The groups in the order asked for (every unit of the claim), reduced by `reduce`; units without data are
/// missing.
Measurement collect(const Folder& f, const Groups& groups, const std::function<double(const Acc&)>& reduce,
                    const std::string& source) {
  Measurement m;
  m.source = f.name() + "/" + source;
  std::vector<std::string> order = f.units();
  if (order.empty())
    for (const auto& [g, _] : groups) order.push_back(g);
  for (const auto& u : order) {
    const auto it = groups.find(u);
    const double v = it == groups.end() ? NAN : reduce(it->second);
    if (!std::isfinite(v)) {
      m.missing.push_back(u);
      continue;
    }
    const Acc& a = it->second;
    m.values.push_back({u, v, a.paired ? a.paired : a.values.size(), a.unmeasured, a.failed_a, a.failed_b});
    if (a.paired)  // two arms on the same pairs: the share of them each failed, a minus b
      m.failure_difference.push_back(
          {u, (double(a.failed_a) - double(a.failed_b)) / double(a.paired), a.paired, 0, a.failed_a, a.failed_b});
  }
  return m;
}

double mean_of(const Acc& a) { return a.values.empty() ? NAN : exact_mean(a.values); }
double median_of(const Acc& a) { return a.values.empty() ? NAN : median(a.values); }

/// The rows of one run per (method, dataset): the lowest thread count and the first repeat (the accuracy
/// columns are the same in every repeat: summary.json flags a repeat where they differ).
bool first_run(const Rows& r, size_t row) { return (!r.has("repeat") || r.at(row, "repeat") == "0"); }

std::string pair_key(const Rows& r, size_t row) {
  return r.at(row, "dataset") + "|" + r.at(row, "target") + "|" + r.at(row, "source");
}

// --- Per-pair measures (pairs.csv) -------------------------------------------------------------------------

/// Arms a and b on the pairs both ran (lowest thread count, first repeat), with ground truth.
struct PairedRows {
  std::map<std::string, std::pair<size_t, size_t>> rows;  ///< pair key -> (row of a, row of b)
};

PairedRows pair_rows(const Rows& r, const std::string& a, const std::string& b, const std::string& suffix) {
  std::map<std::string, size_t> ra, rb;
  std::map<std::string, int> lowest;
  for (size_t i = 0; i < r.t.rows.size(); ++i) {
    const auto& m = r.at(i, "method");
    if ((m != a && m != b) || !first_run(r, i) || r.at(i, "has_gt") != "1") continue;
    const auto& d = r.at(i, "dataset");
    if (!suffix.empty() && (d.size() < suffix.size() || d.compare(d.size() - suffix.size(), suffix.size(), suffix)))
      continue;
    const int threads = std::stoi(r.at(i, "threads"));
    auto [it, fresh] = lowest.emplace(m + "|" + d, threads);
    if (!fresh && threads > it->second) continue;
    it->second = threads;
    (m == a ? ra : rb)[pair_key(r, i)] = i;
  }
  PairedRows out;
  for (const auto& [k, i] : ra) {
    const auto j = rb.find(k);
    if (j != rb.end()) out.rows[k] = {i, j->second};
  }
  return out;
}

std::string optional_param(const MeasureSpec& s, const std::string& key) {
  const auto it = s.params.find(key);
  return it == s.params.end() || it->second.empty() ? "" : it->second.front();
}

/// The share of pairs within the success bounds, a minus b, paired over the pairs both ran. A pair an arm
/// did not estimate counts as not within the bounds (FailureRule::NotInBounds), and is counted.
Measurement pair_success_difference(const MeasureSpec& s, Folder& f) {
  const Rows r{f.table("pairs.csv"), f.name() + "/pairs.csv"};
  Groups g;
  std::map<std::string, std::pair<size_t, size_t>> ok;
  for (const auto& [key, ij] : pair_rows(r, s.param("a"), s.param("b"), optional_param(s, "datasets")).rows) {
    const std::string group = f.group(r.at(ij.first, "dataset"));
    if (group.empty()) continue;
    Acc& acc = g[group];
    acc.values.push_back(double(r.at(ij.first, "gt_ok") == "1") - double(r.at(ij.second, "gt_ok") == "1"));
    acc.failed_a += r.at(ij.first, "method_ok") != "1";
    acc.failed_b += r.at(ij.second, "method_ok") != "1";
  }
  return collect(f, g, mean_of, "pairs.csv gt_ok, " + s.param("a") + " minus " + s.param("b") + ", paired over pairs");
}

/// One pair's value for pair_value_difference; NaN when the pair has none.
double pair_value(const Rows& r, size_t row, const std::string& value) {
  if (value == "share_correct_matches") {
    const double n = r.num(row, "matches"), wrong = r.num(row, "gt_outliers");
    return n > 0 && std::isfinite(wrong) ? 1 - wrong / n : NAN;
  }
  return r.num(row, value);
}

/// The median over the pairs both arms estimated of a's value minus b's (FailureRule::BothEstimated); each
/// arm's failed pairs are counted, and the difference of their shares is returned as failure_difference.
Measurement pair_value_difference(const MeasureSpec& s, Folder& f) {
  const Rows r{f.table("pairs.csv"), f.name() + "/pairs.csv"};
  const std::string value = s.param("value");
  Groups g;
  for (const auto& [key, ij] : pair_rows(r, s.param("a"), s.param("b"), optional_param(s, "datasets")).rows) {
    const std::string group = f.group(r.at(ij.first, "dataset"));
    if (group.empty()) continue;
    Acc& acc = g[group];
    const bool ok_a = r.at(ij.first, "method_ok") == "1", ok_b = r.at(ij.second, "method_ok") == "1";
    acc.failed_a += !ok_a;
    acc.failed_b += !ok_b;
    ++acc.paired;
    const double va = ok_a ? pair_value(r, ij.first, value) : NAN, vb = ok_b ? pair_value(r, ij.second, value) : NAN;
    if (std::isfinite(va) && std::isfinite(vb))
      acc.values.push_back(va - vb);
    else
      acc.unmeasured += ok_a && ok_b;
  }
  return collect(
      f, g, median_of,
      "pairs.csv " + value + ", " + s.param("a") + " minus " + s.param("b") + ", median over the pairs both estimated");
}

/// The median over a method's pairs of num / den (pairs where den is not positive leave the denominator).
Measurement pair_ratio_median(const MeasureSpec& s, Folder& f) {
  const Rows r{f.table("pairs.csv"), f.name() + "/pairs.csv"};
  const std::string method = s.param("method"), num = s.param("num"), den = s.param("den");
  Groups g;
  for (size_t i = 0; i < r.t.rows.size(); ++i) {
    if (r.at(i, "method") != method || !first_run(r, i)) continue;
    const std::string group = f.group(r.at(i, "dataset"));
    if (group.empty()) continue;
    const double a = r.num(i, num), b = r.num(i, den);
    if (b > 0 && std::isfinite(a))
      g[group].values.push_back(a / b);
    else
      ++g[group].unmeasured;
  }
  return collect(f, g, median_of, "pairs.csv " + num + " / " + den + ", median over pairs");
}

// --- Per-run measures (runs.csv, summary.json) --------------------------------------------------------------

/// The value of a runs.csv column per (method, dataset): the lowest thread count, first repeat.
std::map<std::pair<std::string, std::string>, double> run_values(const Rows& r,
                                                                 const std::function<double(size_t)>& v) {
  std::map<std::pair<std::string, std::string>, std::pair<int, double>> best;
  for (size_t i = 0; i < r.t.rows.size(); ++i) {
    if (!first_run(r, i) || (r.has("status") && r.at(i, "status") != "ok")) continue;
    const auto key = std::make_pair(r.at(i, "method"), r.at(i, "dataset"));
    const int threads = std::stoi(r.at(i, "threads"));
    auto it = best.find(key);
    if (it == best.end() || threads < it->second.first) best[key] = {threads, v(i)};
  }
  std::map<std::pair<std::string, std::string>, double> out;
  for (const auto& [k, tv] : best) out[k] = tv.second;
  return out;
}

/// Arm a's value minus arm b's per dataset of a unit (the unit's datasets averaged), scaled.
Measurement run_difference(const MeasureSpec& s, Folder& f, const std::string& column, double scale,
                           const std::string& what) {
  const Rows r{f.table("runs.csv"), f.name() + "/runs.csv"};
  const auto v = run_values(r, [&](size_t i) { return scale * r.num(i, column); });
  const std::string a = s.param("a"), b = s.param("b"), only = optional_param(s, "datasets");
  Groups g;
  for (const auto& [key, va] : v) {
    if (key.first != a || (!only.empty() && key.second.find(only) == std::string::npos)) continue;
    const std::string group = f.group(key.second);
    const auto vb = v.find({b, key.second});
    if (group.empty() || vb == v.end()) continue;
    if (std::isfinite(va) && std::isfinite(vb->second))
      g[group].values.push_back(va - vb->second);
    else
      ++g[group].unmeasured;
  }
  return collect(f, g, mean_of, "runs.csv " + what + ", " + a + " minus " + b);
}

Measurement ate_difference(const MeasureSpec& s, Folder& f) {
  return run_difference(s, f, "ate_rmse_m", 100.0, "ate_rmse_m (cm)");
}

/// Milliseconds per frame of a run: its total time over its frames.
double ms_per_frame(const Rows& r, size_t i) { return 1000 * r.num(i, "total_s") / r.num(i, "frames"); }

Measurement time_per_frame(const MeasureSpec& s, Folder& f) {
  const Rows r{f.table("runs.csv"), f.name() + "/runs.csv"};
  const std::string method = s.param("method");
  Groups g;
  for (const auto& [key, v] : run_values(r, [&](size_t i) { return ms_per_frame(r, i); })) {
    const std::string group = f.group(key.second);
    if (key.first == method && !group.empty()) g[group].values.push_back(v);
  }
  return collect(f, g, mean_of, "runs.csv total_s / frames (ms per frame), " + method);
}

Measurement time_ratio(const MeasureSpec& s, Folder& f) {
  const Rows r{f.table("runs.csv"), f.name() + "/runs.csv"};
  const auto v = run_values(r, [&](size_t i) { return ms_per_frame(r, i); });
  const std::string a = s.param("a"), b = s.param("b");
  Groups g;
  for (const auto& [key, va] : v) {
    const auto vb = v.find({b, key.second});
    const std::string group = f.group(key.second);
    if (key.first == a && vb != v.end() && !group.empty()) g[group].values.push_back(va / vb->second);
  }
  return collect(f, g, mean_of, "runs.csv total_s / frames, " + a + " over " + b);
}

/// A stage's mean time per pair over the largest of the other stages' (per pair or per frame): above 1, it
/// is the slowest stage.
Measurement stage_ratio(const MeasureSpec& s, Folder& f) {
  const Rows r{f.table("runs.csv"), f.name() + "/runs.csv"};
  const std::string method = s.param("method"), stage = s.param("stage");
  const auto v = run_values(r, [&](size_t i) {
    double other = 0;
    for (size_t c = 0; c < r.t.header.size(); ++c) {
      const auto& h = r.t.header[c];
      if ((h.rfind("ms_per_pair.", 0) == 0 || h.rfind("ms_per_frame.", 0) == 0) && h != stage &&
          h != "ms_per_frame.load")
        other = std::max(other, parse_number(r.t.rows[i][c]));
    }
    return other > 0 ? r.num(i, stage) / other : NAN;
  });
  Groups g;
  for (const auto& [key, x] : v) {
    const std::string group = f.group(key.second);
    if (key.first == method && !group.empty() && std::isfinite(x)) g[group].values.push_back(x);
  }
  return collect(f, g, mean_of, "runs.csv " + stage + " over the slowest other stage (load excluded), " + method);
}

/// summary.json's speedup (the one definition: harness/metrics/uncertainty.hpp paired_speedup) of the
/// dataset with the most frames per unit (at: most), or that minus the speedup of the fewest (at: growth).
Measurement speedup(const MeasureSpec& s, Folder& f) {
  const auto path = fs::path(f.dir()) / "summary.json";
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": missing");
  const auto summary = nlohmann::json::parse(in);
  const Rows r{f.table("runs.csv"), f.name() + "/runs.csv"};
  std::map<std::string, double> frames;
  for (size_t i = 0; i < r.t.rows.size(); ++i) frames[r.at(i, "dataset")] = r.num(i, "frames");
  std::map<std::string, std::map<double, double>> by;  // group -> frames -> speedup
  for (const auto& sp : summary.at("speedups")) {
    if (!sp.at("speedup").is_number()) continue;
    const std::string d = sp.at("dataset").get<std::string>(), group = f.group(d);
    if (!group.empty()) by[group][frames[d]] = sp.at("speedup").get<double>();
  }
  const bool growth = s.param("at") == "growth";
  Groups g;
  for (const auto& [group, curve] : by) {
    if (growth && curve.size() < 2) continue;
    g[group].values.push_back(curve.rbegin()->second - (growth ? curve.begin()->second : 0.0));
    g[group].paired = size_t(curve.rbegin()->first);
  }
  return collect(f, g, mean_of,
                 std::string("summary.json speedups") +
                     (growth ? ", most frames minus fewest" : ", the most frames of each unit"));
}

// --- Per-frame and analysis files ---------------------------------------------------------------------------

/// The share of a method's frames (that prepared) whose column is below a bound.
Measurement frame_share_below(const MeasureSpec& s, Folder& f) {
  const Rows r{f.table("frames.csv"), f.name() + "/frames.csv"};
  const std::string method = s.param("method"), column = s.param("column");
  const double below = std::stod(s.param("below"));
  Groups g;
  for (size_t i = 0; i < r.t.rows.size(); ++i) {
    if (r.at(i, "method") != method || !first_run(r, i)) continue;
    const std::string group = f.group(r.at(i, "dataset"));
    if (group.empty()) continue;
    if (r.at(i, "ok") != "1") {
      ++g[group].unmeasured;
      continue;
    }
    g[group].values.push_back(double(r.num(i, column) < below));
  }
  return collect(f, g, mean_of, "frames.csv " + column + " < " + s.param("below") + ", " + method);
}

/// The share of frames localised from three landmarks, datasets named with `a` minus those named with `b`
/// (localisation_<dataset>.csv of `rgbd-bench localise`).
Measurement localised_share_difference(const MeasureSpec& s, Folder& f) {
  std::map<std::string, std::map<std::string, double>> share;  // group -> "a"/"b" -> share
  for (const auto& e : fs::directory_iterator(f.dir())) {
    const std::string name = e.path().filename().string(), prefix = "localisation_";
    if (name.rfind(prefix, 0) != 0 || e.path().extension() != ".csv") continue;
    const std::string dataset = name.substr(prefix.size(), name.size() - prefix.size() - 4);
    const std::string arm = dataset.find(s.param("a")) != std::string::npos   ? "a"
                            : dataset.find(s.param("b")) != std::string::npos ? "b"
                                                                              : "";
    const std::string group = f.group(dataset);
    if (arm.empty() || group.empty()) continue;
    const Rows r{f.table(name), f.name() + "/" + name};
    size_t localised = 0;
    for (size_t i = 0; i < r.t.rows.size(); ++i) localised += r.at(i, "localised") == "1";
    share[group][arm] = r.t.rows.empty() ? NAN : double(localised) / double(r.t.rows.size());
  }
  Groups g;
  for (const auto& [group, arms] : share)
    if (arms.count("a") && arms.count("b")) g[group].values.push_back(arms.at("a") - arms.at("b"));
  return collect(f, g, mean_of, "localisation_*.csv localised share, " + s.param("a") + " minus " + s.param("b"));
}

/// room_width.csv (`rgbd-bench room-width`): mean |error| over the measured places of the walls `real_m`
/// apart (% of it), or (statistic: pooled) |sum of errors| over the sum of the real widths of every measured
/// place (%). Unmeasured places leave the denominator and are counted.
Measurement room_width_error(const MeasureSpec& s, Folder& f) {
  const Rows r{f.table("room_width.csv"), f.name() + "/room_width.csv"};
  const std::string method = s.param("method");
  const bool pooled = optional_param(s, "statistic") == "pooled";
  const double real = pooled ? 0 : std::stod(s.param("real_m"));
  std::map<std::string, std::pair<std::vector<double>, double>> errors;  // group -> (errors, sum of real)
  Groups g;
  for (size_t i = 0; i < r.t.rows.size(); ++i) {
    if (r.at(i, "method") != method || (!pooled && std::abs(r.num(i, "real_m") - real) > 1e-9)) continue;
    const std::string group = f.group(r.at(i, "dataset"));
    if (group.empty()) continue;
    const double e = r.num(i, "error_m");
    if (!std::isfinite(e)) {
      ++g[group].unmeasured;
      continue;
    }
    errors[group].first.push_back(pooled ? e : std::abs(e));
    errors[group].second += r.num(i, "real_m");
  }
  for (const auto& [group, es] : errors)
    g[group].values.push_back(pooled ? 100 * std::abs(exact_sum(es.first)) / es.second
                                     : 100 * exact_mean(es.first) / real);
  return collect(f, g, mean_of,
                 std::string("room_width.csv error_m, ") +
                     (pooled ? "|sum of errors| / sum of real widths (%)" : "mean |error| / real width (%)"));
}

/// cloud_error.csv (`rgbd-bench cloud-error`): a column per dataset, in cm.
Measurement cloud_error(const MeasureSpec& s, Folder& f) {
  const Rows r{f.table("cloud_error.csv"), f.name() + "/cloud_error.csv"};
  const std::string column = s.param("column"), method = optional_param(s, "method");
  Groups g;
  for (size_t i = 0; i < r.t.rows.size(); ++i) {
    const std::string group = f.group(r.at(i, "dataset"));
    if (group.empty() || (!method.empty() && r.at(i, "method") != method)) continue;
    const double v = 100 * r.num(i, column);
    if (std::isfinite(v))
      g[group].values.push_back(v);
    else
      ++g[group].unmeasured;
  }
  return collect(f, g, mean_of, "cloud_error.csv " + column + " (cm)");
}

// --- The pairwise benchmark (pairwise.csv) ------------------------------------------------------------------

/// Outliers per pair left by a method (pairs with no count leave the denominator and are counted).
Measurement pairwise_outliers_per_pair(const MeasureSpec& s, Folder& f) {
  const Rows r{f.table("pairwise.csv"), f.name() + "/pairwise.csv"};
  const std::string method = s.param("method");
  Groups g;
  for (size_t i = 0; i < r.t.rows.size(); ++i) {
    if (r.at(i, "method") != method) continue;
    const std::string group = f.group(r.at(i, "dataset"));
    if (group.empty()) continue;
    const double n = r.num(i, "gt_outliers");
    if (std::isfinite(n) && r.at(i, "ok") == "1")
      g[group].values.push_back(n);
    else
      ++g[group].unmeasured;
  }
  return collect(f, g, mean_of, "pairwise.csv gt_outliers per estimated pair, " + method);
}

/// Per pair of the pairwise benchmark: a's value minus b's, over the pairs both estimated.
Groups pairwise_differences(Folder& f, const std::string& a, const std::string& b,
                            const std::function<double(const Rows&, size_t)>& value) {
  const Rows r{f.table("pairwise.csv"), f.name() + "/pairwise.csv"};
  std::map<std::string, size_t> rb;
  for (size_t i = 0; i < r.t.rows.size(); ++i)
    if (r.at(i, "method") == b) rb[pair_key(r, i)] = i;
  Groups g;
  for (size_t i = 0; i < r.t.rows.size(); ++i) {
    if (r.at(i, "method") != a) continue;
    const std::string group = f.group(r.at(i, "dataset"));
    const auto j = rb.find(pair_key(r, i));
    if (group.empty() || j == rb.end()) continue;
    Acc& acc = g[group];
    ++acc.paired;
    acc.failed_a += r.at(i, "ok") != "1";
    acc.failed_b += r.at(j->second, "ok") != "1";
    const double va = value(r, i), vb = value(r, j->second);
    if (std::isfinite(va) && std::isfinite(vb))
      acc.values.push_back(va - vb);
    else
      ++acc.unmeasured;
  }
  return g;
}

/// Outliers / kept matches, a minus b, mean over the pairs both kept matches for; with several (a, b)
/// pairs of arms, each unit's largest (least favourable) difference.
Measurement pairwise_rate_difference(const MeasureSpec& s, Folder& f) {
  const auto& as = s.params.at("a");
  const auto& bs = s.params.at("b");
  if (as.size() != bs.size()) throw ConfigError("measure pairwise_rate_difference: a and b need as many arms");
  const auto rate = [](const Rows& r, size_t i) {
    const double kept = r.num(i, "kept"), out = r.num(i, "gt_outliers");
    return r.at(i, "ok") == "1" && kept > 0 && std::isfinite(out) ? out / kept : NAN;
  };
  Groups worst;
  std::map<std::string, double> largest;
  for (size_t k = 0; k < as.size(); ++k) {
    for (auto& [group, acc] : pairwise_differences(f, as[k], bs[k], rate)) {
      if (acc.values.empty()) continue;
      const double v = exact_mean(acc.values);
      if (!largest.count(group) || v > largest[group]) {
        largest[group] = v;
        worst[group] = acc;
        worst[group].values = {v};
      }
    }
  }
  return collect(f, worst, mean_of, "pairwise.csv gt_outliers / kept, a minus b, the least favourable of the arms");
}

Measurement pairwise_value_difference(const MeasureSpec& s, Folder& f) {
  const std::string value = s.param("value");
  auto g =
      pairwise_differences(f, s.param("a"), s.param("b"), [&](const Rows& r, size_t i) { return r.num(i, value); });
  return collect(f, g, median_of,
                 "pairwise.csv " + value + ", " + s.param("a") + " minus " + s.param("b") + ", median over pairs");
}

struct Kind {
  std::string name;
  std::vector<std::string> required, optional;
  Measurement (*run)(const MeasureSpec&, Folder&);
};

const std::vector<Kind>& kinds() {
  static const std::vector<Kind> k = {
      {"pair_success_difference", {"a", "b"}, {"datasets"}, pair_success_difference},
      {"pair_value_difference", {"a", "b", "value"}, {"datasets"}, pair_value_difference},
      {"pair_ratio_median", {"method", "num", "den"}, {}, pair_ratio_median},
      {"ate_difference", {"a", "b"}, {"datasets"}, ate_difference},
      {"time_per_frame", {"method"}, {}, time_per_frame},
      {"time_ratio", {"a", "b"}, {}, time_ratio},
      {"stage_ratio", {"method", "stage"}, {}, stage_ratio},
      {"speedup", {"at"}, {}, speedup},
      {"frame_share_below", {"method", "column", "below"}, {}, frame_share_below},
      {"localised_share_difference", {"a", "b"}, {}, localised_share_difference},
      {"room_width_error", {"method"}, {"real_m", "statistic"}, room_width_error},
      {"cloud_error", {"column"}, {"method"}, cloud_error},
      {"pairwise_outliers_per_pair", {"method"}, {}, pairwise_outliers_per_pair},
      {"pairwise_rate_difference", {"a", "b"}, {}, pairwise_rate_difference},
      {"pairwise_value_difference", {"a", "b", "value"}, {}, pairwise_value_difference},
  };
  return k;
}

const Kind* find_kind(const std::string& name) {
  for (const auto& k : kinds())
    if (k.name == name) return &k;
  return nullptr;
}

}  // namespace claims_measure_detail

const std::vector<std::string>& measure_kinds() {
  using namespace claims_measure_detail;
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& k : kinds()) n.push_back(k.name);
    return n;
  }();
  return names;
}

std::vector<std::string> measure_problems(const MeasureSpec& spec) {
  using namespace claims_measure_detail;
  const Kind* k = find_kind(spec.kind);
  if (!k) return {"unknown measure kind '" + spec.kind + "'"};
  std::vector<std::string> out;
  for (const auto& p : k->required)
    if (!spec.params.count(p)) out.push_back("measure " + spec.kind + " needs '" + p + "'");
  for (const auto& [p, _] : spec.params)
    if (std::find(k->required.begin(), k->required.end(), p) == k->required.end() &&
        std::find(k->optional.begin(), k->optional.end(), p) == k->optional.end())
      out.push_back("measure " + spec.kind + " takes no '" + p + "'");
  if (spec.kind == "room_width_error" && !spec.params.count("real_m") &&
      (!spec.params.count("statistic") || spec.params.at("statistic").front() != "pooled"))
    out.push_back("measure room_width_error needs real_m unless statistic is pooled");
  return out;
}

Measurement measure(const MeasureSpec& spec, const std::string& folder, const std::vector<std::string>& units) {
  using namespace claims_measure_detail;
  const Kind* k = find_kind(spec.kind);
  if (!k) throw ConfigError("unknown measure kind '" + spec.kind + "'");
  Folder f(folder, units);
  return k->run(spec, f);
}

}  // namespace rgbd
