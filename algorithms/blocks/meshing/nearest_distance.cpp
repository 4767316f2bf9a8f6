#include "algorithms/blocks/meshing/nearest_distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include <open3d/geometry/KDTreeFlann.h>

namespace rgbd::blocks {

struct NearestPoints::Tree {
  Eigen::MatrixXd data;
  open3d::geometry::KDTreeFlann flann;
};

NearestPoints::NearestPoints(const std::vector<Eigen::Vector3d>& points) : tree_(new Tree), size_(points.size()) {
  if (points.empty()) return;
  tree_->data.resize(3, Eigen::Index(points.size()));
  for (size_t i = 0; i < points.size(); ++i) tree_->data.col(Eigen::Index(i)) = points[i];
  tree_->flann.SetMatrixData(tree_->data);
}

NearestPoints::~NearestPoints() = default;

namespace {

/// The bits of v (21 of them) spread to every third bit.
uint64_t spread(uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffff;
  v = (v | v << 16) & 0x1f0000ff0000ff;
  v = (v | v << 8) & 0x100f00f00f00f00f;
  v = (v | v << 4) & 0x10c30c30c30c30c3;
  v = (v | v << 2) & 0x1249249249249249;
  return v;
}

}  // namespace

void sort_spatially(std::vector<Eigen::Vector3d>& points, double cell) {
  if (points.empty()) return;
  Eigen::Vector3d lo = points.front();
  for (const auto& p : points) lo = lo.cwiseMin(p);
  std::vector<std::pair<uint64_t, size_t>> keys;
  keys.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d q = (points[i] - lo) / cell;
    keys.emplace_back(spread(uint64_t(q.x())) | spread(uint64_t(q.y())) << 1 | spread(uint64_t(q.z())) << 2, i);
  }
  std::sort(keys.begin(), keys.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return std::lexicographical_compare(points[a.second].data(), points[a.second].data() + 3, points[b.second].data(),
                                        points[b.second].data() + 3);
  });
  std::vector<Eigen::Vector3d> sorted;
  sorted.reserve(points.size());
  for (const auto& k : keys) sorted.push_back(points[k.second]);
  points = std::move(sorted);
}

std::vector<double> NearestPoints::distances(const std::vector<Eigen::Vector3d>& queries, int threads) const {
  std::vector<double> out(queries.size(), std::numeric_limits<double>::infinity());
  if (size_ == 0) return out;
  const long n = long(queries.size());
#pragma omp parallel num_threads(threads > 0 ? threads : 1)
  {
    std::vector<int> index(1);  // one pair of buffers per thread: a query allocates nothing
    std::vector<double> squared(1);
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i)
      if (tree_->flann.SearchKNN(queries[size_t(i)], 1, index, squared) == 1) out[size_t(i)] = std::sqrt(squared[0]);
  }
  return out;
}

}  // namespace rgbd::blocks
