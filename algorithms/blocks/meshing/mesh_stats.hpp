#pragma once
// What the mesh report says about a surface: its size, how open it is (boundary edges), how torn
// (non-manifold edges, connected components), its area, and, where the true surface is known, how far
// the mesh lies from it (points sampled uniformly over the mesh's area).
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/meshing/surface_mesh.hpp"

namespace rgbd::blocks {

struct MeshStats {
  size_t vertices = 0, faces = 0;
  size_t boundary_edges = 0;      ///< edges of exactly one face
  size_t non_manifold_edges = 0;  ///< edges of three or more faces
  size_t components = 0;          ///< face sets connected through shared edges
  double area_m2 = 0;
};

/// Counted on the triangle list itself (edge -> face count), so that polygon soups which CGAL's
/// halfedge structures would reject (non-manifold edges) are measured rather than refused.
MeshStats mesh_stats(const SurfaceMesh& mesh);

/// n points uniformly distributed over the mesh's area (triangle chosen by area, then uniform
/// barycentric coordinates), reproducible from the seed. Empty mesh: empty result.
std::vector<Eigen::Vector3d> sample_surface(const SurfaceMesh& mesh, size_t n, uint64_t seed);

struct SurfaceDistance {
  size_t samples = 0;
  double mean_m = 0, rms_m = 0, p95_m = 0;
};

/// Distances of the surface samples to a reference surface given as a point-to-surface distance.
SurfaceDistance surface_distance(const std::vector<Eigen::Vector3d>& samples,
                                 const std::function<double(const Eigen::Vector3d&)>& distance);

}  // namespace rgbd::blocks
