#include "algorithms/blocks/refine/icp_point_to_plane.hpp"
#include "algorithms/blocks/refine/registration_inliers.hpp"

#include <stdexcept>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

namespace rgbd::blocks {

struct OrientedCloud::Impl {
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud{new pcl::PointCloud<pcl::PointNormal>};
  pcl::search::KdTree<pcl::PointNormal>::Ptr tree{new pcl::search::KdTree<pcl::PointNormal>};
};

OrientedCloud::OrientedCloud(const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Vector3f>& normals)
    : impl_(std::make_unique<Impl>()) {
  if (points.size() != normals.size()) throw std::invalid_argument("OrientedCloud: one normal per point expected");
  impl_->cloud->reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    pcl::PointNormal q;
    q.x = points[i].x();
    q.y = points[i].y();
    q.z = points[i].z();
    q.normal_x = normals[i].x();
    q.normal_y = normals[i].y();
    q.normal_z = normals[i].z();
    impl_->cloud->push_back(q);
  }
  if (!points.empty()) impl_->tree->setInputCloud(impl_->cloud);
}
OrientedCloud::~OrientedCloud() = default;
size_t OrientedCloud::size() const { return impl_->cloud->size(); }

IcpPointToPlane::Result IcpPointToPlane::align(const OrientedCloud& source, const OrientedCloud& target,
                                               const Pose& guess) const {
  if (source.size() == 0 || target.size() == 0)
    throw std::invalid_argument("point-to-plane ICP: empty source or target cloud");
  pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> icp;  // point-to-plane LLS
  return align_local(icp, source.impl().cloud, source.impl().tree, target.impl().cloud, target.impl().tree, setting,
                     guess);
}

}  // namespace rgbd::blocks
