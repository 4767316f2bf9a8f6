#include "algorithms/blocks/refine/ndt.hpp"

#include <stdexcept>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/ndt.h>

namespace rgbd::blocks {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return cloud;
}

}  // namespace

NdtRefine::Result NdtRefine::align(const std::vector<Eigen::Vector3f>& source,
                                   const std::vector<Eigen::Vector3f>& target, const Pose& guess) const {
  if (source.empty() || target.empty()) throw std::invalid_argument("NDT: empty source or target cloud");
  pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt;
  ndt.setResolution(float(setting.resolution));
  ndt.setStepSize(setting.step_size);
  ndt.setTransformationEpsilon(setting.transformation_epsilon);
  ndt.setMaximumIterations(setting.max_iterations);
  ndt.setOulierRatio(setting.outlier_ratio);
  ndt.setInputSource(to_pcl(source));
  ndt.setInputTarget(to_pcl(target));
  pcl::PointCloud<pcl::PointXYZ> aligned;
  ndt.align(aligned, guess.matrix().cast<float>());
  Result r;
  r.converged = ndt.hasConverged();
  r.iterations = ndt.getFinalNumIteration();
  r.transform.matrix() = ndt.getFinalTransformation().cast<double>();
  r.fitness = ndt.getFitnessScore();
  r.likelihood = ndt.getTransformationLikelihood();
  return r;
}

}  // namespace rgbd::blocks
