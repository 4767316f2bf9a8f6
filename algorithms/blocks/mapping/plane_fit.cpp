#include "algorithms/blocks/mapping/plane_fit.hpp"

#include <algorithm>

#include <cmath>

#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

namespace rgbd::blocks {
namespace {

/// PCL's plane model with a faster inlier count, the step RANSAC repeats for each of its up to 1,000
/// hypotheses over every point. PCL's count (Debian's build has only countWithinDistanceStandard) reads each
/// point through the index list into a Vector4f and takes a dynamic-size dot product one point at a time; this
/// one reads contiguous x, y, z arrays in a loop the compiler vectorises. The arithmetic is PCL's, operation
/// for operation, so every count and so every model RANSAC keeps are the same: the products (a x, b y, c z, d),
/// summed as (a x + c z) + (b y + d) in float (Eigen's packet reduction in PCL's dot), the absolute value
/// compared with the double threshold. All else (sampling, model from 3 points, refit, final inliers) is PCL's.
class PlaneModelCountingFast final : public pcl::SampleConsensusModelPlane<pcl::PointXYZ> {
 public:
  explicit PlaneModelCountingFast(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud)
      : pcl::SampleConsensusModelPlane<pcl::PointXYZ>(cloud) {
    x_.reserve(indices_->size()), y_.reserve(indices_->size()), z_.reserve(indices_->size());
    for (const int i : *indices_) {
      const auto& p = (*input_)[size_t(i)];
      x_.push_back(p.x), y_.push_back(p.y), z_.push_back(p.z);
    }
  }

  std::size_t countWithinDistance(const Eigen::VectorXf& c, const double threshold) const override {
    if (!isModelValid(c)) return 0;
    return count_plane_inliers(x_.data(), y_.data(), z_.data(), x_.size(), c.head<4>(), threshold);
  }

 private:
  std::vector<float> x_, y_, z_;
};

/// The largest float below `threshold`: for a float f, double(f) < threshold exactly when f <= below(threshold).
float below(double threshold) {
  const float f = float(threshold);
  return double(f) < threshold ? f : std::nextafter(f, -INFINITY);
}

}  // namespace

size_t count_plane_inliers(const float* x, const float* y, const float* z, size_t n, const Eigen::Vector4f& plane,
                           double threshold) {
  const float a = plane[0], b = plane[1], c = plane[2], d = plane[3], t = below(threshold);
  size_t count = 0;
#pragma omp simd reduction(+ : count)
  for (size_t i = 0; i < n; ++i) count += std::fabs((a * x[i] + c * z[i]) + (b * y[i] + d)) <= t;
  return count;
}

PlaneFit::Result PlaneFit::fit(const std::vector<Eigen::Vector3d>& points) const {
  Result r;
  if (points.size() < 3) return r;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  // PCL's SACSegmentation::segment for SACMODEL_PLANE, SAC_RANSAC and optimised coefficients, step by step,
  // with the model above: RANSAC (its default probability 0.99, PCL's fixed seed: random = false), a
  // least-squares refit on the inliers, and the inliers of the refit plane.
  const auto model = std::make_shared<PlaneModelCountingFast>(cloud);
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, setting.distance_threshold);
  ransac.setMaxIterations(setting.max_iterations);
  if (!ransac.computeModel(0)) return r;
  pcl::Indices inliers;
  ransac.getInliers(inliers);
  Eigen::VectorXf coefficients(4), refined(4);
  ransac.getModelCoefficients(coefficients);
  model->optimizeModelCoefficients(inliers, coefficients, refined);
  model->selectWithinDistance(refined, setting.distance_threshold, inliers);
  if (inliers.size() < 3) return r;
  const Eigen::Vector3d n(refined[0], refined[1], refined[2]);
  if (!(n.norm() > 0)) return r;
  r.ok = true;
  r.normal = n.normalized();
  r.offset = refined[3] / n.norm();
  r.inliers.assign(inliers.begin(), inliers.end());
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
