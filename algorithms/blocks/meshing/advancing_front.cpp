#include "algorithms/blocks/meshing/advancing_front.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>

namespace rgbd::blocks {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// CGAL's priority hook: the default plausibility (smallest Delaunay sphere radius) for triangles whose
/// edges are all at most max_edge, infinity (never chosen) for longer ones.
struct MaxEdgePriority {
  double max_edge_sq;
  template <typename Afsr, typename CellHandle>
  double operator()(const Afsr& afsr, CellHandle& cell, const int& facet) const {
    // The facet opposite vertex `facet` of the cell has the cell's three other vertices.
    const auto& a = cell->vertex((facet + 1) % 4)->point();
    const auto& b = cell->vertex((facet + 2) % 4)->point();
    const auto& c = cell->vertex((facet + 3) % 4)->point();
    if (CGAL::squared_distance(a, b) > max_edge_sq || CGAL::squared_distance(b, c) > max_edge_sq ||
        CGAL::squared_distance(c, a) > max_edge_sq)
      return afsr.infinity();
    return afsr.smallest_radius_delaunay_sphere(cell, facet);
  }
};

}  // namespace

SurfaceMesh AdvancingFront::reconstruct(const std::vector<ColoredPoint>& points) const {
  if (points.size() < 3)
    throw std::invalid_argument("advancing front: " + std::to_string(points.size()) + " point(s), need at least 3");
  std::vector<Kernel::Point_3> pts;
  pts.reserve(points.size());
  for (const auto& p : points) pts.emplace_back(p.xyz.x(), p.xyz.y(), p.xyz.z());
  // Reseeded per call: otherwise the triangulation, hence the mesh, depends on what ran before.
  CGAL::get_default_random() = CGAL::Random(static_cast<unsigned>(setting.seed));
  std::vector<std::array<std::size_t, 3>> facets;
  CGAL::advancing_front_surface_reconstruction(pts.begin(), pts.end(), std::back_inserter(facets),
                                               MaxEdgePriority{setting.max_edge * setting.max_edge},
                                               setting.radius_ratio_bound, setting.beta);
  SurfaceMesh mesh{points, {}};
  mesh.faces.reserve(facets.size());
  for (const auto& f : facets) mesh.faces.push_back({{uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2])}});
  return canonical(compact(mesh));
}

}  // namespace rgbd::blocks
