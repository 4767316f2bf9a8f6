#pragma once
// PNG previews of meshes for the report, rendered by Open3D's visualiser (OpenGL through GLFW). It needs
// an X display; on a headless machine run under Xvfb (`xvfb-run -a rgbd-bench mesh ...`, Mesa's software
// renderer), which scripts/setup.sh installs.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/meshing/surface_mesh.hpp"
#include "harness/core/pose.hpp"

namespace rgbd::blocks {

struct MeshPreview {
  struct Setting {
    int width = 480, height = 360;  ///< per view; the views are placed side by side
  };
  /// front: direction from the mesh's centre towards the eye; up: the image's up direction.
  struct View {
    Eigen::Vector3d front, up;
  };
  Setting setting;

  /// Renders each view, zoomed to fit the mesh, into one PNG (written atomically). Returns "" on success,
  /// otherwise why nothing was rendered (no display, empty mesh).
  std::string render(const SurfaceMesh& mesh, const std::vector<View>& views, const std::string& png_path) const;
};

/// Three fixed views of an indoor map, from the cameras' mean orientation: from behind the cameras
/// (what they saw), from above, and oblique from the upper left. Camera frames: +z forward, +y down.
std::vector<MeshPreview::View> views_from_cameras(const std::vector<Pose>& cameras);

}  // namespace rgbd::blocks
