#pragma once
// The main job's leaderboard: one line per method and dataset of a results folder, from
// runs.csv alone, by dataset (runs.csv's order) and within it by ATE (best first; runs without an ATE last): ATE RMSE
// (with its 95% interval where runs.csv has one), pairs within the success bounds, frames/s at each thread count, and
// the speedup of the largest thread count over one thread by the CI gate's definition (paired_speedup,
// harness/metrics/uncertainty.hpp: the median of each repeat's own ratio, its 95% interval over the repeats
// where at least 3 are paired; fixed seed).
#include <map>
#include <string>
#include <vector>

#include "harness/io/csv.hpp"
#include "harness/metrics/uncertainty.hpp"

namespace rgbd {

struct LeaderboardRow {
  std::string method, dataset, status;
  double ate_m = 0;                   ///< NaN without an ATE
  double ate_lo_m = 0, ate_hi_m = 0;  ///< NaN without an interval
  int pairs_gt_ok = 0, pairs_with_gt = 0;
  std::map<int, double> frames_per_s;     ///< by thread count, median over repeats
  double speedup = 0;                     ///< NaN with one thread count only
  double speedup_lo = 0, speedup_hi = 0;  ///< NaN with fewer than 3 paired repeats
  int speedup_threads = 0;
  /// Memory per method at the lowest thread count, medians over repeats (NaN where not recorded): the
  /// peak live heap of the harness's process above the cell's start, and a subprocess method's children's
  /// peak resident set.
  double heap_mib = 0, child_rss_mib = 0;
  double load_cached = NAN;  ///< share of image loads read from the frame cache (runs.csv load_cached_fraction)
};

/// Rows from runs.csv (InputError naming a missing column).
std::vector<LeaderboardRow> leaderboard(const CsvTable& runs);

/// The rows as cells: what the terminal prints and report.html shows (harness/report/html_report.hpp), so
/// the two cannot disagree. A qualifier (a speedup without an interval) is a marker in its cell and one
/// footnote line under the table, not text that widens the column.
struct LeaderboardTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> cells;  ///< one per row, as many as header
  /// Per cell, the number it shows (NaN for text columns and for "–"), for sorting by value.
  std::vector<std::vector<double>> values;
  std::vector<std::string> footnotes;
};
LeaderboardTable leaderboard_table(const std::vector<LeaderboardRow>& rows);

/// The table as text: every column as wide as its widest cell, two spaces between, then the footnotes.
std::string format_leaderboard(const std::vector<LeaderboardRow>& rows);

}  // namespace rgbd
