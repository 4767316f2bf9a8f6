#include "algorithms/blocks/meshing/tsdf.hpp"

#include <algorithm>
#include <stdexcept>

#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/Image.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/pipelines/integration/ScalableTSDFVolume.h>
#include <opencv2/imgproc.hpp>

namespace rgbd::blocks {
namespace {

/// An Open3D image sharing nothing with the OpenCV one (Open3D owns a byte buffer).
open3d::geometry::Image open3d_image(const cv::Mat& m, int channels, int bytes_per_channel) {
  open3d::geometry::Image image;
  image.Prepare(m.cols, m.rows, channels, bytes_per_channel);
  const size_t row = size_t(m.cols) * channels * bytes_per_channel;
  for (int y = 0; y < m.rows; ++y) std::copy_n(m.ptr<uint8_t>(y), row, image.data_.data() + size_t(y) * row);
  return image;
}

}  // namespace

SurfaceMesh TsdfIntegration::integrate(const std::vector<Pose>& poses, const std::function<RgbdFrame(size_t)>& load,
                                       const Intrinsics& K) const {
  using open3d::pipelines::integration::ScalableTSDFVolume;
  using open3d::pipelines::integration::TSDFVolumeColorType;
  ScalableTSDFVolume volume(setting.voxel, setting.sdf_trunc, TSDFVolumeColorType::RGB8);
  const open3d::camera::PinholeCameraIntrinsic intrinsic(K.width, K.height, K.fx, K.fy, K.cx, K.cy);
  for (size_t i = 0; i < poses.size(); ++i) {
    RgbdFrame frame;
    try {
      frame = load(i);
    } catch (const std::exception&) {
      continue;  // already reported as a failed frame by the run
    }
    cv::Mat rgb;
    cv::cvtColor(frame.bgr, rgb, cv::COLOR_BGR2RGB);
    cv::Mat depth;
    frame.depth.convertTo(depth, CV_32FC1);
    const auto rgbd = open3d::geometry::RGBDImage::CreateFromColorAndDepth(
        open3d_image(rgb, 3, 1), open3d_image(depth, 1, 4), 1.0, setting.max_depth, false);
    volume.Integrate(*rgbd, intrinsic, poses[i].inverse().matrix());
  }
  const auto mesh = volume.ExtractTriangleMesh();
  if (!mesh || mesh->triangles_.empty()) throw std::runtime_error("tsdf: the volume holds no surface");
  SurfaceMesh out;
  out.vertices.reserve(mesh->vertices_.size());
  for (size_t i = 0; i < mesh->vertices_.size(); ++i) {
    const Eigen::Vector3d c = mesh->HasVertexColors() ? mesh->vertex_colors_[i] : Eigen::Vector3d(0.6, 0.6, 0.6);
    auto byte = [](double v) { return uint8_t(std::clamp(v, 0.0, 1.0) * 255 + 0.5); };
    out.vertices.push_back({mesh->vertices_[i].cast<float>(), byte(c.x()), byte(c.y()), byte(c.z())});
  }
  for (const auto& t : mesh->triangles_) out.faces.push_back({{uint32_t(t.x()), uint32_t(t.y()), uint32_t(t.z())}});
  return canonical(compact(out));
}

}  // namespace rgbd::blocks
