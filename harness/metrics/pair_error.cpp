#include "harness/metrics/pair_error.hpp"

#include <cmath>

namespace rgbd {

PairError pair_error(const Pose& T_est, const Pose& T_gt) {
  const Pose E = T_est * T_gt.inverse();
  return {E.translation().norm() * 100.0, rotation_angle(E) * 180.0 / M_PI};
}

}  // namespace rgbd
