#include "algorithms/blocks/meshing/scale_space.hpp"

#include <stdexcept>
#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Scale_space_reconstruction_3/Advancing_front_mesher.h>
#include <CGAL/Scale_space_reconstruction_3/Jet_smoother.h>
#include <CGAL/Scale_space_surface_reconstruction_3.h>

namespace rgbd::blocks {

SurfaceMesh ScaleSpace::reconstruct(const std::vector<ColoredPoint>& points) const {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Reconstruction = CGAL::Scale_space_surface_reconstruction_3<Kernel>;
  if (points.size() <= setting.neighbours)
    throw std::invalid_argument("scale space: " + std::to_string(points.size()) + " point(s), need more than " +
                                std::to_string(setting.neighbours));
  std::vector<Kernel::Point_3> pts;
  pts.reserve(points.size());
  for (const auto& p : points) pts.emplace_back(p.xyz.x(), p.xyz.y(), p.xyz.z());
  // Reseeded per call: otherwise the triangulation, hence the mesh, depends on what ran before.
  CGAL::get_default_random() = CGAL::Random(static_cast<unsigned>(setting.seed));
  Reconstruction reconstruction(pts.begin(), pts.end());
  // Sequential smoothing: the result must not depend on the thread count.
  reconstruction.increase_scale(setting.iterations,
                                CGAL::Scale_space_reconstruction_3::Jet_smoother<Kernel, CGAL::Sequential_tag>(setting.neighbours));
  reconstruction.reconstruct_surface(CGAL::Scale_space_reconstruction_3::Advancing_front_mesher<Kernel>(setting.max_edge));
  SurfaceMesh mesh{points, {}};  // facets index the input order, so the original points serve as vertices
  for (auto it = reconstruction.facets_begin(); it != reconstruction.facets_end(); ++it)
    mesh.faces.push_back({{uint32_t((*it)[0]), uint32_t((*it)[1]), uint32_t((*it)[2])}});
  return canonical(compact(mesh));
}

}  // namespace rgbd::blocks
