#include "harness/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/metrics/uncertainty.hpp"
#include "harness/report/comparison.hpp"
#include "harness/report/mesh_report.hpp"
#include "harness/report/plots.hpp"
#include "harness/results/published.hpp"
#include "harness/results/result_maps.hpp"
#include "harness/results/splits.hpp"

namespace rgbd {
namespace {

/// One (method, dataset, threads) group: its repeats' rows.
struct Group {
  std::string method, dataset;
  int threads = 1;
  std::vector<const std::vector<std::string>*> rows;
};

/// What every section of report.md reads: runs.csv, its ok runs grouped by (method, dataset, threads),
/// its failed runs, and the tune-split marks.
struct ReportData {
  CsvTable runs;
  std::vector<Group> groups;
  std::vector<const std::vector<std::string>*> failed;
  std::map<std::string, std::string> split;  ///< dataset -> "tune" / "mixed" / "test" (experiments/splits.yaml)
  std::string tune_note;                     ///< the marks' footnotes, "" when no dataset is (partly) tuned on

  std::string col(const std::vector<std::string>& row, const std::string& name) const {
    const int c = runs.column(name);
    return c < 0 ? std::string() : row[c];
  }
  /// A dataset's cell: a number measured on data some default was tuned on is fitted, not a
  /// generalisation, and says so with a dagger (a double one where only some of its frames were).
  std::string ds_cell(const std::string& d) const {
    const auto it = split.find(d);
    return marked_dataset(d, it == split.end() ? "" : it->second);
  }
  /// The median of `name` over the group's repeats.
  double med(const Group& g, const std::string& name) const {
    std::vector<double> v;
    for (auto* r : g.rows) v.push_back(parse_number(col(*r, name)));
    return median_of_finite(v);
  }
  /// The one speedup definition (paired_speedup, harness/metrics/uncertainty.hpp): each repeat's own
  /// serial / parallel ratio of `name`, their median, so the report says what the CI gate checks.
  PairedSpeedup paired(const Group& serial, const Group& parallel, const std::string& name) const {
    std::vector<double> s, p;
    for (auto* a : serial.rows)
      for (auto* b : parallel.rows)
        if (col(*a, "repeat") == col(*b, "repeat"))
          s.push_back(parse_number(col(*a, name))), p.push_back(parse_number(col(*b, name)));
    return paired_speedup(s, p, 1);
  }
  /// The median over repeats of the sum of the columns starting with `prefix` (stage times).
  double stage_sum(const Group& g, const std::string& prefix) const {
    std::vector<double> v;
    for (auto* r : g.rows) {
      double s = 0;
      bool any = false;
      for (size_t c = 0; c < runs.header.size(); ++c)
        if (runs.header[c].rfind(prefix, 0) == 0 && !(*r)[c].empty()) s += parse_number((*r)[c]), any = true;
      v.push_back(any ? s : NAN);
    }
    return median_of_finite(v);
  }
};

ReportData read_report_data(const std::string& dir) {
  ReportData d;
  d.runs = read_csv((std::filesystem::path(dir) / "runs.csv").string());
  std::set<std::string> marked;
  for (const auto& row : d.runs.rows) {
    d.split[d.col(row, "dataset")] = d.col(row, "split");
    marked.insert(d.col(row, "split"));
  }
  d.tune_note = split_notes(marked);
  for (const auto& row : d.runs.rows) {
    if (d.col(row, "status") != "ok") {
      d.failed.push_back(&row);
      continue;
    }
    const std::string m = d.col(row, "method"), ds = d.col(row, "dataset");
    const int t = int(parse_number(d.col(row, "threads")));
    auto it = std::find_if(d.groups.begin(), d.groups.end(),
                           [&](const Group& g) { return g.method == m && g.dataset == ds && g.threads == t; });
    if (it == d.groups.end()) it = d.groups.insert(d.groups.end(), Group{m, ds, t, {}});
    it->rows.push_back(&row);
  }
  return d;
}

/// The title line and where the numbers come from: meta.json's revision, CPU, compiler, start, and the
/// nodes the cells ran on (one workstation, or a cluster's nodes: `rgbd-bench slurm`).
std::string header_section(const std::string& dir, const ReportData& d) {
  namespace fs = std::filesystem;
  std::string title = fs::path(dir).filename().string(), provenance;
  std::ifstream meta_in(fs::path(dir) / "meta.json");
  if (meta_in) {
    try {
      const auto meta = nlohmann::json::parse(meta_in);
      title = meta.value("experiment", title);
      provenance = "Revision `" + meta["git"].value("revision", std::string("?")) + "`" +
                   (meta["git"].value("dirty", false) ? " (uncommitted changes)" : "") + ", " +
                   meta["cpu"].value("model", std::string("?")) + ", " + meta.value("compiler", std::string("?")) +
                   ", started " + meta.value("started_utc", std::string("?")) + ". Full provenance: `meta.json`.\n";
    } catch (const std::exception&) {
      provenance = "meta.json could not be parsed.\n";
    }
  }
  std::map<std::string, size_t> nodes;
  for (const auto& row : d.runs.rows)
    if (!d.col(row, "node").empty()) ++nodes[d.col(row, "node")];
  if (!nodes.empty()) {
    provenance += "Cells ran on ";
    size_t i = 0;
    for (const auto& [node, n] : nodes)
      provenance += (i++ ? ", " : "") + std::string("`") + node + "` (" + std::to_string(n) + ")";
    provenance += "; each run's node is in runs.csv.\n";
  }
  return "# rgbd-bench report: " + title + "\n\n" + provenance + "\n";
}

std::string accuracy_section(const ReportData& d) {
  MarkdownTable t({"method", "dataset", "threads", "frames", "pairs ok / with GT", "ATE RMSE [cm]",
                   "RPE 1 frame: trans mean [cm]", "rot mean [deg]", "RPE 1 s: trans RMSE [cm]", "rot RMSE [deg]",
                   "matches / pair", "ms / frame", "ms / pair", "total [s]"},
                  "llrrrrrrrrrrrr");
  for (const auto& g : d.groups)
    t.row({g.method, d.ds_cell(g.dataset), std::to_string(g.threads), format_cell(d.med(g, "frames"), 0),
           format_cell(d.med(g, "pairs_gt_ok"), 0) + " / " + format_cell(d.med(g, "pairs_with_gt"), 0),
           format_cell(100 * d.med(g, "ate_rmse_m"), 2), format_cell(100 * d.med(g, "rpe_f_trans_mean_m"), 2),
           format_cell(d.med(g, "rpe_f_rot_mean_deg"), 3), format_cell(100 * d.med(g, "rpe_s_trans_rmse_m"), 2),
           format_cell(d.med(g, "rpe_s_rot_rmse_deg"), 3), format_cell(d.med(g, "matches_mean"), 0),
           format_cell(d.stage_sum(g, "ms_per_frame."), 1), format_cell(d.stage_sum(g, "ms_per_pair."), 1),
           format_cell(d.med(g, "total_s"), 2)});
  return "## Accuracy and time (median over repeats)\n\n" + t.str() + d.tune_note;
}

/// Per-stage breakdown (thread time per frame / pair); "" without stage columns.
std::string stage_section(const ReportData& d) {
  std::set<std::string> stages;
  for (const auto& h : d.runs.header)
    if (h.rfind("ms_per_frame.", 0) == 0 || h.rfind("ms_per_pair.", 0) == 0) stages.insert(h);
  if (stages.empty()) return "";
  std::vector<std::string> header = {"method", "dataset", "threads"};
  for (const auto& s : stages) header.push_back(s.substr(s.find("per_") + 4));
  MarkdownTable t(header, "ll" + std::string(header.size() - 2, 'r'));
  for (const auto& g : d.groups) {
    std::vector<std::string> cells = {g.method, d.ds_cell(g.dataset), std::to_string(g.threads)};
    for (const auto& s : stages) cells.push_back(format_cell(d.med(g, s), 2));
    t.row(cells);
  }
  return "\n## Stage times [ms per frame / per pair, thread time]\n\n" + t.str() + d.tune_note;
}

/// Methods with a global step (optimise(): paper 004's pose graph): the ATE of the chained odometry
/// before it beside the ATE after, and what the step found; "" when no method has one.
std::string global_step_section(const ReportData& d) {
  MarkdownTable t({"method", "dataset", "threads", "ATE before [cm]", "ATE after [cm]", "global step [ms]",
                   "what it did (medians)"},
                  "llrrrrl");
  for (const auto& g : d.groups) {
    const double before = d.med(g, "ate_chained_rmse_m");
    if (!std::isfinite(before)) continue;
    std::string did;
    for (const auto& h : d.runs.header)
      if (h.rfind("global.", 0) == 0 && std::isfinite(d.med(g, h)))
        did += (did.empty() ? "" : ", ") + h.substr(7) + " " + format_cell(d.med(g, h), 0);
    t.row({g.method, d.ds_cell(g.dataset), std::to_string(g.threads), format_cell(100 * before, 2),
           format_cell(100 * d.med(g, "ate_rmse_m"), 2), format_cell(1000 * d.med(g, "global_phase_s"), 0), did});
  }
  if (!t.rows()) return "";
  return "\n## Global step (ATE of the chained pairs before, of the method's final poses after)\n\n"
         "The global step (`optimise()`: a pose graph, or frame-to-map building) runs once per sequence on one "
         "thread, after the per-frame and per-pair steps that run in parallel; its time is in total [s] and "
         "below, not in ms / frame or ms / pair.\n\n" +
         t.str() + d.tune_note;
}

/// Speedup = serial wall time / parallel wall time of the same method and dataset, same process; ""
/// without a serial and a parallel group of one method and dataset.
std::string speedup_section(const ReportData& d) {
  MarkdownTable t({"method", "dataset", "threads", "serial [s]", "parallel [s]", "speedup", "efficiency",
                   "frame step speedup", "pair step speedup"},
                  "llrrrrrrr");
  for (const auto& g : d.groups) {
    if (g.threads == 1) continue;
    auto serial = std::find_if(d.groups.begin(), d.groups.end(), [&](const Group& s) {
      return s.method == g.method && s.dataset == g.dataset && s.threads == 1;
    });
    if (serial == d.groups.end()) continue;
    const double t1 = d.med(*serial, "total_s"), tn = d.med(g, "total_s");
    const PairedSpeedup s = d.paired(*serial, g, "total_s");
    const std::string interval = std::isfinite(s.interval.lo)
                                     ? " [" + format_cell(s.interval.lo, 2) + ", " + format_cell(s.interval.hi, 2) + "]"
                                     : "";
    t.row({g.method, g.dataset, std::to_string(g.threads), format_cell(t1, 2), format_cell(tn, 2),
           format_cell(s.value, 2) + interval, format_cell(100 * s.value / g.threads, 0) + "%",
           format_cell(d.paired(*serial, g, "frame_phase_s").value, 2),
           format_cell(d.paired(*serial, g, "pair_phase_s").value, 2)});
  }
  if (!t.rows()) return "";
  return "\n## Parallel speedup (serial / parallel wall time, same process)\n\nSpeedup: the median over the repeats of "
         "each repeat's own serial / parallel ratio (the CI gate's definition), with its 95% interval over the repeats "
         "where at least 3 are paired; serial and parallel [s]: medians of the repeats.\n\n" +
         t.str();
}

/// Failed runs, failed frames and pairs, and the notes of runs that finished.
std::string failures_section(const ReportData& d) {
  std::string md = "\n## Failures\n\n";
  size_t failures = 0;
  for (auto* r : d.failed) {
    md += "- run " + d.col(*r, "method") + " on " + d.col(*r, "dataset") + " (t" + d.col(*r, "threads") + " r" +
          d.col(*r, "repeat") + ") " + d.col(*r, "status") + ": " + d.col(*r, "note") + "\n";
    ++failures;
  }
  for (const auto& g : d.groups) {
    const double bad = d.med(g, "frames_failed");
    if (bad > 0)
      md += "- " + g.method + " on " + g.dataset + ": " + format_cell(bad, 0) + " frame(s) failed (see frames.csv)\n";
    const double pairs = d.med(g, "pairs"), ok = d.med(g, "pairs_method_ok");
    if (pairs > ok)
      md += "- " + g.method + " on " + g.dataset + ": " + format_cell(pairs - ok, 0) +
            " pair(s) failed in the method (see pairs.csv)\n";
    failures += (bad > 0) + (pairs > ok);
  }
  for (const auto& row : d.runs.rows)
    if (!d.col(row, "note").empty() && d.col(row, "status") == "ok")
      md += "- " + d.col(row, "method") + " on " + d.col(row, "dataset") + ": " + d.col(row, "note") + "\n", ++failures;
  if (!failures) md += "None.\n";
  return md;
}

const char* kDefinitions =
    "\n## Definitions\n\n"
    "- ATE: TUM `evaluate_ate.py` semantics: stamps associated greedily (|Δt| < 0.02 s), positions aligned "
    "with Horn's method (SE(3), no scale); RMSE of the residuals (the script's default output).\n"
    "- RPE: TUM `evaluate_rpe.py --fixed_delta` semantics, E = (P_i⁻¹P_j)(Q_i⁻¹Q_j)⁻¹, over 1 frame and "
    "over 1 s. The script's default output is the *mean* translational error (column \"RPE 1 frame: trans "
    "mean\" for delta 1 frame); RMSE and mean of both are in runs.csv.\n"
    "- pairs ok: pairs whose relative pose is within the experiment's thresholds of ground truth "
    "(judged against ground truth, never by the method's own flag).\n"
    "- ms / frame, ms / pair: sums of the per-stage thread times; speedup uses wall time.\n";

/// "\n" + text, or "" for an empty section.
std::string optional_section(const std::string& text) { return text.empty() ? text : "\n" + text; }

}  // namespace

std::string make_report(const std::string& dir, const std::vector<PublishedFigure>& published) {
  const ReportData d = read_report_data(dir);
  std::string md = header_section(dir, d) + accuracy_section(d);
  md += optional_section(comparison_summary(d.runs));
  md += optional_section(split_summary(d.runs));
  md += optional_section(published_comparison(published, d.runs));
  md += stage_section(d) + global_step_section(d) + speedup_section(d);
  md += plots_report_section(dir);
  md += mesh_report_section(dir);
  return md + failures_section(d) + kDefinitions;
}

void write_report(const std::string& dir, const std::vector<PublishedFigure>& published) {
  write_file_atomic((std::filesystem::path(dir) / "report.md").string(), make_report(dir, published));
  write_mesh_page(dir);
}

void write_run_report(const std::string& dir, const Experiment& experiment) { write_report(dir, experiment.published); }

void write_report(const std::string& dir) {
  const auto ex = folder_experiment(dir, "", /*quiet=*/true);
  write_report(dir, ex ? ex->published : std::vector<PublishedFigure>{});
}

}  // namespace rgbd
