#pragma once
#include <vector>

#include "harness/core/pose.hpp"

namespace rgbd {

struct StampedPose {
  double stamp = 0.0;
  Pose pose = Pose::Identity();
};

/// A trajectory as the TUM tools see it: stamps ascending, each stamp once (a later duplicate line
/// replaces the earlier one, as the scripts' dict does).
using Trajectory = std::vector<StampedPose>;

}  // namespace rgbd
