#pragma once
// Advancing front surface reconstruction (Cohen-Steiner & Da, "A greedy Delaunay-based surface
// reconstruction algorithm", The Visual Computer 20(1), 2004) through CGAL 5.5: triangles of the 3D
// Delaunay triangulation of the points are added greedily from the most plausible seed, each candidate
// ranked by the radius of its smallest empty Delaunay sphere; the surface interpolates the points.
// rgbd-bench's default mesher. No random choice, and the same input gives the same mesh
// whatever ran before in the process: ties and handle order follow input index and creation order, not
// CGAL's heap addresses (deterministic_afsr.hpp), and face_orientation.hpp decides the front side.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/meshing/surface_mesh.hpp"

namespace rgbd::blocks {

struct AdvancingFront {
  struct Setting {
    double radius_ratio_bound = 5.0;  ///< CGAL default (paper sec. 4.2: candidates outside the beta-wedge)
    double beta = 0.52;               ///< rad, CGAL default: half the wedge angle (paper sec. 4.1)
    double max_edge = 0.10;           ///< m; longer candidate triangles are rejected, so holes stay holes
                                      ///< instead of being bridged (5 x the maps' 2 cm voxel)
  };
  Setting setting;

  /// Vertices are the input points that the surface uses. Fewer than 3 points: std::invalid_argument.
  /// `viewpoints`: one per point, the camera that saw it; each component then faces its cameras
  /// (orient_faces). Empty: each component faces away from its centroid.
  SurfaceMesh reconstruct(const std::vector<ColoredPoint>& points,
                          const std::vector<Eigen::Vector3f>& viewpoints = {}) const;
};

}  // namespace rgbd::blocks
