#include "algorithms/blocks/robust/homography_filter.hpp"

#include <opencv2/calib3d.hpp>

namespace rgbd::blocks {

std::vector<int> HomographyFilter::inliers(const std::vector<cv::Point2f>& from,
                                           const std::vector<cv::Point2f>& to) const {
  std::vector<int> kept;
  if (from.size() < 4 || from.size() != to.size()) return kept;
  std::vector<uchar> mask;
  const cv::Mat H = cv::findHomography(from, to, cv::RANSAC, setting.reprojection_threshold_px, mask,
                                       setting.max_iterations, setting.confidence);
  if (H.empty()) return kept;
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) kept.push_back(int(i));
  return kept;
}

}  // namespace rgbd::blocks
