#include "algorithms/blocks/points/pcl_cloud.hpp"

#include <pcl/console/print.h>
#include <opencv2/calib3d.hpp>

#include <cmath>

#include "harness/core/backproject.hpp"

namespace rgbd::blocks {

// PCL prints a line per failed registration ("Not enough correspondences found"), dozens per run and
// in the middle of the progress output. The harness records every failure itself (pairs.csv `failure`,
// the methods' counts), so PCL's console is kept to messages it always prints.
[[maybe_unused]] static const bool kPclQuiet = (pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS), true);

ColorCloud::Ptr rgbd_to_cloud(const RgbdFrame& frame, const Intrinsics& K, int stride, double max_depth,
                              bool undistort) {
  ColorCloud::Ptr cloud(new ColorCloud);
  stride = std::max(1, stride);
  cloud->reserve(size_t(frame.depth.total() / (stride * stride)));
  std::vector<cv::Point2f> pixels;
  std::vector<cv::Vec3b> colours;
  std::vector<float> depths;
  for (int v = 0; v < frame.depth.rows; v += stride) {
    const float* d = frame.depth.ptr<float>(v);
    const cv::Vec3b* c = frame.bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < frame.depth.cols; u += stride) {
      const float z = d[u];
      if (!(std::isfinite(z) && z > 0.f && z <= max_depth)) continue;
      pixels.emplace_back(float(u), float(v));
      colours.push_back(c[u]);
      depths.push_back(z);
    }
  }
  // The depth image is registered to the raw (distorted) colour image: its pixel (u, v) looks along the
  // ray of the undistorted pixel, so undistort the pixel and keep its depth (the z of that ray).
  std::vector<cv::Point2f> ideal = pixels;
  if (undistort && K.has_distortion() && !pixels.empty()) {
    const cv::Matx33d Km(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
    const cv::Mat dist(1, 5, CV_64F, const_cast<double*>(K.distortion.data()));
    cv::undistortPoints(pixels, ideal, Km, dist, cv::noArray(), Km);
  }
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Eigen::Vector3d p = backproject(K, ideal[i].x, ideal[i].y, depths[i]);
    pcl::PointXYZRGB q(colours[i][2], colours[i][1], colours[i][0]);
    q.x = float(p.x());
    q.y = float(p.y());
    q.z = float(p.z());
    cloud->push_back(q);
  }
  return cloud;
}

}  // namespace rgbd::blocks
