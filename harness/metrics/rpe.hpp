#pragma once
// Relative pose error with the semantics of TUM's evaluate_rpe.py --fixed_delta (docs/metrics.md).
#include <string>
#include <vector>

#include "harness/core/trajectory.hpp"
#include "harness/metrics/stats.hpp"

namespace rgbd {

enum class DeltaUnit { Frames, Seconds };

struct RpePair {
  double est_stamp_i, est_stamp_j, gt_stamp_i, gt_stamp_j;
  double trans_error;  ///< metres
  double rot_error;    ///< radians
};

struct RpeResult {
  ErrorStats trans;  ///< metres; trans.mean is the script's default (non-verbose) output
  ErrorStats rot;    ///< radians (the script prints degrees: multiply rmse / mean by 180 / pi)
  std::vector<RpePair> pairs;
};

/// The script's binary search, including its tie rule; L sorted ascending and non-empty.
size_t find_closest_index(const std::vector<double>& L, double t);

/// Pairs over the estimate's sorted stamps: j = closest index to index[i] + delta, dropped when j is
/// the last index; ground truth = nearest gt stamp, dropped if farther than 2x the median gt interval;
/// E = (P_i^-1 P_j)(Q_i^-1 Q_j)^-1. InputError with fewer than 2 pairs. The script samples 10 000 pairs
/// at random above that count; this implementation refuses (InputError) instead of sampling
/// differently, which no sequence in this project reaches (one pair per frame).
RpeResult compute_rpe(const Trajectory& gt, const Trajectory& est, double delta, DeltaUnit unit, double offset = 0.0);

}  // namespace rgbd
