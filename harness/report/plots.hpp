#pragma once
// Plots of a results folder: the numbers a plot needs that only C++ computes (the ATE's
// alignment, with the TUM tools' association) go to plots/trajectory_errors.csv; scripts/plot_results.py
// draws PNG + SVG from that file and the results CSVs. Plotting never touches the numeric results: a
// failure is reported (plots/failed.txt, and in report.md) and the run's tables stay as they are.
#include <string>
#include <vector>

namespace rgbd {

/// plots/trajectory_errors.csv: for the serial first repeat of each (method, dataset) with ground truth,
/// one row per associated frame: time since the first stamp, true position, the estimate's position after
/// the ATE's Horn alignment (harness/metrics/ate.hpp) and the translational error. Returns the runs written;
/// runs whose trajectory cannot be evaluated are skipped with a warning.
size_t write_trajectory_errors(const std::string& results_dir, const std::string& data_root);

struct PlotOutcome {
  bool ok = false;
  std::string message;             ///< the script's error output when it failed
  std::vector<std::string> files;  ///< plots/*.png written
};

/// write_trajectory_errors, then the plotting script (env RGBD_BENCH_PLOT_SCRIPT, default the source
/// tree's scripts/plot_results.py; interpreter env RGBD_BENCH_PYTHON, default /usr/bin/python3).
/// Never throws: every failure ends up in the outcome and in plots/failed.txt.
PlotOutcome draw_plots(const std::string& results_dir, const std::string& data_root);

/// The report's "Plots" section: the PNGs under plots/, or why there are none.
std::string plots_report_section(const std::string& results_dir);

}  // namespace rgbd
