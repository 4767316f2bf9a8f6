#include "algorithms/blocks/mapping/plane_fit.hpp"

#include <algorithm>

#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace rgbd::blocks {

PlaneFit::Result PlaneFit::fit(const std::vector<Eigen::Vector3d>& points) const {
  Result r;
  if (points.size() < 3) return r;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::SACSegmentation<pcl::PointXYZ> seg;  // random = false: PCL's fixed seed
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(setting.distance_threshold);
  seg.setMaxIterations(setting.max_iterations);
  seg.setOptimizeCoefficients(true);  // least-squares refit on the inliers
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (inliers.indices.size() < 3 || coefficients.values.size() != 4) return r;
  const Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  if (!(n.norm() > 0)) return r;
  r.ok = true;
  r.normal = n.normalized();
  r.offset = coefficients.values[3] / n.norm();
  r.inliers = inliers.indices;
  return r;
}

std::vector<PlaneFit::Result> PlaneFit::segment(const std::vector<Eigen::Vector3d>& points, int max_planes,
                                                size_t min_inliers) const {
  std::vector<Result> planes;
  std::vector<int> rest(points.size());
  for (size_t i = 0; i < points.size(); ++i) rest[i] = int(i);
  while (int(planes.size()) < max_planes && rest.size() >= std::max<size_t>(min_inliers, 3)) {
    std::vector<Eigen::Vector3d> remaining;
    remaining.reserve(rest.size());
    for (int i : rest) remaining.push_back(points[i]);
    Result plane = fit(remaining);
    if (!plane.ok || plane.inliers.size() < min_inliers) break;
    std::vector<char> taken(rest.size(), 0);
    for (int& k : plane.inliers) taken[k] = 1, k = rest[k];  // back to indices into `points`
    std::vector<int> next;
    for (size_t k = 0; k < rest.size(); ++k)
      if (!taken[k]) next.push_back(rest[k]);
    rest = std::move(next);
    planes.push_back(std::move(plane));
  }
  return planes;
}

}  // namespace rgbd::blocks
