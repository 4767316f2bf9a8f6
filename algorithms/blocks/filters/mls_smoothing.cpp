#include "algorithms/blocks/filters/mls_smoothing.hpp"

#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

namespace rgbd::blocks {

ColorCloud::Ptr mls_smooth(const ColorCloud::ConstPtr& cloud, double radius, int order) {
  ColorCloud::Ptr out(new ColorCloud);
  if (cloud->empty()) return out;
  pcl::MovingLeastSquares<pcl::PointXYZRGB, pcl::PointXYZRGB> mls;
  mls.setInputCloud(cloud);
  mls.setSearchMethod(pcl::search::KdTree<pcl::PointXYZRGB>::Ptr(new pcl::search::KdTree<pcl::PointXYZRGB>));
  mls.setSearchRadius(radius);
  mls.setPolynomialOrder(order);
  mls.setComputeNormals(false);
  mls.setUpsamplingMethod(pcl::MovingLeastSquares<pcl::PointXYZRGB, pcl::PointXYZRGB>::NONE);
  mls.setProjectionMethod(pcl::MLSResult::ORTHOGONAL);
  mls.process(*out);
  return out;
}

}  // namespace rgbd::blocks
