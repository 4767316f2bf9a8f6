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
  gicp.setInputSource(source.impl().cloud);
  gicp.setInputTarget(target.impl().cloud);
  gicp.setSearchMethodTarget(target.impl().tree, true);
  gicp.setSearchMethodSource(source.impl().tree, true);
  gicp.setCorrespondenceRandomness(setting.covariance_neighbours);
  gicp.setMaxCorrespondenceDistance(setting.max_correspondence_distance);
  gicp.setMaximumIterations(setting.max_iterations);
  gicp.setTransformationEpsilon(setting.transformation_epsilon);
  gicp.setEuclideanFitnessEpsilon(setting.euclidean_fitness_epsilon);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  gicp.align(aligned, guess.matrix().cast<float>());
  Result r;
  r.converged = gicp.hasConverged();
  r.transform.matrix() = gicp.getFinalTransformation().cast<double>();
  const auto stats = registration_inliers(*source.impl().cloud, *target.impl().tree, gicp.getFinalTransformation(),
                                          setting.max_correspondence_distance);
  r.inliers = stats.inliers;
  r.rmse = stats.rmse;
  return r;
}

}  // namespace rgbd::blocks
