#pragma once
// Binary little-endian PLY of coloured points and triangle meshes (readable by MeshLab, Open3D, CloudCompare, PCL).
// Written by hand because PCL's PLY writer lives in pcl_io, which drags VTK into the build for 30 lines of format.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rgbd {

struct ColoredPoint {
  Eigen::Vector3f xyz;
  uint8_t r = 0, g = 0, b = 0;
};

/// Three indices into a vertex list.
struct Triangle {
  std::array<uint32_t, 3> v;
};

/// Atomic (temporary file + rename).
void write_ply(const std::string& path, const std::vector<ColoredPoint>& points);

/// A float per vertex, written as a PLY vertex property of that name after the colours (e.g. `error_m`).
struct VertexProperty {
  std::string name;
  std::vector<float> values;  ///< one per vertex
};

/// A coloured triangle mesh (vertex list + face list), atomic as above; `properties` add float vertex
/// properties (std::invalid_argument when one has another count than the vertices).
void write_ply_mesh(const std::string& path, const std::vector<ColoredPoint>& vertices,
                    const std::vector<Triangle>& faces, const std::vector<VertexProperty>& properties = {});

}  // namespace rgbd
