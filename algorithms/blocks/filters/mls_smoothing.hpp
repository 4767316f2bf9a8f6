#pragma once
#include "algorithms/blocks/points/pcl_cloud.hpp"

namespace rgbd::blocks {

/// Moving least squares surface smoothing (Alexa et al. 2003; pcl::MovingLeastSquares): each point is
/// projected onto a polynomial of `order` fitted to its neighbours within `radius`. No up-sampling;
/// the point count stays (points whose neighbourhood is too small for the fit keep their position).
/// Serial: PCL's OpenMP variant is not used, so the result does not depend on the thread count.
ColorCloud::Ptr mls_smooth(const ColorCloud::ConstPtr& cloud, double radius, int order);

}  // namespace rgbd::blocks
