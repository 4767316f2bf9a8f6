#include "algorithms/blocks/filters/voxel_grid.hpp"

#include <pcl/filters/voxel_grid.h>

namespace rgbd::blocks {

ColorCloud::Ptr voxel_downsample(const ColorCloud::ConstPtr& cloud, double leaf_m) {
  ColorCloud::Ptr out(new ColorCloud);
  if (cloud->empty()) return out;
  pcl::VoxelGrid<pcl::PointXYZRGB> grid;
  grid.setInputCloud(cloud);
  grid.setLeafSize(float(leaf_m), float(leaf_m), float(leaf_m));
  grid.filter(*out);
  return out;
}

}  // namespace rgbd::blocks
