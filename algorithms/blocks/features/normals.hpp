#pragma once
#include "algorithms/blocks/points/pcl_cloud.hpp"

namespace rgbd::blocks {

/// Surface normals by PCA over a radius neighbourhood (pcl::NormalEstimationOMP, Rusu 2009 sec. 4.3),
/// oriented towards the camera at the origin. Runs on one thread: the runner parallelises over frames,
/// and one thread keeps the result independent of the thread count.
NormalCloud::Ptr estimate_normals(const ColorCloud::ConstPtr& cloud, double radius_m);

}  // namespace rgbd::blocks
