#pragma once
// Pictures of meshes from cameras the caller places: shaded geometry (normals and Open3D's Phong lights)
// with per-vertex colours (a uniform grey shows the shape, a colour scale shows an error), through Open3D's
// legacy visualiser (OpenGL through GLFW: an X display is needed; headless, run under `xvfb-run -a`).
// The cameras are pinhole views set through ViewControl::ConvertFromPinholeCameraParameters, so every mesh
// rendered with the same camera is seen from the same place, whatever its own extent (Open3D's own framing,
// SetZoom, is relative to each geometry's bounding box and would frame every method differently).
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/blocks/meshing/surface_mesh.hpp"

namespace rgbd::blocks {

struct RenderCamera {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero(), lookat = Eigen::Vector3d::UnitZ(), up = -Eigen::Vector3d::UnitY();
  double fov_y_deg = 40;
  int width = 320, height = 240;
  double z_near = 0;  ///< m along the view: nearer geometry is clipped; 0: Open3D's own near plane
};

/// A camera looking at the centre of `points`' bounding box from direction `front` (from the centre towards
/// the eye), `up` the image's up, as close as it can be with every point inside the image (`margin`: the
/// share of the half-width kept free at each edge). `points` must not be empty (std::invalid_argument).
RenderCamera fit_camera(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& front,
                        const Eigen::Vector3d& up, int width, int height, double fov_y_deg = 40, double margin = 0.03);

/// Pixel position of a world point in `camera`'s image (x right, y down); z: depth along the view.
Eigen::Vector3d project(const RenderCamera& camera, const Eigen::Vector3d& world);

/// Unit normals of each vertex: the normal of the plane fitted to its `neighbours` nearest vertices (Open3D's
/// kd-tree; the least-spread direction of their covariance), turned to the side the area-weighted normals
/// of their faces vote for. A noisy fused map meshes into a crumpled sheet whose small folds face every way,
/// so the faces' own normals speckle a picture; the neighbours' plane is the surface's.
std::vector<Eigen::Vector3d> smoothed_vertex_normals(const SurfaceMesh& mesh, int neighbours = 16);

struct RenderStyle {
  /// Cull the sides facing away, so a room seen from outside shows its inside (the meshes here face the
  /// cameras that saw them).
  bool cull_back_faces = false;
  /// One per vertex, or empty: each face is then wound to agree with its vertices' normals before culling,
  /// so the folds of a crumpled sheet (smoothed_vertex_normals) do not vanish from the picture.
  std::vector<Eigen::Vector3d> normals;
  /// Open3D's Phong lights; false draws the colours as given (a caller that shades them itself).
  bool lit = true;
};

/// Renders `mesh` once per colouring (one RGB in [0, 1] per vertex) and camera: images[colouring][camera],
/// CV_8UC3 BGR, white background. Returns an empty list with `why` set when nothing could be rendered (no X
/// display, an OpenGL window refused, an empty mesh).
std::vector<std::vector<cv::Mat>> render_mesh(const SurfaceMesh& mesh,
                                              const std::vector<std::vector<Eigen::Vector3d>>& colourings,
                                              const std::vector<RenderCamera>& cameras, std::string& why,
                                              const RenderStyle& style = {});

}  // namespace rgbd::blocks
