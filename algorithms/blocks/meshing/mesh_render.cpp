#include "algorithms/blocks/meshing/mesh_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include <open3d/camera/PinholeCameraParameters.h>
#include <open3d/geometry/KDTreeFlann.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/visualization/visualizer/Visualizer.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace rgbd::blocks {
namespace {

/// Rows: the camera's x (right), y (down) and z (forward) axes in world coordinates.
Eigen::Matrix3d camera_axes(const Eigen::Vector3d& forward, const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = forward.normalized();
  Eigen::Vector3d u = up - up.dot(f) * f;
  if (u.norm() < 1e-9)
    u = std::abs(f.z()) < 0.9 ? Eigen::Vector3d::UnitZ() - f.z() * f : Eigen::Vector3d::UnitY() - f.y() * f;
  const Eigen::Vector3d down = -u.normalized(), right = down.cross(f);
  Eigen::Matrix3d R;
  R.row(0) = right.transpose();
  R.row(1) = down.transpose();
  R.row(2) = f.transpose();
  return R;
}

double focal(const RenderCamera& c) { return 0.5 * c.height / std::tan(0.5 * c.fov_y_deg * M_PI / 180); }

open3d::camera::PinholeCameraParameters pinhole(const RenderCamera& c) {
  open3d::camera::PinholeCameraParameters p;
  const double f = focal(c);
  // Open3D accepts a camera for its window only with the principal point at the window's centre.
  p.intrinsic_.SetIntrinsics(c.width, c.height, f, f, c.width / 2.0 - 0.5, c.height / 2.0 - 0.5);
  const Eigen::Matrix3d R = camera_axes(c.lookat - c.eye, c.up);
  p.extrinsic_ = Eigen::Matrix4d::Identity();
  p.extrinsic_.topLeftCorner<3, 3>() = R;
  p.extrinsic_.topRightCorner<3, 1>() = -R * c.eye;
  return p;
}

/// Open3D's float buffer (RGB in [0, 1], top row first) as an 8-bit BGR image of the camera's size.
cv::Mat to_bgr(const open3d::geometry::Image& image, int width, int height) {
  cv::Mat out(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const float* rgb = reinterpret_cast<const float*>(image.data_.data());
  const int w = std::min(image.width_, width), h = std::min(image.height_, height);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* px = rgb + 3 * (size_t(y) * image.width_ + x);
      auto& o = out.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) o[2 - c] = uchar(std::clamp(px[c], 0.f, 1.f) * 255.f + 0.5f);
    }
  return out;
}

}  // namespace

RenderCamera fit_camera(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& front,
                        const Eigen::Vector3d& up, int width, int height, double fov_y_deg, double margin) {
  if (points.empty()) throw std::invalid_argument("fit_camera: no points to frame");
  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  const Eigen::Vector3d centre = box.center();
  const Eigen::Matrix3d R = camera_axes(-front, up);
  const double ty = std::tan(0.5 * fov_y_deg * M_PI / 180) * (1 - margin), tx = ty * width / height;
  double distance = 0;
  for (const auto& p : points) {
    const Eigen::Vector3d q = R * (p - centre);  // x right, y down, z forward, relative to the centre
    distance = std::max({distance, std::abs(q.x()) / tx - q.z(), std::abs(q.y()) / ty - q.z(), 0.05 - q.z()});
  }
  RenderCamera c;
  c.eye = centre + front.normalized() * distance;
  c.lookat = centre;
  c.up = up;
  c.fov_y_deg = fov_y_deg;
  c.width = width;
  c.height = height;
  return c;
}

