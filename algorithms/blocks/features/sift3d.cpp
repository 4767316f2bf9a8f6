#include "algorithms/blocks/features/sift3d.hpp"

#include <pcl/keypoints/sift_keypoint.h>
#include <pcl/search/kdtree.h>

namespace rgbd::blocks {

ColorCloud::Ptr Sift3D::detect(const ColorCloud::ConstPtr& cloud) const {
  pcl::PointCloud<pcl::PointWithScale> found;
  ColorCloud::Ptr out(new ColorCloud);
  if (cloud->size() < 10) return out;
  pcl::SIFTKeypoint<pcl::PointXYZRGB, pcl::PointWithScale> sift;
  sift.setInputCloud(cloud);
  sift.setSearchMethod(pcl::search::KdTree<pcl::PointXYZRGB>::Ptr(new pcl::search::KdTree<pcl::PointXYZRGB>));
  sift.setScales(float(setting.min_scale), setting.octaves, setting.scales_per_octave);
  sift.setMinimumContrast(float(setting.min_contrast));
  sift.compute(found);
  out->reserve(found.size());
  for (const auto& k : found) {
    pcl::PointXYZRGB p;
    p.x = k.x;
    p.y = k.y;
    p.z = k.z;
    out->push_back(p);
  }
  return out;
}

}  // namespace rgbd::blocks
