#pragma once
// Uncertainty of the benchmark's numbers.
//   Moving-block bootstrap (Kuensch, "The jackknife and the bootstrap for general stationary
//   observations", Ann. Statist. 17, 1989): a trajectory's per-frame errors are serially correlated
//   (drift), so resampling single frames would understate the spread. Blocks of `block` consecutive
//   values (about 1 s of frames) are drawn with replacement from every start position and concatenated to
//   the series' length; the 2.5% and 97.5% percentiles of the statistic over the resamples are the 95%
//   interval. The block is shortened to n / 4 so that at least four blocks fit; a series of fewer than 8
//   values has no interval (NaN: a handful of frames cannot say how far the error could move). For the
//   ATE the resampled values are the residuals of the one alignment of the whole
//   trajectory (the alignment is not redone per resample: its own variability is left out).
//   Wilson score interval (Wilson, JASA 22, 1927) for a success rate k / n.
//   Wilcoxon signed-rank test (Wilcoxon, Biometrics Bulletin 1, 1945) for paired differences: zeros
//   dropped, mid-ranks for ties; the exact null distribution for n <= 25 without ties, otherwise the
//   normal approximation with the tie correction. Two-sided p.
// Every resampling takes its seed from the caller (the experiment seed): the same seed, the same interval.
#include <cstdint>
#include <functional>
#include <vector>

namespace rgbd {

struct Interval {
  double lo = 0, hi = 0;  ///< NaN when it could not be computed (too few values)
};

/// 95% (or `level`) moving-block bootstrap interval of statistic(series).
Interval block_bootstrap(const std::vector<double>& series, size_t block, uint64_t seed,
                         const std::function<double(const std::vector<double>&)>& statistic, int resamples = 1000,
                         double level = 0.95);

/// The same for the root mean square.
Interval block_bootstrap_rmse(const std::vector<double>& series, size_t block, uint64_t seed, int resamples = 1000);

/// 95% percentile-bootstrap interval of median(x) / median(y), x and y resampled independently (`resamples`
/// times, seeded): a speedup over repeats, a noise ratio over depth patches. NaN bounds when either has fewer
/// than `min_size` values.
Interval median_ratio_interval(const std::vector<double>& x, const std::vector<double>& y, uint64_t seed,
                               size_t min_size = 1, int resamples = 2000);

/// The speedup of a parallel run over a serial one, by the one definition every table and the CI gate use:
/// the median over the repeats of each repeat's own serial / parallel wall-time ratio (a repeat's serial
/// and parallel cells run back to back, so each ratio compares two runs under the same load, and a burst
/// of load spoils one ratio, which the median drops), with the 95% percentile-bootstrap interval of that
/// median over the repeats (seeded; NaN bounds with fewer than 3 paired repeats).
struct PairedSpeedup {
  double value = 0;  ///< NaN without a paired repeat
  Interval interval;
  size_t repeats = 0;  ///< repeats with both a serial and a parallel time
};
PairedSpeedup paired_speedup(const std::vector<double>& serial_s, const std::vector<double>& parallel_s, uint64_t seed,
                             int resamples = 2000);

/// Block length for about `seconds` of a series whose values sit at `stamps` (at least 1).
size_t block_for(const std::vector<double>& stamps, double seconds = 1.0);

/// Wilson score interval of k successes in n (z = 1.96 for 95%); NaN for n = 0.
Interval wilson_interval(size_t k, size_t n, double z = 1.959963984540054);

/// 95% interval of k1 / n1 - k2 / n2 from the two shares' Wilson intervals (Newcombe, "Interval estimation
/// for the difference between independent proportions", Stat. Med. 17, 1998, method 10). Every counted
/// item is taken as independent; where items cluster (the matches of one image pair) it is too narrow.
/// NaN when either n is 0.
Interval newcombe_difference(size_t k1, size_t n1, size_t k2, size_t n2);

/// Exact (Garwood, Biometrika 28, 1936) 95% interval of a Poisson rate: `events` over `exposure`, from
/// the chi-squared quantiles chi2(0.025; 2k) / 2 and chi2(0.975; 2k + 2) / 2. NaN for no exposure.
Interval poisson_interval(size_t events, double exposure);

/// The mean of independent units (`values`: one per unit, every unit weighted alike) and its 95%
/// percentile-bootstrap interval over units: `resamples` resamples of n units with replacement, each
/// mean exact_mean, the interval the 2.5% and 97.5% order statistics of the sorted means (no
/// interpolation). The draws are MT19937 seeded by the reference init_by_array({seed}) (Matsumoto and
/// Nishimura's mt19937ar.c), each unit picked as floor(u n) from the generator's 53-bit uniform u
/// (genrand_res53): the same stream, and so the same intervals, as Python's random.Random(seed).choices,
/// which computed these intervals before they moved here. NaN bounds for fewer than 2 units.
struct MeanInterval {
  double mean = 0;  ///< NaN without a value
  Interval interval;
  size_t units = 0;
};
MeanInterval bootstrap_mean(const std::vector<double>& values, uint32_t seed, int resamples = 10000);

struct SignedRank {
  size_t n = 0;  ///< non-zero differences
  double w_plus = 0, w_minus = 0;
  double p_two_sided = 1;
  bool exact = false;  ///< exact null distribution (n <= 25, no ties) or the normal approximation
};
SignedRank wilcoxon_signed_rank(const std::vector<double>& differences);

/// Median (numpy's rule for an even count): quantile(v, 0.5) of stats.hpp.
double median(std::vector<double> v);

}  // namespace rgbd
