#pragma once
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "harness/core/pose.hpp"

namespace rgbd {

/// One RGB-D frame in memory. Colour is 8-bit BGR (OpenCV order); depth is metres as float, 0 = invalid.
struct RgbdFrame {
  double stamp = 0.0;
  cv::Mat bgr;    ///< CV_8UC3
  cv::Mat depth;  ///< CV_32FC1, metres
  std::optional<Pose> gt_pose;
  std::string rgb_path, depth_path;  ///< for messages
};

}  // namespace rgbd
