#include "algorithms/blocks/features/fpfh.hpp"

#include <pcl/features/fpfh_omp.h>
#include <pcl/search/kdtree.h>

namespace rgbd::blocks {

FpfhCloud::Ptr compute_fpfh(const ColorCloud::ConstPtr& keypoints, const ColorCloud::ConstPtr& surface,
                            const NormalCloud::ConstPtr& surface_normals, double radius_m) {
  FpfhCloud::Ptr out(new FpfhCloud);
  if (keypoints->empty() || surface->empty()) return out;
  pcl::FPFHEstimationOMP<pcl::PointXYZRGB, pcl::Normal, pcl::FPFHSignature33> fpfh(1);
  fpfh.setInputCloud(keypoints);
  fpfh.setSearchSurface(surface);
  fpfh.setInputNormals(surface_normals);
  fpfh.setSearchMethod(pcl::search::KdTree<pcl::PointXYZRGB>::Ptr(new pcl::search::KdTree<pcl::PointXYZRGB>));
  fpfh.setRadiusSearch(radius_m);
  fpfh.compute(*out);
  return out;
}

}  // namespace rgbd::blocks
