#include "algorithms/blocks/features/harris.hpp"

#include <opencv2/imgproc.hpp>

namespace rgbd::blocks {

std::vector<cv::KeyPoint> HarrisDetector::detect(const cv::Mat& grey) const {
  std::vector<cv::Point2f> corners;
  if (grey.empty()) return {};
  cv::goodFeaturesToTrack(grey, corners, setting.max_corners, setting.quality, setting.min_distance, cv::noArray(),
                          setting.block_size, /*useHarrisDetector=*/true, setting.k);
  std::vector<cv::KeyPoint> out;
  out.reserve(corners.size());
  for (const auto& c : corners) out.emplace_back(c, setting.size);
  return out;
}

}  // namespace rgbd::blocks
