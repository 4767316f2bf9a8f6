#pragma once
// The meshing baseline users of Open3D reach for: RGB-D frames integrated into a truncated signed distance
// volume (Curless & Levoy, SIGGRAPH 1996; KinectFusion, Newcombe et al., ISMAR 2011) with Open3D's
// ScalableTSDFVolume (hashed 16^3-voxel units, Open3D 0.16), its zero level set meshed by marching cubes
// (ExtractTriangleMesh). The defaults are Open3D's reconstruction system's (examples/python/
// reconstruction_system: integrate_scene.py's voxel of tsdf_cubic_size / 512 with tsdf_cubic_size 3.0 m,
// sdf_trunc 0.04 m; initialize_config.py's max_depth 3.0 m, the depth cut of each frame).
#include <functional>
#include <vector>

#include "algorithms/blocks/meshing/surface_mesh.hpp"
#include "harness/core/frame.hpp"
#include "harness/core/intrinsics.hpp"
#include "harness/core/pose.hpp"

namespace rgbd::blocks {

struct TsdfIntegration {
  struct Setting {
    double voxel = 3.0 / 512.0;  ///< m, voxel edge (tsdf_cubic_size / 512)
    double sdf_trunc = 0.04;     ///< m, truncation distance
    double max_depth = 3.0;      ///< m, depth beyond it is not integrated
  };
  Setting setting;

  /// Integrates frame load(i) at poses[i] (camera to world) for every i, then meshes the zero crossing;
  /// vertex colours from the volume (RGB8). A frame whose load throws is skipped. No face at all:
  /// std::runtime_error. The mesh is in canonical order (surface_mesh.hpp), so it does not depend on the
  /// hash map's iteration order.
  SurfaceMesh integrate(const std::vector<Pose>& poses, const std::function<RgbdFrame(size_t)>& load,
                        const Intrinsics& K) const;
};

}  // namespace rgbd::blocks
