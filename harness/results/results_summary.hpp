#pragma once
// summary.json: the one machine-written summary of a results folder, which the report, the leaderboard,
// the gate and the scripts read instead of computing statistics of their own. The harness computes every
// number a script prints or draws; the scripts lay them out.
//
//   cells     per (method, dataset, threads): the split, the repeats, every deterministic accuracy column
//             with its 95% interval (the same in every repeat: a repeat where it differs is flagged), the
//             measurements (times, memory, phases) as the median over the repeats with their range, and
//             each stage's median ms per frame or pair
//   speedups  per (method, dataset) and thread count above 1: the speedup by the one definition
//             (paired_speedup, harness/metrics/uncertainty.hpp) with its interval over the repeats
//   datasets  per dataset: its split (runs.csv: tune, test, mixed or unlisted) and its name as tables print
//             it, with its split's mark (`split_marks`: † tune, ‡ mixed), whose footnotes are `split_notes`
//   sweeps    per swept (method key, parameter) of a tuning experiment: each value's ATE per column, its
//             score (the median over the columns of its ATE relative to the best value's) and its pairs
//   pairs     per method: the median over pairs.csv's rows of each count.* column
//   pairwise  a pairwise folder's per-method figures over every drawn pair (pairwise.csv)
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "harness/io/csv.hpp"

namespace rgbd {

/// The summary of a folder's runs.csv (cells, speedups, datasets, sweeps).
nlohmann::json results_summary(const CsvTable& runs, uint64_t seed = 1);

/// Reads DIR's tables (runs.csv, pairs.csv, pairwise.csv) and writes DIR/summary.json atomically; nothing
/// without either table.
void write_results_summary(const std::string& dir);

}  // namespace rgbd
