#pragma once
// IcpCloud's PCL insides, shared by the PCL registration blocks that take an IcpCloud (point-to-point
// ICP, GICP). Only those .cpp files include this.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "algorithms/blocks/refine/icp_point_to_point.hpp"

namespace rgbd::blocks {

struct IcpCloud::Impl {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree{new pcl::search::KdTree<pcl::PointXYZ>};
};

}  // namespace rgbd::blocks
