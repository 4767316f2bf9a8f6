#include "algorithms/blocks/refine/gicp.hpp"

#include <stdexcept>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/search/kdtree.h>

#include "algorithms/blocks/refine/icp_cloud_impl.hpp"
#include "algorithms/blocks/refine/registration_inliers.hpp"

namespace rgbd::blocks {

Gicp::Result Gicp::align(const IcpCloud& source, const IcpCloud& target, const Pose& guess) const {
  if (source.size() == 0 || target.size() == 0) throw std::invalid_argument("GICP: empty source or target cloud");
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
  gicp.setCorrespondenceRandomness(setting.covariance_neighbours);
  return align_local(gicp, source.impl().cloud, source.impl().tree, target.impl().cloud, target.impl().tree, setting,
                     guess);
}

}  // namespace rgbd::blocks
