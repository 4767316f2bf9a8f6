#pragma once
// The inlier statistics every registration block reports, computed the same way for each library so
// that tables compare like with like (Open3D's RegistrationResult semantics): after alignment, the
// source points whose nearest target point lies within the correspondence distance are inliers;
// `rmse` is the RMS of their distances. Included only by the PCL block .cpp files.
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <pcl/point_cloud.h>
#include <pcl/search/kdtree.h>

namespace rgbd::blocks {

struct InlierStats {
  int inliers = 0;
  double rmse = 0;  ///< metres, over the inliers
};

template <class PointT>
InlierStats registration_inliers(const pcl::PointCloud<PointT>& source, const pcl::search::KdTree<PointT>& target_tree,
                                 const Eigen::Matrix4f& T, double max_distance) {
  InlierStats s;
  double sum = 0;
  const double max2 = max_distance * max_distance;
  std::vector<int> index(1);
  std::vector<float> d2(1);
  const Eigen::Matrix3f R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3f t = T.topRightCorner<3, 1>();
  for (const auto& p : source) {
    PointT q = p;
    q.getVector3fMap() = R * p.getVector3fMap() + t;
    if (target_tree.nearestKSearch(q, 1, index, d2) == 1 && d2[0] <= max2) {
      ++s.inliers;
      sum += d2[0];
    }
  }
  s.rmse = s.inliers ? std::sqrt(sum / s.inliers) : 0.0;
  return s;
}

}  // namespace rgbd::blocks
