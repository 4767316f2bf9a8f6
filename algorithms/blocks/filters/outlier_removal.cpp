#include "algorithms/blocks/filters/outlier_removal.hpp"

#include <pcl/filters/statistical_outlier_removal.h>

namespace rgbd::blocks {

ColorCloud::Ptr remove_statistical_outliers(const ColorCloud::ConstPtr& cloud, int k, double std_multiplier) {
  ColorCloud::Ptr out(new ColorCloud);
  if (cloud->size() <= size_t(k)) {  // too few points for the statistics: nothing to judge against
    *out = *cloud;
    return out;
  }
  pcl::StatisticalOutlierRemoval<pcl::PointXYZRGB> sor;
  sor.setInputCloud(cloud);
  sor.setMeanK(k);
  sor.setStddevMulThresh(std_multiplier);
  sor.filter(*out);
  return out;
}

}  // namespace rgbd::blocks
