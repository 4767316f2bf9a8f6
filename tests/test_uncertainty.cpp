// Intervals and tests of harness/metrics/uncertainty.hpp against known answers: the
// moving-block bootstrap covers a known RMS at about its nominal rate, Wilson's interval and the
// signed-rank test equal hand-computed (and scipy 1.10's) values, and a seed fixes an interval.
#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include "harness/metrics/stats.hpp"
#include "harness/metrics/uncertainty.hpp"
#include "harness/report/leaderboard.hpp"

namespace rgbd {
namespace {

/// AR(1) noise with unit stationary variance: e_t = phi e_{t-1} + sqrt(1 - phi^2) eta_t. Its RMS is 1.
std::vector<double> ar1(size_t n, double phi, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  std::vector<double> e(n);
  e[0] = g(rng);
  for (size_t t = 1; t < n; ++t) e[t] = phi * e[t - 1] + std::sqrt(1 - phi * phi) * g(rng);
  return e;
}

TEST(BlockBootstrap, CoversAKnownRmsAtAboutTheNominalRate) {
  // 1000 seeded trials of 600 correlated errors (phi = 0.5: a 1 s block of 30 frames spans the
  // correlation): the 95% interval holds the true RMS (1) in 92-98% of them.
  std::mt19937_64 rng(11);
  int covered = 0;
  const int trials = 1000;
  for (int k = 0; k < trials; ++k) {
    const auto e = ar1(600, 0.5, rng);
    const Interval i = block_bootstrap_rmse(e, 30, 1000 + k);  // 1000 resamples, as runs.csv uses
    covered += i.lo <= 1.0 && 1.0 <= i.hi;
  }
  const double rate = double(covered) / trials;
  std::cout << "block bootstrap coverage of the true RMS: " << rate << "\n";
  EXPECT_GE(rate, 0.92);
  EXPECT_LE(rate, 0.98);
}

TEST(BlockBootstrap, TheSameSeedGivesTheSameIntervalAndBlocksFollowTheStamps) {
  std::mt19937_64 rng(3);
  const auto e = ar1(200, 0.3, rng);
  const Interval a = block_bootstrap_rmse(e, 30, 7), b = block_bootstrap_rmse(e, 30, 7),
                 c = block_bootstrap_rmse(e, 30, 8);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_NE(a.lo, c.lo);
  EXPECT_LT(a.lo, a.hi);
  EXPECT_TRUE(std::isnan(block_bootstrap_rmse({1.0}, 1, 1).lo));
  // Seven values: too short for four blocks of two, so no interval rather than a point.
  EXPECT_TRUE(std::isnan(block_bootstrap_rmse(std::vector<double>(e.begin(), e.begin() + 7), 30, 1).lo));
  const Interval short_series = block_bootstrap_rmse(std::vector<double>(e.begin(), e.begin() + 12), 30, 1);
  EXPECT_LT(short_series.lo, short_series.hi) << "12 values: blocks of 3, a real interval";
  std::vector<double> stamps;
  for (int k = 0; k < 91; ++k) stamps.push_back(10 + k / 30.0);  // 3 s at 30 Hz
  EXPECT_EQ(block_for(stamps), 30u);
  EXPECT_EQ(block_for({0.0, 0.0}), 1u);
}

TEST(Wilson, MatchesTheHandComputedInterval) {
  // 8 of 10: centre (0.8 + 1.96^2 / 20) / (1 + 1.96^2 / 10) = 0.7167, half-width 0.2266.
  const Interval w = wilson_interval(8, 10);
  EXPECT_NEAR(w.lo, 0.4902, 1e-4);
  EXPECT_NEAR(w.hi, 0.9433, 1e-4);
  const Interval all = wilson_interval(10, 10), none = wilson_interval(0, 10);
  EXPECT_NEAR(all.hi, 1.0, 1e-12);
  EXPECT_NEAR(all.lo, 0.7225, 1e-4);  // never [1, 1] as the normal interval would say
  EXPECT_NEAR(none.lo, 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0).lo));
}

