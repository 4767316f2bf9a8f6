#pragma once
// The ranking half of the realism report: from a results folder that ran the same methods on a
// synthetic and a real dataset (and, for scale, on a second real one), Spearman's rank correlation of their
// success-rate rankings and of their ATE rankings, with Fisher-z intervals.
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace rgbd {

/// Spearman's rho: Pearson's correlation of the average ranks (ties share their mean rank, as in
/// scipy.stats.spearmanr). NaN for fewer than 3 values or a constant input.
double spearman_rho(const std::vector<double>& a, const std::vector<double>& b);

/// Approximate 95% interval of a Spearman rho over n items: Fisher's z with variance 1.06 / (n - 3)
/// (Fieller, Hartley & Pearson 1957). NaN bounds for n < 5.
std::array<double, 2> spearman_interval(double rho, size_t n);

/// Levels beside ranks: a ranking can agree while one side is uniformly easier, or disagree while the
/// levels agree. Over methods i (a = synthetic, b = real): the mean of success_a - success_b, the median of
/// ate_a / ate_b (over methods with both ATEs finite), each with a 95% paired percentile bootstrap over the
/// methods (2000 resamples, seed 1; NaN bounds below 8 methods, as every block_bootstrap), and how many
/// methods succeed on every pair on each side.
struct LevelAgreement {
  size_t methods = 0;
  double mean_success_difference = NAN;
  std::array<double, 2> success_difference_interval{NAN, NAN};
  double median_ate_ratio = NAN;
  std::array<double, 2> ate_ratio_interval{NAN, NAN};
  size_t perfect_a = 0, perfect_b = 0;  ///< methods with success rate 1
};
LevelAgreement compare_levels(const std::vector<double>& success_a, const std::vector<double>& success_b,
                              const std::vector<double>& ate_a, const std::vector<double>& ate_b);

struct RankingSetting {
  std::string runs_dir;  ///< a results folder with runs on both datasets ("" = no ranking)
  /// Their dataset names in runs.csv; each may be a comma-separated list, and a name ending in '*' stands
  /// for every dataset starting with the rest (e.g. the five stride-5 offsets of one sequence). A method's
  /// success rates and ATEs are then averaged over them; one that did not run on all of them is not ranked.
  std::string synthetic_name, real_name;
  /// Optional: a second real dataset in runs.csv (other frames of the same sensor and room). The rank
  /// correlation between the two real rankings is what a perfect synthetic sensor could expect to reach
  /// with that many pairs, so the report gives it beside the synthetic one ("" = none).
  std::string reference_name;
};

struct RankingSection {
  std::string markdown;  ///< "## Ranking of methods": the table, the rhos, the reference's rho
  /// The targets table's rows it measures (rho >= 0.8, sift_fpfh_icp >= 70%): target, measured, met.
  std::vector<std::vector<std::string>> target_rows;
};

/// Reads runs_dir/runs.csv (repeat 0). InputError on missing columns, a named dataset without runs, or fewer
/// than 3 methods run on both sides of a correlation.
RankingSection rank_methods(const RankingSetting& s);

}  // namespace rgbd
