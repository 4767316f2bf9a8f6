#include "algorithms/blocks/features/sift_features.hpp"

#include <opencv2/features2d.hpp>

namespace rgbd::blocks {

Features2D SiftDetector::detect_and_describe(const cv::Mat& grey) const {
  Features2D f;
  // cv::SIFT holds no state between calls that matters here, but one instance per call keeps this
  // const method safe to run from several threads.
  auto sift = cv::SIFT::create(setting.max_features, setting.octave_layers, setting.contrast_threshold,
                               setting.edge_threshold, setting.sigma);
  sift->detectAndCompute(grey, cv::noArray(), f.keypoints, f.descriptors);
  return f;
}

}  // namespace rgbd::blocks
