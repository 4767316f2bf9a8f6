#pragma once
// Surface of a fused map by greedy projection triangulation (Marton, Rusu & Beetz, ICRA 2009) through
// pcl::GreedyProjectionTriangulation: each point's neighbourhood is projected onto its tangent plane and
// triangulated there, growing the mesh from point to point. This is the "nearest neighbour
// triangulation" paper 003 sec. 3.3 uses for its Fig. 8. Normals come from pcl::NormalEstimation.
#include <vector>

#include "harness/io/ply_writer.hpp"

namespace rgbd::blocks {

struct GreedyTriangulation {
  struct Setting {
    double search_radius = 0.06;  ///< m; the longest edge. ~3x the map's voxel so neighbours connect
    double mu = 2.5;              ///< neighbours within mu x the nearest-neighbour distance (PCL tutorial value)
    int max_neighbours = 100;
    double normal_radius = 0.05;  ///< m, for the normals the projection needs
  };
  Setting setting;

  /// Triangles over the given points (vertices are the points themselves, indices into them).
  /// Fewer than 3 points give an empty mesh.
  std::vector<Triangle> triangulate(const std::vector<ColoredPoint>& points) const;
};

}  // namespace rgbd::blocks
