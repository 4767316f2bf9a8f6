#pragma once
// Binary little-endian PLY of coloured points (readable by MeshLab, Open3D, CloudCompare, PCL). Written
// by hand because PCL's PLY writer lives in pcl_io, which drags VTK into the build for 30 lines of format.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rgbd {

struct ColoredPoint {
  Eigen::Vector3f xyz;
  uint8_t r = 0, g = 0, b = 0;
};

/// Atomic (temporary file + rename).
void write_ply(const std::string& path, const std::vector<ColoredPoint>& points);

}  // namespace rgbd
