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

IcpPointToPoint::Result IcpPointToPoint::align(const IcpCloud& source, const IcpCloud& target, const Pose& guess) const {
  if (source.size() == 0 || target.size() == 0) throw std::invalid_argument("ICP: empty source or target cloud");
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputSource(source.impl().cloud);
  icp.setInputTarget(target.impl().cloud);
  // Reuse the kd-trees built in the per-frame step (force_no_recompute).
  icp.setSearchMethodTarget(target.impl().tree, true);
  icp.setSearchMethodSource(source.impl().tree, true);
  icp.setMaxCorrespondenceDistance(setting.max_correspondence_distance);
  icp.setMaximumIterations(setting.max_iterations);
  icp.setTransformationEpsilon(setting.transformation_epsilon);
  icp.setEuclideanFitnessEpsilon(setting.euclidean_fitness_epsilon);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  icp.align(aligned, guess.matrix().cast<float>());
  Result r;
  r.converged = icp.hasConverged();
  r.transform.matrix() = icp.getFinalTransformation().cast<double>();
  const auto stats = registration_inliers(*source.impl().cloud, *target.impl().tree, icp.getFinalTransformation(),
                                          setting.max_correspondence_distance);
  r.inliers = stats.inliers;
  r.rmse = stats.rmse;
  return r;
}

}  // namespace rgbd::blocks
