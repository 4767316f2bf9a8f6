#pragma once
// Reading a point cloud to mesh (the runner's maps/*.ply, or any cloud a user brings: PLY, PCD, XYZ...)
// through Open3D's readers, which handle ASCII and binary encodings alike.
#include <string>
#include <vector>

#include "harness/io/ply_writer.hpp"

namespace rgbd::blocks {

/// Points with colours (grey where the file has none). InputError naming the file if it is missing,
/// unreadable, or holds no finite point; non-finite points are dropped.
std::vector<ColoredPoint> read_colored_cloud(const std::string& path);

}  // namespace rgbd::blocks
