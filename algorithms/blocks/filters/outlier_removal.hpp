#pragma once
#include "algorithms/blocks/points/pcl_cloud.hpp"

namespace rgbd::blocks {

/// Statistical outlier removal (Rusu et al. 2008; pcl::StatisticalOutlierRemoval): drops the points whose
/// mean distance to their k nearest neighbours exceeds the cloud's mean of that distance by more than
/// std_multiplier standard deviations.
ColorCloud::Ptr remove_statistical_outliers(const ColorCloud::ConstPtr& cloud, int k, double std_multiplier);

}  // namespace rgbd::blocks
