#include "harness/core/intrinsics.hpp"

#include <algorithm>
#include <cctype>

namespace rgbd {

std::optional<Intrinsics> intrinsics_preset(const std::string& name) {
  Intrinsics K;
  K.name = name;
  if (name == "fr1") {  // TUM freiburg1 (Kinect v1), images not undistorted
    K.fx = 517.3;
    K.fy = 516.5;
    K.cx = 318.6;
    K.cy = 255.3;
    K.distortion = {0.2624, -0.9531, -0.0054, 0.0026, 1.1633};
  } else if (name == "fr2") {
    K.fx = 520.9;
    K.fy = 521.0;
    K.cx = 325.1;
    K.cy = 249.7;
    K.distortion = {0.2312, -0.7849, -0.0033, -0.0001, 0.9172};
  } else if (name == "fr3") {  // already undistorted by TUM
    K.fx = 535.4;
    K.fy = 539.2;
    K.cx = 320.1;
    K.cy = 247.6;
  } else if (name == "primesense") {  // Redwood / Open3D camera_primesense.json
    K.fx = 525.0;
    K.fy = 525.0;
    K.cx = 319.5;
    K.cy = 239.5;
    K.depth_scale = 1000.0;
  } else if (name == "7scenes") {
    K.fx = 585.0;
    K.fy = 585.0;
    K.cx = 320.0;
    K.cy = 240.0;
    K.depth_scale = 1000.0;
  } else {
    return std::nullopt;
  }
  return K;
}

std::optional<Intrinsics> intrinsics_from_sequence_name(const std::string& folder_name) {
  std::string s = folder_name;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* id : {"1", "2", "3"}) {
    if (s.find(std::string("freiburg") + id) != std::string::npos ||
        s.find(std::string("fr") + id) != std::string::npos)
      return intrinsics_preset(std::string("fr") + id);
  }
  return std::nullopt;
}

}  // namespace rgbd
