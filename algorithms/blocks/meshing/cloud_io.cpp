#include "algorithms/blocks/meshing/cloud_io.hpp"

#include <algorithm>
#include <filesystem>

#include <open3d/geometry/PointCloud.h>
#include <open3d/io/PointCloudIO.h>

#include "harness/core/error.hpp"

namespace rgbd::blocks {

std::vector<ColoredPoint> read_colored_cloud(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": not found");
  open3d::geometry::PointCloud cloud;
  open3d::io::ReadPointCloudOption option;
  option.print_progress = false;
  if (!open3d::io::ReadPointCloud(path, cloud, option)) throw InputError(path + ": not a readable point cloud");
  std::vector<ColoredPoint> out;
  out.reserve(cloud.points_.size());
  const bool colours = cloud.HasColors();
  for (size_t i = 0; i < cloud.points_.size(); ++i) {
    if (!cloud.points_[i].allFinite()) continue;
    ColoredPoint p;
    p.xyz = cloud.points_[i].cast<float>();
    const Eigen::Vector3d c = colours ? cloud.colors_[i] : Eigen::Vector3d(0.6, 0.6, 0.6);
    p.r = uint8_t(std::clamp(c.x(), 0.0, 1.0) * 255 + 0.5);
    p.g = uint8_t(std::clamp(c.y(), 0.0, 1.0) * 255 + 0.5);
    p.b = uint8_t(std::clamp(c.z(), 0.0, 1.0) * 255 + 0.5);
    out.push_back(p);
  }
  if (out.empty()) throw InputError(path + ": the cloud holds no finite point");
  return out;
}

}  // namespace rgbd::blocks
