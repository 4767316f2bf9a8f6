#pragma once
// 3D SIFT keypoints on intensity (Rusu & Cousins 2011, pcl::SIFTKeypoint): Lowe's difference-of-Gaussians
// extrema where a point's neighbours are its kd-tree neighbours within the scale's radius - the
// "Adaptation of SIFT Keypoints for 3D" of paper 000, sec. III.C.
#include "algorithms/blocks/points/pcl_cloud.hpp"

namespace rgbd::blocks {

struct Sift3D {
  struct Setting {
    double min_scale = 0.02;  ///< metres; the smallest scale (>= the voxel leaf, or it sees nothing)
    int octaves = 4;
    int scales_per_octave = 5;
    double min_contrast = 0.25;  ///< on PCL's intensity (0.299 r + 0.587 g + 0.114 b, 0-255)
  };
  Setting setting;

  /// Keypoint positions (a subset of the input's neighbourhood centres).
  ColorCloud::Ptr detect(const ColorCloud::ConstPtr& cloud) const;
};

}  // namespace rgbd::blocks
