#pragma once
// The PCL side of the local registration blocks, included only by their .cpp files: one routine sets
// the shared criteria, aligns from the guess on the per-frame kd-trees and counts inliers the way
// Open3D's RegistrationResult does (source points whose nearest target point lies within the
// correspondence distance; rmse over them), so tables compare like with like. The nearest-neighbour
// queries of both run on the calling thread's OpenMP team (parallel_correspondences.hpp).
#include <cmath>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/search/kdtree.h>
#include <Eigen/Geometry>

#include "algorithms/blocks/refine/local_registration.hpp"
#include "algorithms/blocks/refine/parallel_correspondences.hpp"

namespace rgbd::blocks {

template <class PointT>
void count_inliers(const pcl::PointCloud<PointT>& source, const pcl::search::KdTree<PointT>& target_tree,
                   const Eigen::Matrix4f& T, double max_distance, LocalRegistrationResult& r) {
  const Eigen::Matrix3f R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3f t = T.topRightCorner<3, 1>();
  // The queries in parallel (nearest_neighbours), the sums in source order, so the figures do not depend
  // on the thread count.
  const auto nearest = nearest_neighbours(target_tree, long(source.size()), [&](long i) {
    PointT q = source[size_t(i)];
    q.getVector3fMap() = R * source[size_t(i)].getVector3fMap() + t;
    return q;
  });
  double sum = 0, sum_all = 0;
  size_t found = 0;
  const double max2 = max_distance * max_distance;
  r.inliers = 0;
  for (const Neighbour& nn : nearest) {
    if (nn.index < 0) continue;
    sum_all += nn.squared_distance;
    ++found;
    if (nn.squared_distance <= max2) {
      ++r.inliers;
      sum += nn.squared_distance;
    }
  }
  r.rmse = r.inliers ? std::sqrt(sum / r.inliers) : 0.0;
  r.fitness_score = found ? sum_all / double(found) : 0.0;
}

/// `reg` is any pcl::Registration; the clouds and kd-trees come from the per-frame step.
template <class Registration, class CloudPtr, class TreePtr>
LocalRegistrationResult align_local(Registration& reg, const CloudPtr& source, const TreePtr& source_tree,
                                    const CloudPtr& target, const TreePtr& target_tree,
                                    const LocalRegistrationSetting& s, const Pose& guess) {
  using PointT = typename CloudPtr::element_type::PointType;
  reg.setCorrespondenceEstimation(pcl::make_shared<ParallelCorrespondenceEstimation<PointT>>());
  reg.setInputSource(source);
  reg.setInputTarget(target);
  reg.setSearchMethodTarget(target_tree, true);  // force_no_recompute: reuse the per-frame trees
  reg.setSearchMethodSource(source_tree, true);
  reg.setMaxCorrespondenceDistance(s.max_correspondence_distance);
  reg.setMaximumIterations(s.max_iterations);
  reg.setTransformationEpsilon(s.transformation_epsilon);
  reg.setEuclideanFitnessEpsilon(s.euclidean_fitness_epsilon);
  typename CloudPtr::element_type aligned;
  reg.align(aligned, guess.matrix().cast<float>());
  LocalRegistrationResult r;
  r.converged = reg.hasConverged();
  r.transform.matrix() = reg.getFinalTransformation().template cast<double>();
  count_inliers(*source, *target_tree, reg.getFinalTransformation(), s.max_correspondence_distance, r);
  return r;
}

}  // namespace rgbd::blocks
