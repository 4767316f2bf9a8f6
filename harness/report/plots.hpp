#pragma once
// Plots of a results folder: every number a plot shows that is not a column of the results tables is
// computed here and written under plots/ (the ATE's aligned positions and their RMSE, the pairs' ranking
// errors); summary.json gives the rest (speedups, stage medians). scripts/plot_results.py only draws PNG +
// SVG from those files, the last and optional step, and hands nothing back. Plotting never touches the
// numeric results: a failure is reported (plots/failed.txt, and in report.md) and the tables stay as they are.
#include <map>
#include <string>
#include <vector>

#include "harness/results/experiment.hpp"

namespace rgbd {

/// For the serial first repeat of each (method, dataset) with ground truth: plots/trajectory_errors.csv,
/// one row per associated frame (time since the first stamp, true position, the estimate's position after
/// the ATE's Horn alignment, harness/metrics/ate.hpp, and the translational error), and
/// plots/trajectory_ate.csv, the run's ATE RMSE (the plots' order and labels). Returns the runs written;
/// runs whose trajectory cannot be evaluated are skipped with a warning. `datasets`: the folder's, by name.
size_t write_trajectory_errors(const std::string& results_dir, const std::map<std::string, DatasetSpec>& datasets);

/// plots/pair_error_medians.csv from pairs.csv: per dataset and method, over the serial first repeat's pairs
/// with ground truth, the error the per-pair plots rank methods by: the middle pair's translation error
/// (the upper of the two middle ones for an even count), a pair the method failed counting as infinite.
/// Nothing without a pairs.csv.
void write_pair_error_medians(const std::string& results_dir);

struct PlotOutcome {
  bool ok = false;
  std::string message;             ///< the script's error output when it failed
  std::vector<std::string> files;  ///< plots/*.png written
};

/// The plots' data (write_trajectory_errors, write_pair_error_medians), then the plotting script (env
/// RGBD_BENCH_PLOT_SCRIPT, default the source tree's scripts/plot_results.py; interpreter env
/// RGBD_BENCH_PYTHON, default /usr/bin/python3). Never throws: every failure ends up in the outcome and in
/// plots/failed.txt.
PlotOutcome draw_plots(const std::string& results_dir, const std::map<std::string, DatasetSpec>& datasets);

/// The report's "Plots" section: the PNGs under plots/, or why there are none.
std::string plots_report_section(const std::string& results_dir);

}  // namespace rgbd
