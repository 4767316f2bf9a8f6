#pragma once
// Reads the PLY files that results folders hold (fused maps, meshes from `rgbd-bench mesh` and from the
// meshes' reference builder): ascii and binary of either byte order, any scalar type, triangles and
// polygons (fanned into triangles). Written by hand for the reason ply_writer.hpp gives: the libraries that
// read PLY (PCL's pcl_io, Open3D, assimp) are not ones the report layer may link.
#include <string>
#include <vector>

#include "harness/io/ply_writer.hpp"

namespace rgbd {

struct PlyData {
  std::vector<ColoredPoint> vertices;  ///< colour 0 when the file has none (see has_colour)
  std::vector<Triangle> faces;         ///< empty for a point cloud
  bool has_colour = false;
  /// The float vertex property asked for (e.g. `error_m`), one per vertex; empty when the file lacks it.
  std::vector<float> scalar;
};

/// Reads `path`. `scalar_property`: a vertex property to return in PlyData::scalar ("" for none).
/// InputError naming the file and what is wrong (not a PLY, a truncated body, an index out of range, ...).
PlyData read_ply(const std::string& path, const std::string& scalar_property = "");

}  // namespace rgbd
