#include "apps/analysis/time_offset.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/io/tum_lists.hpp"
#include "harness/metrics/ate.hpp"
#include "harness/metrics/stats.hpp"
#include "harness/metrics/uncertainty.hpp"
#include "harness/results/experiment.hpp"
#include "harness/results/result_maps.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

/// The ATE-minimising point of a curve (NaN ATEs skipped); the first one on ties.
const OffsetPoint* best_of(const std::vector<OffsetPoint>& curve) {
  const OffsetPoint* best = nullptr;
  for (const auto& p : curve)
    if (std::isfinite(p.ate_rmse) && (!best || p.ate_rmse < best->ate_rmse)) best = &p;
  return best;
}

void check_setting(const TimeOffsetSetting& s) {
  if (!(s.step > 0) || !(s.to >= s.from))
    throw InputError("time offset: need --step > 0 and --from <= --to (got from " + std::to_string(s.from) + ", to " +
                     std::to_string(s.to) + ", step " + std::to_string(s.step) + ")");
}

}  // namespace

bool ground_truth_has_own_clock(const Trajectory& gt, const Trajectory& est) {
  std::vector<double> g;
  for (const auto& p : gt) g.push_back(p.stamp);
  std::sort(g.begin(), g.end());
  size_t same = 0;
  for (const auto& p : est) {
    const auto it = std::lower_bound(g.begin(), g.end(), p.stamp - 1e-6);
    same += it != g.end() && *it <= p.stamp + 1e-6;
  }
  return 2 * same < est.size();
}

OffsetPoint evaluate_offset(const Trajectory& gt, const Trajectory& est, const SuccessThresholds& success,
                            double offset) {
  std::vector<double> est_stamps, gt_stamps;
  for (const auto& p : est) est_stamps.push_back(p.stamp);
  for (const auto& p : gt) gt_stamps.push_back(p.stamp);
  OffsetPoint pt;
  pt.offset = offset;
  try {
    pt.ate_rmse = compute_ate(gt, est, 0.02, offset).error.rmse;
  } catch (const InputError&) {  // fewer than 2 stamps associate at this offset: NaN
  }
  // Ground truth per estimate pose, associated as the ATE does (gt stamp ~ estimate stamp + offset). The
  // pairs are those the harness itself evaluates: both ends with ground truth at offset 0 too.
  std::vector<const Pose*> truth(est.size(), nullptr);
  std::vector<bool> at_zero(est.size(), false);
  for (auto [g, e] : associate(gt_stamps, est_stamps, offset, 0.02)) truth[e] = &gt[g].pose;
  for (auto [g, e] : associate(gt_stamps, est_stamps, 0.0, 0.02)) at_zero[e] = true;
  std::vector<double> rot, trans;
  for (size_t i = 0; i + 1 < est.size(); ++i) {
    if (!truth[i] || !truth[i + 1] || !at_zero[i] || !at_zero[i + 1]) continue;
    const PairError e = pair_error(est[i].pose.inverse() * est[i + 1].pose, truth[i]->inverse() * *truth[i + 1]);
    rot.push_back(e.rot_deg);
    trans.push_back(e.trans_cm);
    ++pt.pairs;
    pt.pairs_ok += pair_succeeded(e, success);
  }
  pt.rot_median_deg = median(rot);
  pt.trans_median_cm = median(trans);
  return pt;
}

std::vector<OffsetPoint> offset_curve(const Trajectory& gt, const Trajectory& est, const SuccessThresholds& success,
                                      const TimeOffsetSetting& s) {
  check_setting(s);
  std::vector<OffsetPoint> curve;
  const long steps = std::lround((s.to - s.from) / s.step);
  for (long k = 0; k <= steps; ++k) {
    double offset = s.from + double(k) * s.step;
    if (std::abs(offset) < 1e-12) offset = 0;
    curve.push_back(evaluate_offset(gt, est, success, offset));
  }
  return curve;
}

