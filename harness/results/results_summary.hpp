#pragma once
// summary.json: the one machine-written summary of a results folder, which the report, the leaderboard,
// the gate and the scripts read instead of recomputing statistics. Per (method, dataset, threads): the
// split, the repeats, every deterministic accuracy column with its 95% interval (the same in every repeat:
// a repeat where it differs is flagged), and the measurements (times, memory) as the median over the
// repeats with their range; per (method, dataset) and thread count above 1: the speedup by the one
// definition (paired_speedup, harness/metrics/uncertainty.hpp) with its interval over the repeats.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "harness/io/csv.hpp"

namespace rgbd {

nlohmann::json results_summary(const CsvTable& runs, uint64_t seed = 1);

/// Reads DIR/runs.csv and writes DIR/summary.json atomically; nothing without a runs.csv.
void write_results_summary(const std::string& dir);

}  // namespace rgbd
