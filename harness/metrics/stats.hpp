#pragma once
// Summary statistics with numpy's conventions (population std, median = mean of the middle two).
#include <cstddef>
#include <vector>

namespace rgbd {

struct ErrorStats {
  size_t count = 0;
  double rmse = 0, mean = 0, median = 0, std = 0, min = 0, max = 0;
};

ErrorStats summarize(std::vector<double> values);

/// The sum of `values` correctly rounded: Shewchuk's exact partial sums ("Adaptive precision
/// floating-point arithmetic and fast robust geometric predicates", Discrete Comput. Geom. 18, 1997),
/// rounded once at the end, as Python's math.fsum. The same values in any order give the same sum.
double exact_sum(const std::vector<double>& values);

/// exact_sum / n (Python's statistics.fmean); NaN for an empty input.
double exact_mean(const std::vector<double>& values);

/// The q-quantile (0 <= q <= 1) with numpy.quantile's default (linear interpolation between order
/// statistics at position q (n - 1)); NaN for an empty input.
double quantile(std::vector<double> values, double q);

/// The exponent b of a power law y = a x^b through the points: the least-squares slope of log y on log x (how a
/// cost grows with the sequence length). NaN with fewer than two distinct x or any x or y that is not positive.
double growth_exponent(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace rgbd
