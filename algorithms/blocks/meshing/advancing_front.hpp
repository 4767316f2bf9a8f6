#pragma once
// Advancing front surface reconstruction (Cohen-Steiner & Da, "A greedy Delaunay-based surface
// reconstruction algorithm", The Visual Computer 20(1), 2004) through CGAL 5.5: triangles of the 3D
// Delaunay triangulation of the points are added greedily from the most plausible seed, each candidate
// ranked by the radius of its smallest empty Delaunay sphere; the surface interpolates the points.
// rgbd-bench's default mesher (issue 10). Reproducible for the same input and process history; CGAL
// breaks exact ties between candidates by handle address, so another allocation history may choose a
// few other triangles (tests/test_meshing.cpp measures how few).
#include <cstdint>
#include <vector>

#include "algorithms/blocks/meshing/surface_mesh.hpp"

namespace rgbd::blocks {

struct AdvancingFront {
  struct Setting {
    double radius_ratio_bound = 5.0;  ///< CGAL default (paper sec. 4.2: candidates outside the beta-wedge)
    double beta = 0.52;               ///< rad, CGAL default: half the wedge angle (paper sec. 4.1)
    double max_edge = 0.10;           ///< m; longer candidate triangles are rejected, so holes stay holes
                                      ///< instead of being bridged (5 x the maps' 2 cm voxel)
    uint64_t seed = 1;  ///< CGAL's default generator (the Delaunay insertion's spatial sort shuffles with it)
  };
  Setting setting;

  /// Vertices are the input points that the surface uses. Fewer than 3 points: std::invalid_argument.
  SurfaceMesh reconstruct(const std::vector<ColoredPoint>& points) const;
};

}  // namespace rgbd::blocks
