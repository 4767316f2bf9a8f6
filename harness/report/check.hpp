#pragma once
// The CI regression gate: compares a results folder's runs.csv against recorded expectations
// (results/baseline/*.yaml) and says which method, dataset and metric regressed, by how much.
#include <string>

namespace rgbd {

struct CheckOutcome {
  std::string table;  ///< Markdown: method | dataset | metric | expected | measured | delta | allowed | verdict
  size_t failures = 0;
};

/// Accuracy from the serial (threads = 1) run; every thread count must give the same accuracy
/// (determinism); speedup = serial / 2-thread wall time of the same run, checked where the cell has
/// min_speedup (skipped, with the reason printed, on a one-core machine). A run in the results without
/// expectations fails too ("no expectation recorded"), so a new method cannot slip in unchecked. Where the
/// file names a time reference, each cell's time per frame and per pair as a ratio to that method's in the same
/// run may grow by at most the file's time tolerance.
CheckOutcome check_results(const std::string& results_dir, const std::string& expectations_path);

/// Rewrites the expectations from the results, keeping the file's tolerances (or defaults).
void update_expectations(const std::string& results_dir, const std::string& expectations_path);

}  // namespace rgbd
