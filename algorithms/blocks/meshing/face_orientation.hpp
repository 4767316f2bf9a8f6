#pragma once
// Which side of an interpolating mesh is its front. CGAL's advancing front hands back each component
// consistently oriented, but which of the two orientations depends on the container order of its 2D
// faces, which changes with the process's allocation history: the same cloud meshed twice in one
// process came back inside out once in five calls (tests/test_meshing.cpp). Here the orientation is
// decided from the surface alone: propagated over manifold edges from the lowest face, then each
// component turned to face the cameras that saw its points (or, without cameras, away from its centroid,
// which is outward for a closed object).
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/meshing/surface_mesh.hpp"

namespace rgbd::blocks {

/// Reorients mesh.faces in place; the triangles themselves are kept. `viewpoints`: one per vertex (the
/// camera that saw it, as viewpoints_for() gives), or empty. A component is flipped when its area-weighted
/// normals point away from the viewpoints (away from the centroid's outside) on balance. Components meet
/// only at non-manifold edges (three or more faces) or vertices; orientation does not cross those.
/// viewpoints of another size than the vertices: std::invalid_argument.
void orient_faces(SurfaceMesh& mesh, const std::vector<Eigen::Vector3f>& viewpoints);

}  // namespace rgbd::blocks
