#include "harness/metrics/uncertainty.hpp"

#include "harness/metrics/stats.hpp"

#include <boost/math/special_functions/gamma.hpp>

#include <algorithm>
#include <array>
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
  if (x.size() < std::max<size_t>(min_size, 1) || y.size() < std::max<size_t>(min_size, 1) || resamples < 2)
    return {NAN, NAN};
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
  return block_bootstrap(
      series, block, seed,
      [](const std::vector<double>& v) {
        double sq = 0;
        for (double x : v) sq += x * x;
        return std::sqrt(sq / double(v.size()));
      },
      resamples);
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

Interval newcombe_difference(size_t k1, size_t n1, size_t k2, size_t n2) {
  if (n1 == 0 || n2 == 0) return {NAN, NAN};
  const double p1 = double(k1) / double(n1), p2 = double(k2) / double(n2), d = p1 - p2;
  const Interval w1 = wilson_interval(k1, n1), w2 = wilson_interval(k2, n2);
  return {d - std::sqrt((p1 - w1.lo) * (p1 - w1.lo) + (w2.hi - p2) * (w2.hi - p2)),
          d + std::sqrt((w1.hi - p1) * (w1.hi - p1) + (p2 - w2.lo) * (p2 - w2.lo))};
}

Interval poisson_interval(size_t events, double exposure) {
  if (!(exposure > 0)) return {NAN, NAN};
  // chi2(p; 2k) / 2 is the p-quantile of a gamma of shape k and scale 1, i.e. gamma_p_inv(k, p).
  const double k = double(events);
  const double lo = events == 0 ? 0.0 : boost::math::gamma_p_inv(k, 0.025);
  return {lo / exposure, boost::math::gamma_p_inv(k + 1, 0.975) / exposure};
}

namespace {

/// MT19937 (Matsumoto and Nishimura, ACM TOMACS 8, 1998) as mt19937ar.c: seeded by init_by_array(key =
/// {seed}), drawn by genrand_int32 and genrand_res53. Written out rather than std::mt19937 because the
/// standard engine has no init_by_array seeding, and its state can be set only through a stream format
/// that differs between standard libraries.
class ReferenceMt19937 {
 public:
  explicit ReferenceMt19937(uint32_t seed) {
    mt_[0] = 19650218u;  // init_genrand(19650218)
    for (size_t i = 1; i < N; ++i) mt_[i] = 1812433253u * (mt_[i - 1] ^ (mt_[i - 1] >> 30)) + uint32_t(i);
    size_t i = 1;
    for (size_t k = N; k > 0; --k) {  // a one-word key: its index j stays 0
      mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1664525u)) + seed;
      if (++i >= N) mt_[0] = mt_[N - 1], i = 1;
    }
    for (size_t k = N - 1; k > 0; --k) {
      mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1566083941u)) - uint32_t(i);
      if (++i >= N) mt_[0] = mt_[N - 1], i = 1;
    }
    mt_[0] = 0x80000000u;
  }
  uint32_t next_u32() {
    if (next_ == N) twist();
    uint32_t y = mt_[next_++];
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c5680u;
    y ^= (y << 15) & 0xefc60000u;
    return y ^ (y >> 18);
  }
  /// A uniform double in [0, 1) with 53 random bits from two draws.
  double next_res53() {
    const double a = double(next_u32() >> 5), b = double(next_u32() >> 6);
    return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
  }

 private:
  static constexpr size_t N = 624, M = 397;
  void twist() {
    for (size_t k = 0; k < N; ++k) {
      const uint32_t y = (mt_[k] & 0x80000000u) | (mt_[(k + 1) % N] & 0x7fffffffu);
      mt_[k] = mt_[(k + M) % N] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
    }
    next_ = 0;
  }
  std::array<uint32_t, N> mt_{};
  size_t next_ = N;
};

}  // namespace

MeanInterval bootstrap_mean(const std::vector<double>& values, uint32_t seed, int resamples) {
  MeanInterval out;
  out.units = values.size();
  out.interval = {NAN, NAN};
  out.mean = exact_mean(values);
  if (values.size() < 2 || resamples < 2) return out;
  ReferenceMt19937 rng(seed);
  const double n = double(values.size());
  std::vector<double> means, resample(values.size());
  means.reserve(size_t(resamples));
  for (int b = 0; b < resamples; ++b) {
    for (double& v : resample) v = values[size_t(std::floor(rng.next_res53() * n))];
    means.push_back(exact_mean(resample));
  }
  std::sort(means.begin(), means.end());
  out.interval = {means[size_t(0.025 * resamples)], means[size_t(0.975 * resamples) - 1]};
  return out;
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
