#pragma once
#include <string>
#include <vector>

#include "harness/results/experiment.hpp"

namespace rgbd {

/// Builds report.md from a results folder's runs.csv (and meta.json if present): summary table
/// (medians over repeats), per-stage times, parallel speedup, the experiment's published figures beside
/// ours, failures, metric definitions.
std::string make_report(const std::string& results_dir, const std::vector<PublishedFigure>& published);

/// make_report, written atomically to results_dir/report.md (and the meshes' page). It reads summary.json,
/// so write_results_summary (harness/results/results_summary.hpp) comes first where the tables changed.
void write_report(const std::string& results_dir, const std::vector<PublishedFigure>& published);
/// The same with the published figures of the folder's config.yaml.
void write_report(const std::string& results_dir);
/// The report of a run just written, whose experiment is in memory (ExperimentFlags::report).
void write_run_report(const std::string& results_dir, const Experiment& experiment);

}  // namespace rgbd