namespace {

/// One trajectory of the folder with its ground truth and its curve over the offsets.
struct OffsetRun {
  MapFile run;
  Trajectory groundtruth, estimate;
  std::vector<OffsetPoint> curve;
};

std::string offset_intro(const TimeOffsetSetting& s, const SuccessThresholds& success) {
  return "# Accuracy against the ground truth's clock offset\n\n"
         "A diagnostic, not a result: every other table of this folder evaluates at offset 0, as the TUM tools do "
         "by default. Here each trajectory is re-evaluated with the ground truth associated at stamp + offset, "
         "for offsets from " +
         format_cell(s.from * 1000, 0) + " to " + format_cell(s.to * 1000, 0) + " ms in steps of " +
         format_cell(s.step * 1000, 1) +
         " ms. ATE: TUM rules at that offset. Pairs: consecutive poses of the trajectory "
         "with ground truth at both ends, ok within " +
         format_cell(success.max_trans_cm, 1) + " cm and " + format_cell(success.max_rot_deg, 1) +
         " deg. The consensus offset of a dataset is the median over its runs of "
         "each run's ATE-minimising offset, so no run is judged at an offset chosen for it alone.\n";
}

/// One dataset's table (each run at 0, at its own best, at the consensus) and its curves' rows for
/// time_offset.csv.
std::string dataset_offset_table(const std::string& dataset, const std::vector<OffsetRun>& runs,
                                 const SuccessThresholds& success,
                                 std::vector<std::map<std::string, std::string>>& rows) {
  std::vector<double> bests;
  for (const auto& r : runs)
    if (const OffsetPoint* b = best_of(r.curve)) bests.push_back(b->offset);
  const double consensus = median(bests);
  std::string md = "\n## " + dataset + ": consensus offset " + format_cell(consensus * 1000, 1) + " ms (" +
                   std::to_string(bests.size()) + " runs)\n\n";
  MarkdownTable t({"method", "ATE at 0 [cm]", "own best offset [ms]", "ATE there [cm]", "ATE at consensus [cm]",
                   "pairs ok at 0", "pairs ok at consensus", "median rot err at 0 [deg]", "at consensus [deg]"},
                  "lrrrrrrrr");
  for (const auto& r : runs) {
    // At 0 and at the consensus exactly, whether or not the grid holds them (a median may fall between two).
    const OffsetPoint zero = evaluate_offset(r.groundtruth, r.estimate, success, 0.0);
    const OffsetPoint* best = best_of(r.curve);
    std::optional<OffsetPoint> cons;
    if (std::isfinite(consensus)) cons = evaluate_offset(r.groundtruth, r.estimate, success, consensus);
    auto ok = [](const OffsetPoint& p) { return std::to_string(p.pairs_ok) + " / " + std::to_string(p.pairs); };
    t.row({r.run.method, format_cell(zero.ate_rmse * 100, 2), best ? format_cell(best->offset * 1000, 1) : "–",
           best ? format_cell(best->ate_rmse * 100, 2) : "–", cons ? format_cell(cons->ate_rmse * 100, 2) : "–",
           ok(zero), cons ? ok(*cons) : "–", format_cell(zero.rot_median_deg, 3),
           cons ? format_cell(cons->rot_median_deg, 3) : "–"});
    for (const auto& p : r.curve)
      rows.push_back({{"method", r.run.method},
                      {"dataset", dataset},
                      {"consensus_offset_s", format_cell(consensus, 5)},
                      {"offset_s", format_cell(p.offset, 4)},
                      {"ate_rmse_m", format_cell(p.ate_rmse, 6)},
                      {"pairs", std::to_string(p.pairs)},
                      {"pairs_ok", std::to_string(p.pairs_ok)},
                      {"rot_median_deg", format_cell(p.rot_median_deg, 4)},
                      {"trans_median_cm", format_cell(p.trans_median_cm, 4)}});
  }
  return md + t.str();
}

/// The datasets without a clock of their own, and the runs that could not be measured.
std::string not_measured_sections(const std::set<std::string>& skipped, const std::vector<std::string>& failures) {
  std::string md;
  if (!skipped.empty()) {
    md +=
        "\n## Not measured: ground truth per frame\n\n"
        "No clock of its own to be offset against (a pose per frame, e.g. synthetic, Redwood, keyframes):";
    for (const auto& d : skipped) md += " " + d;
    md += ".\n";
  }
  if (!failures.empty()) {
    md += "\n## Not measured\n\n";
    for (const auto& line : failures) md += line + "\n";
  }
  return md;
}

}  // namespace

size_t time_offset_report(const std::string& results_dir, const std::string& data_root, const TimeOffsetSetting& s) {
  check_setting(s);  // before anything is read or written: a bad range must not replace a good table
  if (!fs::is_directory(results_dir)) throw InputError(results_dir + ": not a results folder");
  if (find_trajectories(results_dir).empty())
    throw InputError(results_dir + ": no trajectories (trajectories/*.txt); run an experiment first");
  const fs::path config = fs::path(results_dir) / "config.yaml";
  if (!fs::exists(config)) throw InputError(results_dir + ": no config.yaml (its success thresholds are needed)");
  const SuccessThresholds success =
      load_experiment(config.string(), data_root, (fs::path(results_dir) / "data").string()).success;

  std::map<std::string, std::vector<OffsetRun>> by_dataset;
  std::vector<std::string> failures;
  std::set<std::string> skipped;
  for_each_run_with_truth(
      results_dir, data_root,
      [&](const MapFile& run, const Sequence& seq, const Trajectory& estimate) {
        if (!ground_truth_has_own_clock(seq.groundtruth, estimate)) {
          skipped.insert(run.dataset);
          return;
        }
        by_dataset[run.dataset].push_back(
            {run, seq.groundtruth, estimate, offset_curve(seq.groundtruth, estimate, success, s)});
      },
      [&](const MapFile& run, const std::string& why) {
        std::cerr << "warning: " << run.trajectory << ": " << why << " (not measured)\n";
        failures.push_back("- " + run.method + " on " + run.dataset + ": not measured: " + why);
      });

  std::vector<std::map<std::string, std::string>> rows;
  std::string md = offset_intro(s, success);
  size_t measured = 0;
  for (const auto& [dataset, runs] : by_dataset) {
    md += dataset_offset_table(dataset, runs, success, rows);
    measured += runs.size();
  }
  md += not_measured_sections(skipped, failures);
  write_file_atomic((fs::path(results_dir) / "time_offset.csv").string(),
                    to_csv(table_from_rows(rows, {"method", "dataset", "consensus_offset_s", "offset_s", "ate_rmse_m",
                                                  "pairs", "pairs_ok", "rot_median_deg", "trans_median_cm"})));
  write_file_atomic((fs::path(results_dir) / "time_offset.md").string(), md);
  return measured;
}

}  // namespace rgbd
