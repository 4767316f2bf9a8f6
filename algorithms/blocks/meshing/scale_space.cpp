#include "algorithms/blocks/meshing/scale_space.hpp"

#include <stdexcept>
#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Scale_space_reconstruction_3/Jet_smoother.h>
#include <CGAL/Scale_space_surface_reconstruction_3.h>

#include "algorithms/blocks/meshing/deterministic_afsr.hpp"
#include "algorithms/blocks/meshing/face_orientation.hpp"

namespace rgbd::blocks {
namespace {

/// The scale-space mesher (CGAL's Mesher concept): advancing front over the smoothed points, with the
/// allocator-independent tie break that CGAL's own Advancing_front_mesher lacks (deterministic_afsr.hpp).
struct DeterministicAdvancingFrontMesher {
  double max_edge;
  template <typename PointIterator, typename FacetOutput>
  void operator()(PointIterator begin, PointIterator end, FacetOutput out) const {
    const std::vector<afsr::Kernel::Point_3> pts(begin, end);
    for (const auto& f : afsr::facets(pts, max_edge, 5.0, 0.52)) *out++ = f;  // CGAL's mesher defaults
  }
};

}  // namespace

SurfaceMesh ScaleSpace::reconstruct(const std::vector<ColoredPoint>& points,
                                    const std::vector<Eigen::Vector3f>& viewpoints) const {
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
  reconstruction.increase_scale(
      setting.iterations,
      CGAL::Scale_space_reconstruction_3::Jet_smoother<Kernel, CGAL::Sequential_tag>(setting.neighbours));
  reconstruction.reconstruct_surface(DeterministicAdvancingFrontMesher{setting.max_edge});
  SurfaceMesh mesh{points, {}};  // facets index the input order, so the original points serve as vertices
  for (auto it = reconstruction.facets_begin(); it != reconstruction.facets_end(); ++it)
    mesh.faces.push_back({{uint32_t((*it)[0]), uint32_t((*it)[1]), uint32_t((*it)[2])}});
  orient_faces(mesh, viewpoints);  // CGAL's orientation is arbitrary per process state
  return canonical(compact(mesh));
}

}  // namespace rgbd::blocks
