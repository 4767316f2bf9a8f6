#include "harness/metrics/reconstruction.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "harness/metrics/stats.hpp"

namespace rgbd {
namespace {

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}

double share_below(const std::vector<double>& v, double tau) {
  if (v.empty()) return 0;
  size_t k = 0;
  for (double x : v) k += x < tau;
  return double(k) / double(v.size());
}

/// The histogram the resampled medians are read from: fine bins up to 10 cm, 10 x coarser up to 1 m, and
/// one bin for everything farther (its median reads as 1 m plus a share of a coarse bin).
struct MedianBins {
  double fine, coarse;
  size_t fine_bins, coarse_bins;
  explicit MedianBins(double width)
      : fine(width),
        coarse(10 * width),
        fine_bins(size_t(std::ceil(0.10 / width))),
        coarse_bins(size_t(std::ceil(0.90 / (10 * width)))) {}
  size_t count() const { return fine_bins + coarse_bins + 1; }
  size_t bin(double d) const {
    if (d < fine * double(fine_bins)) return size_t(std::max(d, 0.0) / fine);
    const size_t c = size_t((d - fine * double(fine_bins)) / coarse);
    return fine_bins + std::min(c, coarse_bins);
  }
  double lower(size_t b) const {
    if (b < fine_bins) return double(b) * fine;
    return fine * double(fine_bins) + double(b - fine_bins) * coarse;
  }
  double width(size_t b) const { return b < fine_bins ? fine : coarse; }
};

/// One direction of one input, summed per block: what a resample pools.
struct DirectionBlocks {
  std::vector<double> sum;
  std::vector<double> count;
  std::vector<std::vector<double>> below;         ///< [threshold][block]
  std::vector<std::vector<uint32_t>> cumulative;  ///< [block][bin]: samples up to that bin; empty without samples

  DirectionBlocks(const std::vector<double>& d, const std::vector<uint32_t>& block, size_t blocks,
                  const std::vector<double>& thresholds, const MedianBins& bins)
      : sum(blocks, 0), count(blocks, 0), below(thresholds.size(), std::vector<double>(blocks, 0)), cumulative(blocks) {
    if (block.size() != d.size())
      throw std::invalid_argument("bootstrap_reconstruction: one block per sample expected");
    for (size_t i = 0; i < d.size(); ++i) {
      const uint32_t b = block[i];
      if (b >= blocks) throw std::invalid_argument("bootstrap_reconstruction: a block id beyond the grid");
      sum[b] += d[i];
      count[b] += 1;
      for (size_t k = 0; k < thresholds.size(); ++k) below[k][b] += d[i] < thresholds[k];
      if (cumulative[b].empty()) cumulative[b].assign(bins.count(), 0);
      ++cumulative[b][bins.bin(d[i])];
    }
    for (auto& c : cumulative)
      for (size_t j = 1; j < c.size(); ++j) c[j] += c[j - 1];
  }

  /// (mean, median, share below each threshold) of the samples of the blocks drawn `weight` times each. The
  /// median is the first bin whose pooled cumulative count reaches half (a binary search over the bins).
  std::vector<double> pooled(const std::vector<uint32_t>& weight, const MedianBins& bins) const {
    double n = 0, s = 0;
    std::vector<double> below_k(below.size(), 0);
    std::vector<std::pair<size_t, double>> drawn;
    for (size_t b = 0; b < weight.size(); ++b) {
      if (!weight[b] || !count[b]) continue;
      const double w = weight[b];
      drawn.emplace_back(b, w);
      n += w * count[b];
      s += w * sum[b];
      for (size_t k = 0; k < below.size(); ++k) below_k[k] += w * below[k][b];
    }
    std::vector<double> out = {n > 0 ? s / n : NAN, NAN};
    if (n > 0) {
      auto up_to = [&](size_t bin) {
        double c = 0;
        for (const auto& [b, w] : drawn) c += w * cumulative[b][bin];
        return c;
      };
      size_t lo = 0, hi = bins.count() - 1;
      while (lo < hi) {
        const size_t mid = (lo + hi) / 2;
        if (up_to(mid) >= 0.5 * n)
          hi = mid;
        else
          lo = mid + 1;
      }
      // Within the bin, linearly (the samples taken as spread evenly across it).
      const double before = lo ? up_to(lo - 1) : 0, inside = up_to(lo) - before;
      out[1] = bins.lower(lo) + (inside > 0 ? (0.5 * n - before) / inside : 0.5) * bins.width(lo);
    }
    for (double k : below_k) out.push_back(n > 0 ? k / n : 0);
    return out;
  }
};

/// Flat score vector: accuracy mean, median, completion mean, median, then P, R, F per threshold.
std::vector<double> flat_scores(const std::vector<double>& accuracy, const std::vector<double>& completion, size_t k) {
  std::vector<double> out = {accuracy[0], accuracy[1], completion[0], completion[1]};
  for (size_t i = 0; i < k; ++i) out.push_back(accuracy[2 + i]);
  for (size_t i = 0; i < k; ++i) out.push_back(completion[2 + i]);
  for (size_t i = 0; i < k; ++i) out.push_back(fscore(accuracy[2 + i], completion[2 + i]));
  return out;
}

ScoreIntervals intervals_of(std::vector<std::vector<double>> replicates, size_t k) {
  std::vector<Interval> flat;
  for (auto& values : replicates) {
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                 values.end());
    if (values.size() < 2)
      flat.push_back({NAN, NAN});
    else
      flat.push_back({quantile(values, 0.025), quantile(values, 0.975)});
  }
  ScoreIntervals out{flat[0], flat[1], flat[2], flat[3], {}, {}, {}};
  for (size_t i = 0; i < k; ++i) {
    out.precision.push_back(flat[4 + i]);
    out.recall.push_back(flat[4 + k + i]);
    out.fscore.push_back(flat[4 + 2 * k + i]);
  }
  return out;
}

