#include "algorithms/blocks/refine/icp_point_to_point.hpp"

#include <stdexcept>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

#include "algorithms/blocks/refine/icp_cloud_impl.hpp"
#include "algorithms/blocks/refine/registration_inliers.hpp"

namespace rgbd::blocks {

IcpCloud::IcpCloud(const std::vector<Eigen::Vector3f>& points) : impl_(std::make_unique<Impl>()) {
  impl_->cloud->reserve(points.size());
  for (const auto& p : points) impl_->cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  if (!points.empty()) impl_->tree->setInputCloud(impl_->cloud);
}
IcpCloud::~IcpCloud() = default;
size_t IcpCloud::size() const { return impl_->cloud->size(); }

IcpPointToPoint::Result IcpPointToPoint::align(const IcpCloud& source, const IcpCloud& target,
                                               const Pose& guess) const {
  if (source.size() == 0 || target.size() == 0) throw std::invalid_argument("ICP: empty source or target cloud");
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  return align_local(icp, source.impl().cloud, source.impl().tree, target.impl().cloud, target.impl().tree, setting,
                     guess);
}

}  // namespace rgbd::blocks
