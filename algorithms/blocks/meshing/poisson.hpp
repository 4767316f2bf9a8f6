#pragma once
// Poisson surface reconstruction (Kazhdan, Bolitho & Hoppe, "Poisson surface reconstruction", SGP 2006)
// through CGAL 5.5: an indicator function whose gradient matches the oriented normals is solved for on
// a refined Delaunay triangulation and its level set is meshed. Needs oriented normals (JetNormals).
// Poisson closes every surface; the parts it invents far from any point (the open side of a room scan)
// are trimmed, and vertex colours come from the nearest input point.
// Not reproducible across processes (known, left open): CGAL's Poisson_reconstruction_function refines
// its own triangulation and meshes with Surface_mesh_default_triangulation_3, whose handles compare by
// address, and neither type can be swapped for a time-stamped one through the free function used here;
// two runs of results/meshes gave 2004 vs 2142 faces on one map (7%), 0.1-1% on most. The advancing
// front meshers are deterministic (deterministic_afsr.hpp); making this one so means driving
// Poisson_reconstruction_function and make_surface_mesh with time-stamped triangulation types.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/meshing/surface_mesh.hpp"

namespace rgbd::blocks {

struct PoissonReconstruction {
  struct Setting {
    double sm_angle = 20.0;           ///< deg, minimum facet angle (CGAL default)
    double sm_radius = 30.0;          ///< Delaunay ball radius bound, x average spacing (CGAL default)
    double sm_distance = 0.375;       ///< centre-centre distance bound, x average spacing (CGAL default)
    unsigned spacing_neighbours = 6;  ///< k for the average spacing (CGAL's Poisson example)
    double trim = 3.0;                ///< drop faces with a vertex farther than trim x spacing from every input point
    uint64_t seed = 1;                ///< CGAL's surface mesher seeds its initial points from CGAL's default generator
  };
  Setting setting;

  /// normals[i] belongs to points[i]. Fewer than spacing_neighbours + 1 points, a solver failure or an
  /// empty surface: std::runtime_error / std::invalid_argument naming the cause.
  SurfaceMesh reconstruct(const std::vector<ColoredPoint>& points, const std::vector<Eigen::Vector3f>& normals) const;
};

}  // namespace rgbd::blocks
