#include "algorithms/blocks/meshing/mesh_preview.hpp"

#include <algorithm>
#include <cstdlib>
#include <memory>

#include <open3d/geometry/TriangleMesh.h>
#include <open3d/visualization/visualizer/Visualizer.h>
#include <opencv2/imgcodecs.hpp>

#include "harness/io/atomic_file.hpp"

namespace rgbd::blocks {

std::vector<MeshPreview::View> views_from_cameras(const std::vector<Pose>& cameras) {
  Eigen::Vector3d forward = Eigen::Vector3d::Zero(), down = Eigen::Vector3d::Zero();
  for (const auto& c : cameras) {
    forward += c.rotation().col(2);
    down += c.rotation().col(1);
  }
  if (cameras.empty() || forward.norm() < 1e-9 || down.norm() < 1e-9) forward = {0, 0, 1}, down = {0, -1, 0};
  forward.normalize();
  Eigen::Vector3d up = -(down - down.dot(forward) * forward).normalized();  // orthogonal to forward
  const Eigen::Vector3d left = up.cross(forward);
  return {{-forward, up},                                        // behind the cameras
          {up, forward},                                         // from above, the cameras' forward pointing up
          {(-forward + up + left).normalized(), up}};            // oblique
}

std::string MeshPreview::render(const SurfaceMesh& mesh, const std::vector<View>& views, const std::string& png_path) const {
  if (mesh.faces.empty()) return "empty mesh";
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) return "no X display (run under xvfb-run for previews)";
  auto o3d = std::make_shared<open3d::geometry::TriangleMesh>();
  for (const auto& v : mesh.vertices) {
    o3d->vertices_.push_back(v.xyz.cast<double>());
    o3d->vertex_colors_.emplace_back(v.r / 255.0, v.g / 255.0, v.b / 255.0);
  }
  for (const auto& f : mesh.faces) o3d->triangles_.emplace_back(int(f.v[0]), int(f.v[1]), int(f.v[2]));
  o3d->ComputeVertexNormals();

  open3d::visualization::Visualizer vis;
  if (!vis.CreateVisualizerWindow("rgbd-bench preview", setting.width, setting.height, 0, 0, false))
    return "Open3D could not open an OpenGL window on display " + std::string(display);
  vis.AddGeometry(o3d);
  vis.GetRenderOption().mesh_show_back_face_ = true;  // a room seen from outside shows its walls' backs
  cv::Mat strip(setting.height, setting.width * int(views.size()), CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < views.size(); ++i) {
    auto& view = vis.GetViewControl();
    view.SetLookat(o3d->GetCenter());
    view.SetFront(views[i].front);
    view.SetUp(views[i].up);
    view.SetZoom(0.7);
    vis.PollEvents();
    vis.UpdateRender();
    const auto image = vis.CaptureScreenFloatBuffer(true);  // RGB float in [0, 1]
    if (!image || image->num_of_channels_ != 3) continue;
    const float* rgb = reinterpret_cast<const float*>(image->data_.data());
    const int w = std::min(image->width_, setting.width), h = std::min(image->height_, setting.height);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float* px = rgb + 3 * (size_t(y) * image->width_ + x);
        auto& out = strip.at<cv::Vec3b>(y, int(i) * setting.width + x);
        for (int c = 0; c < 3; ++c) out[2 - c] = uchar(std::clamp(px[c], 0.f, 1.f) * 255.f + 0.5f);  // BGR
      }
  }
  vis.DestroyVisualizerWindow();
  std::vector<uchar> png;
  cv::imencode(".png", strip, png);
  write_file_atomic(png_path, std::string(png.begin(), png.end()));
  return "";
}

}  // namespace rgbd::blocks