TEST(SignedRank, ExactCaseByHand) {
  // |d| ranks: 0.5 -> 1, 1 -> 2, 1.5 -> 3, 2 -> 4, 3 -> 5, 4 -> 6; W+ = 3 + 4 + 5 + 6 = 18, W- = 3.
  // Subsets of {1..6} with a rank sum <= 3: {}, {1}, {2}, {3}, {1,2}: p = 2 x 5 / 64 = 0.15625 (scipy).
  const SignedRank r = wilcoxon_signed_rank({1.5, -0.5, 2, 3, -1, 4, 0.0});
  EXPECT_EQ(r.n, 6u);  // the zero is dropped
  EXPECT_EQ(r.w_plus, 18);
  EXPECT_EQ(r.w_minus, 3);
  EXPECT_TRUE(r.exact);
  EXPECT_NEAR(r.p_two_sided, 0.15625, 1e-12);
}

TEST(SignedRank, NormalApproximationWithTiesAsScipy) {
  // 30 differences with tied magnitudes: scipy.stats.wilcoxon(d, method='approx', correction=False)
  // gives statistic 73.5 and p = 0.0010691663112040019.
  const std::vector<double> d = {0.5, -0.5, 1, 1,   1,  -2, 3,  3,  -3, 4,   5,  5,  5,  -6, 7,
                                 8,   8,    9, -10, 11, 12, 12, 13, 14, -15, 16, 17, 18, 19, 20};
  const SignedRank r = wilcoxon_signed_rank(d);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(std::min(r.w_plus, r.w_minus), 73.5);
  EXPECT_NEAR(r.p_two_sided, 0.0010691663112040019, 1e-12);
}

TEST(PairedSpeedup, TheMedianOfEachRepeatsOwnRatioWithItsIntervalAndNoneWithTooFew) {
  // Every serial repeat 2 s, every parallel one 1 s: every ratio is 2, so is every resampled median.
  const PairedSpeedup exact = paired_speedup({2.0, 2.0, 2.0}, {1.0, 1.0, 1.0}, 1);
  EXPECT_DOUBLE_EQ(exact.value, 2.0);
  EXPECT_DOUBLE_EQ(exact.interval.lo, 2.0);
  EXPECT_DOUBLE_EQ(exact.interval.hi, 2.0);
  // The CI figures that made the definition (check.cpp): serial 8.3, 9.5, 13.3 s against 4.4, 7.1, 6.7 s.
  // The repeats' own ratios 1.886, 1.338, 1.985: median 1.886; the ratio of the medians would be 1.42.
  const PairedSpeedup ci = paired_speedup({8.3, 9.5, 13.3}, {4.4, 7.1, 6.7}, 1);
  EXPECT_NEAR(ci.value, 8.3 / 4.4, 1e-12);
  EXPECT_EQ(ci.repeats, 3u);
  EXPECT_GE(ci.interval.lo, 9.5 / 7.1 - 1e-12);  // never beyond the extreme ratios of the repeats
  EXPECT_LE(ci.interval.hi, 13.3 / 6.7 + 1e-12);
  const PairedSpeedup two = paired_speedup({2.0, 2.0}, {1.0, 1.0}, 1);
  EXPECT_DOUBLE_EQ(two.value, 2.0);
  EXPECT_TRUE(std::isnan(two.interval.lo));
  EXPECT_TRUE(std::isnan(paired_speedup({}, {}, 1).value));
}

// The statistics the claim measurements take (paper/claims): each against the value CPython 3.11 and
// scipy 1.10 gave for the same input (math.fsum, statistics.fmean, random.Random(seed).choices,
// scipy.stats.chi2.ppf), the formulas that computed them before they moved to C++.
TEST(ExactSum, IsTheCorrectlyRoundedSumInAnyOrder) {
  EXPECT_EQ(exact_sum(std::vector<double>(10, 0.1)), 1.0);  // a running sum gives 0.9999999999999999
  EXPECT_EQ(exact_sum({1e16, 1.0, -1e16, 1e-3}), 1.001);    // a running sum loses the 1 to 1e16's spacing
  EXPECT_EQ(exact_sum({1e-3, -1e16, 1.0, 1e16}), 1.001);
  EXPECT_EQ(exact_sum({}), 0.0);
  EXPECT_EQ(exact_mean({0.1, 0.2, 0.3}), 0.19999999999999998);
  EXPECT_TRUE(std::isnan(exact_mean({})));
}

