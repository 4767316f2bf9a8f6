#pragma once
#include <cstddef>

#include <opencv2/core.hpp>

namespace rgbd {

/// One RGB-D frame as a sensor delivers it, the only frame type a method sees: colour is 8-bit BGR
/// (OpenCV order), depth is metres as float, 0 = invalid. No ground truth and no file paths: the truth
/// lives in the runner's Sequence (FrameSource::gt_pose), out of every method's reach.
struct RgbdFrame {
  double stamp = 0.0;
  size_t index = 0;  ///< position in the sequence being run (a sensor's frame counter): which frame this is
  cv::Mat bgr;       ///< CV_8UC3
  cv::Mat depth;     ///< CV_32FC1, metres
};

}  // namespace rgbd
