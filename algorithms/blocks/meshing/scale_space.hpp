#pragma once
// Scale-space surface reconstruction (Digne, Morel, Souzani & Lartigue, "Scale space meshing of raw data
// point sets", Computer Graphics Forum 30(6), 2011) through CGAL 5.5: the points are smoothed by
// repeated projection onto local jet fits (the scale space), meshed there, and the mesh's connectivity is
// carried back to the original points, so noise does not decide the triangles but the surface keeps
// the measured positions.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/meshing/surface_mesh.hpp"

namespace rgbd::blocks {

struct ScaleSpace {
  struct Setting {
    unsigned iterations = 4;   ///< smoothing steps (CGAL's scale-space example: 4)
    unsigned neighbours = 12;  ///< k of each jet fit (CGAL's Jet_smoother default)
    double max_edge = 0.10;    ///< m, longest facet edge of the advancing-front mesher (as AdvancingFront)
    uint64_t seed = 1;         ///< CGAL's default generator, reseeded per call
  };
  Setting setting;

  /// Vertices are the original (unsmoothed) points the surface uses. Fewer than neighbours + 1 points:
  /// std::invalid_argument.
  /// `viewpoints`: one per point, the camera that saw it; each component then faces its cameras
  /// (orient_faces). Empty: each component faces away from its centroid.
  SurfaceMesh reconstruct(const std::vector<ColoredPoint>& points,
                          const std::vector<Eigen::Vector3f>& viewpoints = {}) const;
};

}  // namespace rgbd::blocks
