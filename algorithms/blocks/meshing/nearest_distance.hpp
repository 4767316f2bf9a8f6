#pragma once
// Nearest-neighbour distances between point samples, the distances every reconstruction metric and error
// heatmap of the mesh review is made of (harness/metrics/reconstruction.hpp). The search is Open3D's
// KDTreeFlann (nanoflann underneath in Open3D 0.16), not a hand-written tree.
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace rgbd::blocks {

class NearestPoints {
 public:
  /// Builds the tree over `points` (may be empty: every distance is then infinite).
  explicit NearestPoints(const std::vector<Eigen::Vector3d>& points);
  ~NearestPoints();
  NearestPoints(const NearestPoints&) = delete;
  NearestPoints& operator=(const NearestPoints&) = delete;

  /// Euclidean distance of each query to its nearest point. Queries run on `threads` OpenMP threads; each
  /// distance is found on its own, so the result is the same for any thread count.
  std::vector<double> distances(const std::vector<Eigen::Vector3d>& queries, int threads = 1) const;
  size_t size() const { return size_; }

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
  size_t size_ = 0;
};

/// Sorts points along a Morton (Z-order) curve over cells of `cell` metres (ties by coordinates), so that
/// consecutive queries visit the same branches of a tree: the same distances, found with fewer cache misses.
void sort_spatially(std::vector<Eigen::Vector3d>& points, double cell = 0.02);

}  // namespace rgbd::blocks
