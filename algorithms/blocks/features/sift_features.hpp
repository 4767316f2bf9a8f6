#pragma once
// 2D SIFT (Lowe, IJCV 2004) through OpenCV's implementation (cv::SIFT, in OpenCV's main modules since 4.4).
#include <vector>

#include <opencv2/core.hpp>

namespace rgbd::blocks {

struct Features2D {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  ///< one row per keypoint (SIFT: 128 floats)
};

struct SiftDetector {
  struct Setting {
    int max_features = 0;              ///< 0 = keep all (OpenCV's default)
    int octave_layers = 3;             ///< Lowe 2004, section 3: 3 scales per octave
    double contrast_threshold = 0.04;  ///< Lowe's 0.03 on [0,1] images, OpenCV's scaling
    double edge_threshold = 10.0;      ///< Lowe 2004, section 4.1: r = 10
    double sigma = 1.6;                ///< Lowe 2004, section 3.3
  };
  Setting setting;

  /// grey: CV_8UC1.
  Features2D detect_and_describe(const cv::Mat& grey) const;
};

}  // namespace rgbd::blocks
