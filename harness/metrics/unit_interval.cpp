#include "harness/metrics/unit_interval.hpp"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "harness/metrics/stats.hpp"

namespace rgbd {

double order_statistic_coverage(size_t n, size_t k) {
  if (k == 0 || 2 * k > n + 1) return 0;
  const boost::math::binomial_distribution<double> half(double(n), 0.5);
  return 1 - 2 * boost::math::cdf(half, double(k - 1));
}

UnitInterval median_interval(std::vector<double> unit_values, double level) {
  UnitInterval out;
  out.units = unit_values.size();
  out.median = median(unit_values);
  out.interval = {NAN, NAN};
  if (unit_values.size() < kMinClaimUnits) return out;
  std::sort(unit_values.begin(), unit_values.end());
  const size_t n = unit_values.size();
  size_t k = 1;
  while (order_statistic_coverage(n, k + 1) >= level) ++k;
  out.rank = k;
  out.coverage = order_statistic_coverage(n, k);
  out.interval = {unit_values[k - 1], unit_values[n - k]};
  return out;
}

Interval t_interval_mean(const std::vector<double>& unit_values, double level) {
  const size_t n = unit_values.size();
  if (n < 2) return {NAN, NAN};
  const double mean = exact_mean(unit_values);
  std::vector<double> squares;
  for (double v : unit_values) squares.push_back((v - mean) * (v - mean));
  const double sd = std::sqrt(exact_sum(squares) / double(n - 1));
  const boost::math::students_t_distribution<double> t(double(n - 1));
  const double half = boost::math::quantile(t, 0.5 + 0.5 * level) * sd / std::sqrt(double(n));
  return {mean - half, mean + half};
}

double sign_test_min_p(size_t n) { return std::min(1.0, 2.0 / std::pow(2.0, double(n))); }

}  // namespace rgbd
