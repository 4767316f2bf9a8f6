#include "algorithms/blocks/matching/descriptor_matching.hpp"

#include <opencv2/features2d.hpp>

namespace rgbd::blocks {

std::vector<cv::DMatch> ThresholdMatcher::match(const cv::Mat& query, const cv::Mat& train) const {
  std::vector<cv::DMatch> nearest, kept;
  if (query.empty() || train.empty()) return kept;
  cv::BFMatcher matcher(setting.norm, /*crossCheck=*/setting.mutual);
  matcher.match(query, train, nearest);
  for (const auto& m : nearest)
    if (m.distance < setting.max_distance) kept.push_back(m);
  return kept;
}

}  // namespace rgbd::blocks
