#include "algorithms/blocks/points/pcl_cloud.hpp"

#include <cmath>

#include "harness/core/backproject.hpp"

namespace rgbd::blocks {

ColorCloud::Ptr rgbd_to_cloud(const RgbdFrame& frame, const Intrinsics& K, int stride, double max_depth) {
  ColorCloud::Ptr cloud(new ColorCloud);
  stride = std::max(1, stride);
  cloud->reserve(size_t(frame.depth.total() / (stride * stride)));
  for (int v = 0; v < frame.depth.rows; v += stride) {
    const float* d = frame.depth.ptr<float>(v);
    const cv::Vec3b* c = frame.bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < frame.depth.cols; u += stride) {
      const float z = d[u];
      if (!(std::isfinite(z) && z > 0.f && z <= max_depth)) continue;
      const Eigen::Vector3d p = backproject(K, u, v, z);
      pcl::PointXYZRGB q(c[u][2], c[u][1], c[u][0]);
      q.x = float(p.x()); q.y = float(p.y()); q.z = float(p.z());
      cloud->push_back(q);
    }
  }
  return cloud;
}

}  // namespace rgbd::blocks
