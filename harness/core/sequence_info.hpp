#pragma once
// What a method may know of a sequence before its first frame. In core, not in the method interface,
// because the dataset readers (harness/io) fill it and the methods (harness/method) receive it: both
// reach it downwards, neither through the other.
#include <cstddef>
#include <string>

#include "harness/core/intrinsics.hpp"

namespace rgbd {

/// What a method may know of a sequence before its first frame: what a real sensor's calibration and the
/// dataset's own files give, never its ground truth.
struct SequenceInfo {
  std::string name;              ///< dataset name (folder)
  std::string root;              ///< dataset folder
  Intrinsics intrinsics;         ///< the camera's calibration (the frames are not undistorted)
  size_t frames = 0;             ///< frames the runner will prepare (after stride and range)
  std::string landmark_library;  ///< the dataset's landmarks.txt (paper 001's poster library), "" if none
  int threads = 1;               ///< threads the runner calls prepare / register_pair from (1 for sequential())
};

}  // namespace rgbd
