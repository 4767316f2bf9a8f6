#pragma once
// Pinhole camera with Brown-Conrady distortion (OpenCV order k1 k2 p1 p2 k3) and the depth PNG scale.
#include <array>
#include <optional>
#include <string>

namespace rgbd {

struct Intrinsics {
  double fx = 525.0, fy = 525.0, cx = 319.5, cy = 239.5;
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  ///< k1 k2 p1 p2 k3
  double depth_scale = 5000.0;                      ///< raw depth units per metre (TUM 5000, Redwood 1000)
  int width = 640, height = 480;
  std::string name = "default";

  bool has_distortion() const {
    for (double d : distortion)
      if (d != 0.0) return true;
    return false;
  }
};

/// TUM RGB-D calibrations (cvg.cit.tum.de file-format page), the PrimeSense default used by Redwood /
/// Open3D, and the 7-Scenes Kinect. Names: "fr1", "fr2", "fr3", "primesense", "7scenes".
std::optional<Intrinsics> intrinsics_preset(const std::string& name);

/// Picks a TUM calibration from a sequence folder name ("freiburg1" / "fr1" ...); nullopt if none matches.
std::optional<Intrinsics> intrinsics_from_sequence_name(const std::string& folder_name);

}  // namespace rgbd
