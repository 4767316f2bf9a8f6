#include "algorithms/blocks/meshing/mesh_preview.hpp"

#include <algorithm>
#include <cstdlib>
#include <memory>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/blocks/meshing/mesh_render.hpp"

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
  return {{-forward, up},                              // behind the cameras
          {up, forward},                               // from above, the cameras' forward pointing up
          {(-forward + up + left).normalized(), up}};  // oblique
}

std::string MeshPreview::render(const SurfaceMesh& mesh, const std::vector<View>& views,
                                const std::string& png_path) const {
  if (mesh.faces.empty()) return "empty mesh";
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> colours;
  for (const auto& v : mesh.vertices) {
    points.push_back(v.xyz.cast<double>());
    colours.emplace_back(v.r / 255.0, v.g / 255.0, v.b / 255.0);
  }
  std::vector<RenderCamera> cameras;
  for (const auto& view : views)
    cameras.push_back(fit_camera(points, view.front, view.up, setting.width, setting.height));
  std::string why;
  const auto images = render_mesh(mesh, {colours}, cameras, why);
  if (images.empty()) return why.empty() ? "no view" : why;
  cv::Mat strip;
  cv::hconcat(images[0], strip);
  std::vector<uchar> png;
  cv::imencode(".png", strip, png);
  write_file_atomic(png_path, std::string(png.begin(), png.end()));
  return "";
}

}  // namespace rgbd::blocks
