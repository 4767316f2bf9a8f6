#pragma once
#include "algorithms/blocks/points/pcl_cloud.hpp"

namespace rgbd::blocks {

/// Voxel-grid down-sampling (pcl::VoxelGrid): one point per occupied voxel, the centroid of its points.
ColorCloud::Ptr voxel_downsample(const ColorCloud::ConstPtr& cloud, double leaf_m);

}  // namespace rgbd::blocks
