#pragma once
// The main job's leaderboard (issue 26): one line per method and dataset of a results folder, from
// runs.csv alone, sorted by ATE (best first; runs without an ATE last): ATE RMSE (with its 95% interval
// where runs.csv has one), pairs within the success bounds, frames/s at each thread count, and the
// speedup of the largest thread count over one thread (median total_s over repeats).
#include <map>
#include <string>
#include <vector>

#include "harness/io/csv.hpp"

namespace rgbd {

struct LeaderboardRow {
  std::string method, dataset, status;
  double ate_m = 0;                   ///< NaN without an ATE
  double ate_lo_m = 0, ate_hi_m = 0;  ///< NaN without an interval
  int pairs_gt_ok = 0, pairs_with_gt = 0;
  std::map<int, double> frames_per_s;  ///< by thread count, median over repeats
  double speedup = 0;                  ///< NaN with one thread count only
  int speedup_threads = 0;
};

/// Rows from runs.csv (InputError naming a missing column).
std::vector<LeaderboardRow> leaderboard(const CsvTable& runs);

/// The rows as aligned text, one line per row, with a header line.
std::string format_leaderboard(const std::vector<LeaderboardRow>& rows);

}  // namespace rgbd
