#pragma once
// How a results folder's accuracy depends on the clock offset between the camera's stamps and the ground
// truth's. The TUM tools take such an offset (associate.py and evaluate_*.py --offset, added to the
// estimate's stamps before association) and default it to 0; so does the harness, in every number it
// reports. On TUM fr1/xyz the Kinect's stamps lag the motion capture: every accurate method's trajectory
// agrees best with the ground truth taken tens of milliseconds before the stamp, and at 0 a pair 5 frames
// apart carries about a degree of rotation error that no registration of the depth images can remove. This diagnostic
// re-evaluates each run over a range of offsets; it changes no result.
//
// Per run: the ATE (TUM rules, compute_ate with that offset) and, over consecutive poses of the
// trajectory, the relative pose error against the ground truth associated at stamp + offset and the pairs
// within the experiment's success thresholds (for a chained odometry method these are its pairs; for a
// graph-optimised one, its optimised consecutive poses). Per dataset: the consensus offset, the median
// over its runs of the ATE-minimising offset, so that no method is judged at an offset of its own. Pairs
// are those with ground truth at offset 0 too (the harness's own pairs). Only datasets whose ground truth
// has a clock of its own are measured; one written per frame (synthetic, Redwood, keyframes: a pose at
// the frames' own stamps) has no offset.
// `rgbd-bench time-offset RESULTS` writes time_offset.md and time_offset.csv there.
#include <string>
#include <vector>

#include "harness/core/trajectory.hpp"
#include "harness/metrics/pair_error.hpp"

namespace rgbd {

struct TimeOffsetSetting {
  double from = -0.08, to = 0.04, step = 0.005;  ///< s, the offsets tried (both ends included)
};

struct OffsetPoint {
  double offset = 0;               ///< s, added to the estimate's stamps
  double ate_rmse = NAN;           ///< m; NaN where fewer than 2 stamps associate
  size_t pairs = 0, pairs_ok = 0;  ///< consecutive poses with ground truth at both ends, and within the thresholds
  double rot_median_deg = NAN, trans_median_cm = NAN;
};

/// Motion capture runs on its own clock: its stamps never coincide with the camera's. A ground truth with a
/// pose at the very stamp of most of the estimate's frames was written per frame and has no offset to measure.
bool ground_truth_has_own_clock(const Trajectory& groundtruth, const Trajectory& estimate);

/// One offset evaluated as above.
OffsetPoint evaluate_offset(const Trajectory& groundtruth, const Trajectory& estimate, const SuccessThresholds& success,
                            double offset);

/// The offsets of `setting`, each evaluated as above (InputError unless step > 0 and from <= to).
std::vector<OffsetPoint> offset_curve(const Trajectory& groundtruth, const Trajectory& estimate,
                                      const SuccessThresholds& success, const TimeOffsetSetting& setting = {});

/// Every run of the results folder with ground truth; writes time_offset.csv (every offset of every run)
/// and time_offset.md (per dataset: the consensus offset, and each run at 0, at its own best and at the
/// consensus). Returns the number of runs measured.
size_t time_offset_report(const std::string& results_dir, const std::string& data_root,
                          const TimeOffsetSetting& setting = {});

}  // namespace rgbd
