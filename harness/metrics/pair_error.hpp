#pragma once
// Error of one estimated relative pose against ground truth, composed as the RPE (E = Pe Q^-1).
#include "harness/core/pose.hpp"

namespace rgbd {

struct PairError {
  double trans_cm = 0;
  double rot_deg = 0;
};

struct SuccessThresholds {
  double max_trans_cm = 5.0;
  double max_rot_deg = 2.0;
  double outlier_cm = 3.0;  ///< a kept 3D correspondence off by more under the true motion is an outlier
};

/// T_est and T_gt are relative poses of the same pair (T_target_source).
PairError pair_error(const Pose& T_est, const Pose& T_gt);

inline bool pair_succeeded(const PairError& e, const SuccessThresholds& s) {
  return e.trans_cm <= s.max_trans_cm && e.rot_deg <= s.max_rot_deg;
}

}  // namespace rgbd
