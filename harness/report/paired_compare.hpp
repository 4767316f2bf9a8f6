#pragma once
// `rgbd-bench compare RESULTS A B`: two methods of one results folder on the same frame pairs.
// Per dataset and error (translation [cm], rotation [deg]) of the pairs both methods estimated: the median
// of each, the median of the paired differences A - B with its 95% moving-block bootstrap interval
// (blocks of ~1 s of pairs, seeded from the experiment seed), and the Wilcoxon signed-rank test. A pair
// only one method failed is counted, not compared. The verdict sentence is computed from the interval.
#include <string>
#include <vector>

#include "harness/metrics/uncertainty.hpp"

namespace rgbd {

struct PairedComparison {
  std::string dataset, error;  ///< error: "translation" or "rotation"
  std::string unit;
  size_t pairs = 0;  ///< compared: both methods estimated it and it has ground truth
  size_t only_a_failed = 0, only_b_failed = 0, both_failed = 0;
  double median_a = 0, median_b = 0, median_difference = 0;
  Interval difference_ci;
  SignedRank test;
  std::string verdict;  ///< "A is lower", "B is lower" or "no difference shown", with the numbers
};

/// The comparisons of methods `a` and `b` (labels) in RESULTS/pairs.csv, serial first repeat; only
/// `dataset` if not empty. InputError when either method (or the dataset) has no pairs there.
std::vector<PairedComparison> compare_methods(const std::string& results_dir, const std::string& a,
                                              const std::string& b, const std::string& dataset, uint64_t seed);

/// The verdict of one comparison from its interval (exposed for the tests).
std::string paired_verdict(const std::string& a, const std::string& b, const PairedComparison& c);

/// Markdown of the comparisons (the file compare_A_vs_B.md).
std::string paired_markdown(const std::string& a, const std::string& b, const std::vector<PairedComparison>& cs);

}  // namespace rgbd
