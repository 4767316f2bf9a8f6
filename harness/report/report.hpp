#pragma once
#include <string>

namespace rgbd {

/// Builds report.md from a results folder's runs.csv (and meta.json if present): summary table
/// (medians over repeats), per-stage times, parallel speedup, failures, metric definitions.
std::string make_report(const std::string& results_dir);

/// make_report, written atomically to results_dir/report.md (and the meshes' page). It reads summary.json,
/// so write_results_summary (harness/results/results_summary.hpp) comes first where the tables changed.
void write_report(const std::string& results_dir);

}  // namespace rgbd