std::vector<Eigen::Vector3d> smoothed_vertex_normals(const SurfaceMesh& mesh, int neighbours) {
  std::vector<Eigen::Vector3d> own(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices[f.v[0]].xyz.cast<double>(), b = mesh.vertices[f.v[1]].xyz.cast<double>(),
                          c = mesh.vertices[f.v[2]].xyz.cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);  // |n| = twice the area
    for (uint32_t v : f.v) own[v] += n;
  }
  Eigen::MatrixXd points(3, Eigen::Index(mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i) points.col(Eigen::Index(i)) = mesh.vertices[i].xyz.cast<double>();
  open3d::geometry::KDTreeFlann tree;
  if (!mesh.vertices.empty()) tree.SetMatrixData(points);
  std::vector<Eigen::Vector3d> out(mesh.vertices.size(), Eigen::Vector3d::UnitZ());
  const long n = long(mesh.vertices.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    std::vector<int> index;
    std::vector<double> squared;
    tree.SearchKNN(Eigen::Vector3d(points.col(i)), neighbours, index, squared);
    // The plane of the neighbours (least spread): folds cancel in a sum of face normals but not in it.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), faces = Eigen::Vector3d::Zero();
    for (int j : index) mean += points.col(j), faces += own[size_t(j)];
    mean /= double(std::max<size_t>(index.size(), 1));
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (int j : index) covariance += (points.col(j) - mean) * (points.col(j) - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    Eigen::Vector3d normal = solver.eigenvectors().col(0);  // eigenvalues ascending
    if (index.size() < 3 || !normal.allFinite())
      normal = faces.norm() > 0 ? faces.normalized() : Eigen::Vector3d::UnitZ();
    out[size_t(i)] = normal.dot(faces) < 0 ? -normal : normal;  // the side the faces' windings vote for
  }
  return out;
}

Eigen::Vector3d project(const RenderCamera& c, const Eigen::Vector3d& world) {
  const Eigen::Vector3d q = camera_axes(c.lookat - c.eye, c.up) * (world - c.eye);
  const double f = focal(c);
  return {f * q.x() / q.z() + c.width / 2.0 - 0.5, f * q.y() / q.z() + c.height / 2.0 - 0.5, q.z()};
}

std::vector<std::vector<cv::Mat>> render_mesh(const SurfaceMesh& mesh,
                                              const std::vector<std::vector<Eigen::Vector3d>>& colourings,
                                              const std::vector<RenderCamera>& cameras, std::string& why,
                                              const RenderStyle& style) {
  why.clear();
  if (mesh.faces.empty()) return why = "empty mesh", std::vector<std::vector<cv::Mat>>{};
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    return why = "no X display (run under xvfb-run for pictures)", std::vector<std::vector<cv::Mat>>{};
  if (cameras.empty()) return {};
  auto o3d = std::make_shared<open3d::geometry::TriangleMesh>();
  for (const auto& v : mesh.vertices) o3d->vertices_.push_back(v.xyz.cast<double>());
  for (const auto& f : mesh.faces) o3d->triangles_.emplace_back(int(f.v[0]), int(f.v[1]), int(f.v[2]));
  if (!style.normals.empty()) {
    if (style.normals.size() != mesh.vertices.size())
      throw std::invalid_argument("render_mesh: one normal per vertex expected");
    o3d->vertex_normals_ = style.normals;
    for (auto& t : o3d->triangles_) {
      const auto& v = o3d->vertices_;
      const Eigen::Vector3d n = (v[t.y()] - v[t.x()]).cross(v[t.z()] - v[t.x()]);
      if (n.dot(style.normals[t.x()] + style.normals[t.y()] + style.normals[t.z()]) < 0) std::swap(t.y(), t.z());
    }
  } else {
    o3d->ComputeVertexNormals();
  }
  open3d::visualization::Visualizer vis;
  // One window size for every camera: Open3D takes a camera only for a window of its size.
  if (!vis.CreateVisualizerWindow("rgbd-bench", cameras[0].width, cameras[0].height, 0, 0, false))
    return why = "Open3D could not open an OpenGL window on display " + std::string(display),
           std::vector<std::vector<cv::Mat>>{};
  vis.GetRenderOption().mesh_show_back_face_ = !style.cull_back_faces;
  vis.GetRenderOption().light_on_ = style.lit;
  std::vector<std::vector<cv::Mat>> out;
  for (const auto& colours : colourings) {
    if (colours.size() != mesh.vertices.size())
      throw std::invalid_argument("render_mesh: one colour per vertex expected");
    o3d->vertex_colors_ = colours;
    if (out.empty())
      vis.AddGeometry(o3d);
    else
      vis.UpdateGeometry(o3d);
    out.emplace_back();
    for (const auto& camera : cameras) {
      vis.GetViewControl().SetConstantZNear(camera.z_near > 0 ? camera.z_near : -1);
      if (!vis.GetViewControl().ConvertFromPinholeCameraParameters(pinhole(camera))) {
        why = "Open3D refused the camera (window " + std::to_string(camera.width) + "x" +
              std::to_string(camera.height) + ")";
        vis.DestroyVisualizerWindow();
        return {};
      }
      vis.PollEvents();
      vis.UpdateRender();
      const auto image = vis.CaptureScreenFloatBuffer(true);
      out.back().push_back(image && image->num_of_channels_ == 3
                               ? to_bgr(*image, camera.width, camera.height)
                               : cv::Mat(camera.height, camera.width, CV_8UC3, cv::Scalar::all(255)));
    }
  }
  vis.DestroyVisualizerWindow();
  return out;
}

}  // namespace rgbd::blocks
