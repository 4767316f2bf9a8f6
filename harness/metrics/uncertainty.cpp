#include "harness/metrics/uncertainty.hpp"

#include "harness/metrics/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace rgbd {

double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }

Interval block_bootstrap(const std::vector<double>& series, size_t block, uint64_t seed,
                         const std::function<double(const std::vector<double>&)>& statistic, int resamples,
                         double level) {
  const size_t n = series.size();
  // At least 4 blocks must fit, or every resample is nearly the series itself and the interval collapses
  // to a point: shorter series have no interval, longer ones shorten the block to n / 4.
  if (n < 8 || resamples < 2) return {NAN, NAN};
  block = std::clamp<size_t>(block, 1, n / 4);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> start(0, n - block);
  std::vector<double> stats, resample(n);
  stats.reserve(size_t(resamples));
  for (int b = 0; b < resamples; ++b) {
    for (size_t filled = 0; filled < n;) {
      const size_t s = start(rng);
      for (size_t k = 0; k < block && filled < n; ++k) resample[filled++] = series[s + k];
    }
    stats.push_back(statistic(resample));
  }
  const double alpha = 0.5 * (1 - level);
  return {quantile(stats, alpha), quantile(std::move(stats), 1 - alpha)};
}

Interval median_ratio_interval(const std::vector<double>& x, const std::vector<double>& y, uint64_t seed,
                               size_t min_size, int resamples) {
  if (x.size() < std::max<size_t>(min_size, 1) || y.size() < std::max<size_t>(min_size, 1) || resamples < 2) return {NAN, NAN};
  std::mt19937_64 rng(seed);
  auto resampled_median = [&](const std::vector<double>& v) {
    std::uniform_int_distribution<size_t> pick(0, v.size() - 1);
    std::vector<double> r(v.size());
    for (auto& value : r) value = v[pick(rng)];
    return median(r);
  };
  std::vector<double> ratios;
  ratios.reserve(size_t(resamples));
  for (int b = 0; b < resamples; ++b) ratios.push_back(resampled_median(x) / resampled_median(y));
  return {quantile(ratios, 0.025), quantile(ratios, 0.975)};
}

PairedSpeedup paired_speedup(const std::vector<double>& serial_s, const std::vector<double>& parallel_s, uint64_t seed,
                             int resamples) {
  PairedSpeedup out;
  out.interval = {NAN, NAN};
  std::vector<double> ratios;
  for (size_t i = 0; i < std::min(serial_s.size(), parallel_s.size()); ++i)
    if (std::isfinite(serial_s[i]) && std::isfinite(parallel_s[i]) && parallel_s[i] > 0)
      ratios.push_back(serial_s[i] / parallel_s[i]);
  out.repeats = ratios.size();
  if (ratios.empty()) {
    out.value = NAN;
    return out;
  }
  out.value = median(ratios);
  if (ratios.size() < 3 || resamples < 2) return out;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, ratios.size() - 1);
  std::vector<double> medians, r(ratios.size());
  medians.reserve(size_t(resamples));
  for (int b = 0; b < resamples; ++b) {
    for (auto& v : r) v = ratios[pick(rng)];
    medians.push_back(median(r));
  }
  out.interval = {quantile(medians, 0.025), quantile(medians, 0.975)};
  return out;
}

Interval block_bootstrap_rmse(const std::vector<double>& series, size_t block, uint64_t seed, int resamples) {
  return block_bootstrap(series, block, seed, [](const std::vector<double>& v) {
    double sq = 0;
    for (double x : v) sq += x * x;
    return std::sqrt(sq / double(v.size()));
  }, resamples);
}

size_t block_for(const std::vector<double>& stamps, double seconds) {
  if (stamps.size() < 2) return 1;
  const double span = stamps.back() - stamps.front();
  if (!(span > 0)) return 1;
  const double rate = double(stamps.size() - 1) / span;
  return std::max<size_t>(1, size_t(std::lround(rate * seconds)));
}

Interval wilson_interval(size_t k, size_t n, double z) {
  if (n == 0) return {NAN, NAN};
  const double p = double(k) / double(n), z2 = z * z, nn = double(n);
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

SignedRank wilcoxon_signed_rank(const std::vector<double>& differences) {
  SignedRank r;
  std::vector<double> d;
  for (double x : differences)
    if (std::isfinite(x) && x != 0) d.push_back(x);
  r.n = d.size();
  if (r.n == 0) return r;
  std::vector<size_t> order(r.n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  std::vector<double> rank(r.n);
  bool ties = false;
  double tie_term = 0;  // sum (t^3 - t) over tie groups
  for (size_t i = 0; i < r.n;) {
    size_t j = i;
    while (j + 1 < r.n && std::abs(d[order[j + 1]]) == std::abs(d[order[i]])) ++j;
    const double mid = 0.5 * double(i + j) + 1;  // mid-rank of the group, ranks from 1
    for (size_t k = i; k <= j; ++k) rank[order[k]] = mid;
    const double t = double(j - i + 1);
    if (t > 1) ties = true, tie_term += t * t * t - t;
    i = j + 1;
  }
  for (size_t i = 0; i < r.n; ++i) (d[i] > 0 ? r.w_plus : r.w_minus) += rank[i];
  const double n = double(r.n);
  if (r.n <= 25 && !ties) {
    // Exact: the number of subsets of {1..n} with each rank sum, by dynamic programming.
    const int max_sum = int(r.n * (r.n + 1) / 2);
    std::vector<double> count(size_t(max_sum) + 1, 0.0);
    count[0] = 1;
    for (int k = 1; k <= int(r.n); ++k)
      for (int s = max_sum; s >= k; --s) count[size_t(s)] += count[size_t(s - k)];
    const int w = int(std::lround(std::min(r.w_plus, r.w_minus)));
    double tail = 0;
    for (int s = 0; s <= w; ++s) tail += count[size_t(s)];
    r.p_two_sided = std::min(1.0, 2 * tail / std::pow(2.0, n));
    r.exact = true;
  } else {
    const double mean = n * (n + 1) / 4, var = n * (n + 1) * (2 * n + 1) / 24 - tie_term / 48;
    const double z = (r.w_plus - mean) / std::sqrt(var);
    r.p_two_sided = std::erfc(std::abs(z) / std::sqrt(2.0));
  }
  return r;
}

}  // namespace rgbd
