#pragma once
// The fused map of a run: frames inserted with their estimated poses, a frame only when it moved more
// than min_translation since the last inserted one (paper 000 sec. G "Point Density due to Redundant
// Data": 10 cm), the model voxel-downsampled at the end (paper 000; paper 002 sec. 2.1).
#include <functional>
#include <string>
#include <vector>

#include "harness/core/frame.hpp"
#include "harness/core/intrinsics.hpp"
#include "harness/core/trajectory.hpp"
#include "harness/io/ply_writer.hpp"

namespace rgbd::blocks {

struct MapFusion {
  struct Setting {
    double min_translation = 0.10;  ///< m, paper 000's limit
    double voxel = 0.02;            ///< m, down-sampling of the model
    int pixel_stride = 4;
    double max_depth = 4.0;
  };
  struct Result {
    std::vector<ColoredPoint> points;
    size_t frames_fused = 0;
    std::vector<size_t> fused;  ///< indices into `poses` of the frames inserted, in order
  };
  Setting setting;

  /// poses[i] places frame load(i) in the map; load may throw (that frame is skipped).
  Result fuse(const std::vector<Pose>& poses, const std::function<RgbdFrame(size_t)>& load, const Intrinsics& K) const;
};

}  // namespace rgbd::blocks
