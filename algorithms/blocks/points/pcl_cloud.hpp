#pragma once
// PCL point types shared by the PCL-based blocks. Only the light type headers are included here; the
// algorithm templates stay in each block's .cpp (one algorithm per translation unit).
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <Eigen/Core>

#include "harness/core/frame.hpp"
#include "harness/core/intrinsics.hpp"

namespace rgbd::blocks {

using ColorCloud = pcl::PointCloud<pcl::PointXYZRGB>;
using NormalCloud = pcl::PointCloud<pcl::Normal>;
using FpfhCloud = pcl::PointCloud<pcl::FPFHSignature33>;

/// Every `stride`-th pixel with valid depth up to max_depth, back-projected with the pinhole model, with
/// its colour. Unorganised (invalid pixels dropped). With `undistort`, each pixel is first undistorted with
/// the intrinsics' distortion (TUM fr1 and fr2 images are not undistorted).
ColorCloud::Ptr rgbd_to_cloud(const RgbdFrame& frame, const Intrinsics& K, int stride, double max_depth,
                              bool undistort = false);

/// The xyz of a cloud as Eigen vectors (for the Eigen-typed blocks: RANSAC, ICP).
template <class PointT>
std::vector<Eigen::Vector3f> xyz_of(const pcl::PointCloud<PointT>& cloud) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(cloud.size());
  for (const auto& p : cloud) out.emplace_back(p.x, p.y, p.z);
  return out;
}

}  // namespace rgbd::blocks