TEST(BootstrapMean, ReproducesTheReferenceGeneratorsResamples) {
  const MeanInterval m = bootstrap_mean({0.0123, -0.004, 0.031, 0.0077, 0.019}, 1);
  EXPECT_EQ(m.units, 5u);
  EXPECT_EQ(m.mean, 0.0132);
  EXPECT_EQ(m.interval.lo, 0.00302);  // random.Random(1), 10000 resamples: the 250th and 9750th means
  EXPECT_EQ(m.interval.hi, 0.023799999999999998);
  const MeanInterval two = bootstrap_mean({1.5, 2.25}, 3);
  EXPECT_EQ(two.mean, 1.875);
  EXPECT_EQ(two.interval.lo, 1.5);
  EXPECT_EQ(two.interval.hi, 2.25);
  EXPECT_TRUE(std::isnan(bootstrap_mean({4.0}, 1).interval.lo));  // one unit: no spread between units
  EXPECT_EQ(bootstrap_mean({4.0}, 1).mean, 4.0);
  EXPECT_TRUE(std::isnan(bootstrap_mean({}, 1).mean));
}

TEST(PoissonInterval, IsGarwoodsExactInterval) {
  const Interval none = poisson_interval(0, 2.5), three = poisson_interval(3, 2.0), forty = poisson_interval(40, 10.0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 1.475551781645574, 1e-12);  // -ln(0.025) / 2.5
  EXPECT_NEAR(three.lo, 0.3093360614478007, 1e-12);
  EXPECT_NEAR(three.hi, 4.383636534871162, 1e-12);
  EXPECT_NEAR(forty.lo, 2.8576586441788967, 1e-12);
  EXPECT_NEAR(forty.hi, 5.446864696398406, 1e-12);
  EXPECT_TRUE(std::isnan(poisson_interval(2, 0).lo));
}

TEST(NewcombeDifference, IsBuiltFromTheTwoWilsonIntervals) {
  const Interval d = newcombe_difference(30, 50, 12, 40);  // 0.6 - 0.3
  EXPECT_NEAR(d.lo, 0.09286764051649124, 1e-15);
  EXPECT_NEAR(d.hi, 0.47197712678484616, 1e-15);
  EXPECT_TRUE(std::isnan(newcombe_difference(1, 0, 1, 2).hi));
}

}  // namespace
// The ratio of medians that `realism` gives each depth bin's noise: two constant samples give exactly their
// ratio; 600 values against 600 an interval around the true ratio (2) a few percent wide, 6 against 6 a
// much wider one (7 patches cannot pin a bin down); the same seed, the same interval; an empty side, none.
TEST(MedianRatioInterval, NarrowsWithTheValuesItRestsOn) {
  const Interval exact = median_ratio_interval(std::vector<double>(9, 3.0), std::vector<double>(4, 1.5), 1);
  EXPECT_DOUBLE_EQ(exact.lo, 2.0);
  EXPECT_DOUBLE_EQ(exact.hi, 2.0);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> spread(1.0, 0.2);
  auto sample = [&](int n, double mean) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(mean * spread(rng));
    return v;
  };
  const auto many_x = sample(600, 2.0), many_y = sample(600, 1.0), few_x = sample(6, 2.0), few_y = sample(6, 1.0);
  const Interval many = median_ratio_interval(many_x, many_y, 1), few = median_ratio_interval(few_x, few_y, 1);
  EXPECT_LT(many.lo, 2.0);
  EXPECT_GT(many.hi, 2.0);
  EXPECT_LT(many.hi - many.lo, 0.15);
  EXPECT_GT(few.hi - few.lo, 3 * (many.hi - many.lo));
  const Interval again = median_ratio_interval(few_x, few_y, 1);
  EXPECT_EQ(again.lo, few.lo);
  EXPECT_EQ(again.hi, few.hi);
  EXPECT_TRUE(std::isnan(median_ratio_interval({}, many_y, 1).lo));
}

}  // namespace rgbd
