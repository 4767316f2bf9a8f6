#pragma once
// The field's reconstruction metrics, both directions, on surfaces sampled uniformly:
//   accuracy   the distance of each sample of the reconstruction to the reference (mean, median);
//   completion the distance of each sample of the reference to the reconstruction (mean, median);
//   precision(tau) the share of reconstruction samples within tau of the reference, recall(tau) the share of
//   reference samples within tau of the reconstruction, F(tau) = 2 P R / (P + R) (Knapitsch et al., "Tanks and
//   Temples", ACM TOG 36(4), 2017, sec. 4). Recall at 5 cm is the completion ratio NICE-SLAM and iMAP report.
// A distance "within tau" is d < tau, as Tanks and Temples' evaluation script counts it.
//
// Interval: a bootstrap over spatial blocks. Neighbouring samples share their error (one misregistered
// frame shifts a whole patch), so resampling single samples would give intervals far too narrow. The
// samples of both directions are binned into cubic blocks of one grid (SpatialBlocks); a resample draws as
// many blocks as the grid has, with replacement, and pools every sample of the drawn blocks, each block as
// often as it was drawn; the 2.5% and 97.5% percentiles over the resamples are the 95% interval. Several
// reconstructions judged against one reference share the draws, so the interval of their difference is
// paired. What it does not cover: blocks are not independent either (a frame's footprint spans several),
// so it is narrower than the truth, and a method's run-to-run variation is not in it (one trajectory).
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "harness/metrics/uncertainty.hpp"

namespace rgbd {

struct ReconstructionScores {
  size_t accuracy_samples = 0, completion_samples = 0;
  double accuracy_mean_m = 0, accuracy_median_m = 0, completion_mean_m = 0, completion_median_m = 0;
  std::vector<double> thresholds_m;               ///< tau, ascending
  std::vector<double> precision, recall, fscore;  ///< one per threshold
};

/// The field's thresholds tau, metres: 1, 2 and 5 cm (Tanks and Temples' F-score at a few cm; NICE-SLAM's
/// completion ratio at 5 cm). Every report of the mesh review uses these three.
const std::vector<double>& reconstruction_thresholds_m();

/// "1cm", "2cm", "5cm": a threshold's suffix in column names.
std::string threshold_name(double tau_m);

/// F-score of a precision and a recall (0 when both are 0).
double fscore(double precision, double recall);

/// Scores from the two directions' distances (metres). NaN means and medians for an empty direction, and
/// precision / recall 0 there.
ReconstructionScores reconstruction_scores(const std::vector<double>& accuracy_m,
                                           const std::vector<double>& completion_m,
                                           const std::vector<double>& thresholds_m);

/// A cubic grid of `size` metres: each point's block as a dense id in order of first appearance, the same
/// id for every point of one cell, so samples of several surfaces land in one shared list of blocks.
class SpatialBlocks {
 public:
  explicit SpatialBlocks(double size);
  uint32_t id(const Eigen::Vector3d& p);
  std::vector<uint32_t> ids(const std::vector<Eigen::Vector3d>& points);
  size_t size() const { return ids_.size(); }
  double block_m() const { return size_; }

 private:
  double size_;
  std::map<std::tuple<long, long, long>, uint32_t> ids_;
};

/// One reconstruction against its reference: each direction's distances and the block of each sample.
struct BlockedScores {
  std::vector<double> accuracy_m, completion_m;
  std::vector<uint32_t> accuracy_block, completion_block;
};

struct ScoreIntervals {
  Interval accuracy_mean, accuracy_median, completion_mean, completion_median;
  std::vector<Interval> precision, recall, fscore;  ///< one per threshold
};

struct ReconstructionBootstrap {
  std::vector<ScoreIntervals> scores;  ///< one per input, in order
  /// (a, b) -> interval of score(a) - score(b), for the pairs asked for
  std::map<std::pair<size_t, size_t>, ScoreIntervals> differences;
};

struct BootstrapSetting {
  size_t blocks = 0;  ///< the grid's block count (SpatialBlocks::size()): every resample draws this many
  int resamples = 1000;
  uint64_t seed = 1;
  /// Resampled medians are read from histograms of this bin width (m) up to 10 cm and 10 x wider beyond,
  /// up to 1 m, interpolated linearly within their bin.
  double median_bin_m = 0.0005;
};

/// The 95% intervals of every score of each input, and of the differences of the given pairs, over the same
/// block resamples (see the top of this file). NaN bounds with fewer than 2 blocks. Deterministic for a seed.
ReconstructionBootstrap bootstrap_reconstruction(const std::vector<BlockedScores>& inputs,
                                                 const std::vector<double>& thresholds_m,
                                                 const BootstrapSetting& setting,
                                                 const std::vector<std::pair<size_t, size_t>>& pairs = {});

}  // namespace rgbd
