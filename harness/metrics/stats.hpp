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

/// The q-quantile (0 <= q <= 1) with numpy.quantile's default (linear interpolation between order
/// statistics at position q (n - 1)); NaN for an empty input.
double quantile(std::vector<double> values, double q);

}  // namespace rgbd
