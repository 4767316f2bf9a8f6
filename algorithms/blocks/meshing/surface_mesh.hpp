#pragma once
// The mesh every surface reconstruction block returns: coloured vertices and triangles indexing them
// (the layout write_ply_mesh writes). Reconstructions that interpolate the points (advancing front,
// scale space) keep the input points as vertices; Poisson creates new ones and colours them from the
// nearest input point.
#include <vector>

#include "harness/io/ply_writer.hpp"

namespace rgbd::blocks {

struct SurfaceMesh {
  std::vector<ColoredPoint> vertices;
  std::vector<Triangle> faces;
};

/// Drops vertices no face uses and renumbers the faces (interpolating reconstructions leave isolated
/// input points out of the surface; they would count as mesh vertices otherwise).
SurfaceMesh compact(const SurfaceMesh& mesh);

/// The same surface in a canonical order: vertices sorted by position, each triangle rotated (orientation
/// kept) to start at its lowest index, triangles sorted. CGAL hands out facets in the order of its
/// handles' addresses, which changes with the process's allocation history; the canonical order makes
/// the written mesh depend on the surface alone.
SurfaceMesh canonical(const SurfaceMesh& mesh);

}  // namespace rgbd::blocks
