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

template <class PointT>
class ParallelCorrespondenceEstimation : public pcl::registration::CorrespondenceEstimation<PointT, PointT, float> {
  using Base = pcl::registration::CorrespondenceEstimation<PointT, PointT, float>;

 public:
  void determineCorrespondences(pcl::Correspondences& correspondences, double max_distance) override {
    if (!this->initCompute()) return;
    const double max_dist_sqr = max_distance * max_distance;
    const pcl::Indices& indices = *this->indices_;
    const long n = long(indices.size());
    std::vector<pcl::Correspondence> found(indices.size());
    std::vector<unsigned char> kept(indices.size(), 0);
#pragma omp parallel
    {
      pcl::Indices index(1);
      std::vector<float> distance(1);
#pragma omp for schedule(static)
      for (long i = 0; i < n; ++i) {
        const auto idx = indices[size_t(i)];
        if (this->tree_->nearestKSearch((*this->input_)[idx], 1, index, distance) != 1) continue;
        if (distance[0] > max_dist_sqr) continue;
        found[size_t(i)] = pcl::Correspondence(idx, index[0], distance[0]);
        kept[size_t(i)] = 1;
      }
    }
    correspondences.clear();
    correspondences.reserve(indices.size());
    for (size_t i = 0; i < found.size(); ++i)
      if (kept[i]) correspondences.push_back(found[i]);
    this->deinitCompute();
  }

  typename pcl::registration::CorrespondenceEstimationBase<PointT, PointT, float>::Ptr clone() const override {
    return pcl::make_shared<ParallelCorrespondenceEstimation<PointT>>(*this);
  }
};

}  // namespace rgbd::blocks
