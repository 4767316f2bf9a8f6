#include "algorithms/blocks/features/normals.hpp"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/search/kdtree.h>

namespace rgbd::blocks {

NormalCloud::Ptr estimate_normals(const ColorCloud::ConstPtr& cloud, double radius_m) {
  NormalCloud::Ptr normals(new NormalCloud);
  pcl::NormalEstimationOMP<pcl::PointXYZRGB, pcl::Normal> ne(1);
  ne.setInputCloud(cloud);
  ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZRGB>::Ptr(new pcl::search::KdTree<pcl::PointXYZRGB>));
  ne.setRadiusSearch(radius_m);
  ne.setViewPoint(0.f, 0.f, 0.f);
  ne.compute(*normals);
  return normals;
}

}  // namespace rgbd::blocks
