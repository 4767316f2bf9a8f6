#include "algorithms/blocks/matching/flann_matching.hpp"

#include "algorithms/blocks/matching/linear_knn.hpp"

namespace rgbd::blocks {

std::vector<cv::DMatch> FlannRatioMatcher::match(const cv::Mat& query, const std::vector<cv::KeyPoint>& query_keypoints,
                                                 const cv::Mat& train,
                                                 const std::vector<cv::KeyPoint>& train_keypoints) const {
  std::vector<cv::DMatch> kept;
  if (query.empty() || train.empty()) return kept;
  // With the Laplacian check, the two nearest must be searched among same-sign candidates, so ask for
  // a few more neighbours and skip the other sign (a mask is not honoured by FLANN's matcher).
  const int k = setting.same_laplacian ? std::min(train.rows, 8) : std::min(train.rows, 2);
  const auto knn = linear_knn_l2(query, train, k);
  for (const auto& candidates : knn) {
    const cv::DMatch* first = nullptr;
    const cv::DMatch* second = nullptr;
    for (const auto& m : candidates) {
      if (setting.same_laplacian && query_keypoints[m.queryIdx].class_id != train_keypoints[m.trainIdx].class_id)
        continue;
      if (!first)
        first = &m;
      else if (!second)
        second = &m;
    }
    if (!first) continue;
    if (setting.ratio < 1.0 && second && !(first->distance < setting.ratio * second->distance)) continue;
    kept.push_back(*first);
  }
  return kept;
}

}  // namespace rgbd::blocks