ScoreIntervals no_intervals(size_t k) {
  const Interval none{NAN, NAN};
  return {none,
          none,
          none,
          none,
          std::vector<Interval>(k, none),
          std::vector<Interval>(k, none),
          std::vector<Interval>(k, none)};
}

}  // namespace

const std::vector<double>& reconstruction_thresholds_m() {
  static const std::vector<double> tau = {0.01, 0.02, 0.05};
  return tau;
}

std::string threshold_name(double tau_m) { return std::to_string(long(std::lround(tau_m * 100))) + "cm"; }

double fscore(double precision, double recall) {
  return precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
}

ReconstructionScores reconstruction_scores(const std::vector<double>& accuracy_m,
                                           const std::vector<double>& completion_m,
                                           const std::vector<double>& thresholds_m) {
  ReconstructionScores s;
  s.accuracy_samples = accuracy_m.size();
  s.completion_samples = completion_m.size();
  s.accuracy_mean_m = mean_of(accuracy_m);
  s.accuracy_median_m = quantile(accuracy_m, 0.5);
  s.completion_mean_m = mean_of(completion_m);
  s.completion_median_m = quantile(completion_m, 0.5);
  s.thresholds_m = thresholds_m;
  for (double tau : thresholds_m) {
    s.precision.push_back(share_below(accuracy_m, tau));
    s.recall.push_back(share_below(completion_m, tau));
    s.fscore.push_back(fscore(s.precision.back(), s.recall.back()));
  }
  return s;
}

SpatialBlocks::SpatialBlocks(double size) : size_(size) {
  if (!(size > 0)) throw std::invalid_argument("SpatialBlocks: the block size must be positive");
}

uint32_t SpatialBlocks::id(const Eigen::Vector3d& p) {
  const std::tuple<long, long, long> key{long(std::floor(p.x() / size_)), long(std::floor(p.y() / size_)),
                                         long(std::floor(p.z() / size_))};
  return ids_.try_emplace(key, uint32_t(ids_.size())).first->second;
}

std::vector<uint32_t> SpatialBlocks::ids(const std::vector<Eigen::Vector3d>& points) {
  std::vector<uint32_t> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(id(p));
  return out;
}

ReconstructionBootstrap bootstrap_reconstruction(const std::vector<BlockedScores>& inputs,
                                                 const std::vector<double>& thresholds_m,
                                                 const BootstrapSetting& setting,
                                                 const std::vector<std::pair<size_t, size_t>>& pairs) {
  const size_t k = thresholds_m.size(), blocks = setting.blocks;
  ReconstructionBootstrap out;
  if (blocks < 2 || setting.resamples < 2) {
    out.scores.assign(inputs.size(), no_intervals(k));
    for (const auto& p : pairs) out.differences[p] = no_intervals(k);
    return out;
  }
  const MedianBins bins(setting.median_bin_m);
  std::vector<std::pair<DirectionBlocks, DirectionBlocks>> sides;
  for (const auto& in : inputs)
    sides.emplace_back(DirectionBlocks(in.accuracy_m, in.accuracy_block, blocks, thresholds_m, bins),
                       DirectionBlocks(in.completion_m, in.completion_block, blocks, thresholds_m, bins));
  const size_t n_scores = 4 + 3 * k;
  // replicates[input][score][resample], and the same for each pair's difference
  std::vector<std::vector<std::vector<double>>> replicates(inputs.size(), std::vector<std::vector<double>>(n_scores));
  std::vector<std::vector<std::vector<double>>> diff(pairs.size(), std::vector<std::vector<double>>(n_scores));
  std::mt19937_64 rng(setting.seed);
  std::uniform_int_distribution<size_t> pick(0, blocks - 1);
  std::vector<uint32_t> weight(blocks);
  std::vector<std::vector<double>> scores(inputs.size());
  for (int r = 0; r < setting.resamples; ++r) {
    std::fill(weight.begin(), weight.end(), 0u);
    for (size_t b = 0; b < blocks; ++b) ++weight[pick(rng)];
    for (size_t i = 0; i < inputs.size(); ++i) {
      scores[i] = flat_scores(sides[i].first.pooled(weight, bins), sides[i].second.pooled(weight, bins), k);
      for (size_t s = 0; s < n_scores; ++s) replicates[i][s].push_back(scores[i][s]);
    }
    for (size_t p = 0; p < pairs.size(); ++p)
      for (size_t s = 0; s < n_scores; ++s)
        diff[p][s].push_back(scores.at(pairs[p].first)[s] - scores.at(pairs[p].second)[s]);
  }
  for (auto& r : replicates) out.scores.push_back(intervals_of(std::move(r), k));
  for (size_t p = 0; p < pairs.size(); ++p) out.differences[pairs[p]] = intervals_of(std::move(diff[p]), k);
  return out;
}

}  // namespace rgbd
