#pragma once
// The interval a registered claim is decided on (docs/claims.md, rules U and I). A claim's measurement is
// one value per independent unit (a synthetic seed, or a recording); its target is the median of that
// unit-level value over the population of units the seeds or recordings are drawn from. The declared
// interval is the distribution-free one for a median: the order statistics [x(k), x(n + 1 - k)] of the n
// unit values, which cover the population median with probability at least
// 1 - 2 P(Binomial(n, 1/2) <= k - 1) for any distribution of the units, skewed, heavy-tailed or with ties
// (Thompson, "On confidence ranges for the median and other expectation distributions for populations of
// unknown distribution form", Ann. Math. Statist. 7, 1936; the interval form of the exact sign test).
// k is the largest that keeps that bound at 95% or above; from 6 units on it is at least 95%, at 5 units
// the widest interval, [min, max], reaches 93.75%, and below 5 units no interval reaches 93%, so rule U asks
// for 5. tests/test_claim_coverage.cpp shows the coverage by simulation at the unit counts the registry uses.
#include <cstddef>
#include <vector>

#include "harness/metrics/uncertainty.hpp"

namespace rgbd {

/// Rule U: the fewest units a claim is decided on (the first count whose [min, max] covers >= 93%).
inline constexpr size_t kMinClaimUnits = 5;

/// The declared interval of the median of unit values.
struct UnitInterval {
  double median = 0;  ///< NaN without a value
  Interval interval;  ///< NaN bounds below kMinClaimUnits units
  size_t units = 0;
  size_t rank = 0;      ///< k: the interval is the k-th smallest and k-th largest value (0: none)
  double coverage = 0;  ///< its guaranteed coverage, 1 - 2 P(Bin(n, 1/2) <= k - 1)
};

/// The guaranteed coverage of [x(k), x(n + 1 - k)] for the median of n values.
double order_statistic_coverage(size_t n, size_t k);

/// The declared interval (level 0.95: the largest k whose coverage is at least `level`, or k = 1).
UnitInterval median_interval(std::vector<double> unit_values, double level = 0.95);

/// The interval every registered claim is decided on (rule I): the one the engine calls and the coverage
/// simulation checks, so that a change here is a change the simulation sees.
inline UnitInterval claim_interval(const std::vector<double>& unit_values) { return median_interval(unit_values); }

/// For comparison only (the coverage table): the Student t interval of the mean, mean +- t(0.975; n - 1)
/// s / sqrt(n), which undercovers skewed units at these counts.
Interval t_interval_mean(const std::vector<double>& unit_values, double level = 0.95);

/// The smallest two-sided p-value an exact sign test reaches with n units: 2 / 2^n.
double sign_test_min_p(size_t n);

}  // namespace rgbd
