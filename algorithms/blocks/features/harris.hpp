#pragma once
// Harris corners (Harris & Stephens 1988; paper 004 eq 5) through OpenCV's goodFeaturesToTrack with the
// Harris response det(M) - k tr(M)^2, as keypoints that SURF can describe (paper 004 sec. 4). Corners
// have no scale: every keypoint gets `size`, which Surf::describe reads as its scale.
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

namespace rgbd::blocks {

struct HarrisDetector {
  struct Setting {
    int max_corners = 500;
    double quality = 0.01;    ///< relative to the strongest response (OpenCV's qualityLevel)
    double min_distance = 7;  ///< px between corners
    int block_size = 3;       ///< the window omega of eq 5
    double k = 0.04;          ///< Harris' k
    float size = 15;          ///< SURF box-filter side given to each corner: scale s = 1.2 * 15 / 9 = 2
    /// Half side of cv::cornerSubPix's search window (px); 0 keeps goodFeaturesToTrack's whole pixels.
    /// The paper (eq 5) stops at the response's maxima, which are integer pixels.
    int subpixel_half_window = 0;
  };
  Setting setting;

  /// Strongest first; empty for a flat image.
  std::vector<cv::KeyPoint> detect(const cv::Mat& grey) const;
};

}  // namespace rgbd::blocks
