#include "algorithms/blocks/features/harris.hpp"

#include <opencv2/imgproc.hpp>

namespace rgbd::blocks {

std::vector<cv::KeyPoint> HarrisDetector::detect(const cv::Mat& grey) const {
  std::vector<cv::Point2f> corners;
  if (grey.empty()) return {};
  cv::goodFeaturesToTrack(grey, corners, setting.max_corners, setting.quality, setting.min_distance, cv::noArray(),
                          setting.block_size, /*useHarrisDetector=*/true, setting.k);
  if (setting.subpixel_half_window > 0 && !corners.empty()) {
    // Foerstner-style refinement: the point where the image gradients around the corner are orthogonal to
    // the offsets from it (OpenCV's cornerSubPix).
    const int w = setting.subpixel_half_window;
    cv::cornerSubPix(grey, corners, cv::Size(w, w), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
  }
  std::vector<cv::KeyPoint> out;
  out.reserve(corners.size());
  for (const auto& c : corners) out.emplace_back(c, setting.size);
  return out;
}

}  // namespace rgbd::blocks
