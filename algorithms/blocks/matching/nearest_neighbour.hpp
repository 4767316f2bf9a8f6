#pragma once
// Correspondences by nearest neighbour (exact kd-tree, pcl::KdTreeFLANN): in FPFH descriptor space, or in
// xyz between keypoint sets (paper 000 Fig. 4, "correspondence using SIFT points").
#include <vector>

#include "algorithms/blocks/points/pcl_cloud.hpp"

namespace rgbd::blocks {

struct Correspondence {
  int source = 0, target = 0;
  float distance = 0;  ///< squared, in the space searched
};

/// For each source descriptor its nearest target descriptor; with `mutual`, kept only if the source is
/// also the target's nearest. Descriptors with NaN (too few neighbours) are skipped.
std::vector<Correspondence> match_fpfh(const FpfhCloud& source, const FpfhCloud& target, bool mutual);

/// For each source point its nearest target point within max_distance_m.
std::vector<Correspondence> match_xyz(const ColorCloud::ConstPtr& source, const ColorCloud::ConstPtr& target,
                                      double max_distance_m);

}  // namespace rgbd::blocks
