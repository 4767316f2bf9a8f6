#pragma once
// PCL's nearest-neighbour correspondence search for ICP, with the queries shared among OpenMP threads.
// Included only by the local registration blocks' .cpp files (through registration_inliers.hpp).
//
// The pairs and their order are those of pcl::registration::CorrespondenceEstimation::
// determineCorrespondences (PCL 1.13): for each source index in order, its nearest target point, kept
// when the squared distance is at most max_distance^2. Each query writes its own slot and the kept ones
// are compacted in source order afterwards, so the result is the same for any thread count. The queries
// run on the calling thread's OpenMP team: one thread inside the harness's per-frame and per-pair loops
// (which set it so), the cell's threads in a method's global step (frame-to-map ICP, micp's map).
#include <cstddef>
#include <vector>

#include <pcl/correspondence.h>
#include <pcl/registration/correspondence_estimation.h>

namespace rgbd::blocks {

/// One nearest-neighbour query's answer; index -1 where the search found no neighbour.
struct Neighbour {
  int index = -1;
  float squared_distance = 0.f;
};

/// The nearest point in `tree` of query_of(i) for each i in [0, n), the queries on the calling thread's
/// OpenMP team. Each query writes its own slot, so the answers do not depend on the thread count; the
/// callers reduce them serially in index order.
template <class Tree, class QueryOf>
std::vector<Neighbour> nearest_neighbours(const Tree& tree, long n, const QueryOf& query_of) {
  std::vector<Neighbour> nearest(size_t(n > 0 ? n : 0));
#pragma omp parallel
  {
    pcl::Indices index(1);
    std::vector<float> distance(1);
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (tree.nearestKSearch(query_of(i), 1, index, distance) != 1) continue;
      nearest[size_t(i)] = {index[0], distance[0]};
    }
  }
  return nearest;
}

template <class PointT>
class ParallelCorrespondenceEstimation : public pcl::registration::CorrespondenceEstimation<PointT, PointT, float> {
  using Base = pcl::registration::CorrespondenceEstimation<PointT, PointT, float>;

 public:
  void determineCorrespondences(pcl::Correspondences& correspondences, double max_distance) override {
    if (!this->initCompute()) return;
    const double max_dist_sqr = max_distance * max_distance;
    const pcl::Indices& indices = *this->indices_;
    const auto nearest = nearest_neighbours(*this->tree_, long(indices.size()), [&](long i) -> const PointT& {
      return (*this->input_)[indices[size_t(i)]];
    });
    correspondences.clear();
    correspondences.reserve(indices.size());
    for (size_t i = 0; i < nearest.size(); ++i)
      if (nearest[i].index >= 0 && nearest[i].squared_distance <= max_dist_sqr)
        correspondences.emplace_back(indices[i], nearest[i].index, nearest[i].squared_distance);
    this->deinitCompute();
  }

  typename pcl::registration::CorrespondenceEstimationBase<PointT, PointT, float>::Ptr clone() const override {
    return pcl::make_shared<ParallelCorrespondenceEstimation<PointT>>(*this);
  }
};

}  // namespace rgbd::blocks
