#include "algorithms/blocks/meshing/poisson.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include <boost/iterator/counting_iterator.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Random.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/property_map.h>

namespace rgbd::blocks {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

/// Nearest input point of a query, by index (colours and trimming).
class NearestPoint {
 public:
  explicit NearestPoint(const std::vector<Point>& points)
      : map_(points.data()),
        tree_(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(points.size()),
              Tree::Splitter(), Traits(map_)) {}
  /// (index, squared distance)
  std::pair<std::size_t, double> operator()(const Point& q) const {
    Search search(tree_, q, 1, 0, true, Search::Distance(map_));
    return {search.begin()->first, search.begin()->second};
  }

 private:
  using Map = CGAL::Pointer_property_map<Point>::const_type;
  using Traits = CGAL::Search_traits_adapter<std::size_t, Map, CGAL::Search_traits_3<Kernel>>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using Tree = Search::Tree;
  Map map_;
  Tree tree_;
};

}  // namespace

SurfaceMesh PoissonReconstruction::reconstruct(const std::vector<ColoredPoint>& points,
                                               const std::vector<Eigen::Vector3f>& normals) const {
  using PointNormal = std::pair<Point, Kernel::Vector_3>;
  if (points.size() <= setting.spacing_neighbours)
    throw std::invalid_argument("poisson: " + std::to_string(points.size()) + " point(s), need more than " +
                                std::to_string(setting.spacing_neighbours));
  if (normals.size() != points.size()) throw std::invalid_argument("poisson: one normal per point expected");
  std::vector<PointNormal> pn;
  std::vector<Point> pts;
  pn.reserve(points.size());
  pts.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    pts.emplace_back(points[i].xyz.x(), points[i].xyz.y(), points[i].xyz.z());
    pn.emplace_back(pts.back(), Kernel::Vector_3(normals[i].x(), normals[i].y(), normals[i].z()));
  }
  const double spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(pts, setting.spacing_neighbours);
  CGAL::get_default_random() = CGAL::Random(static_cast<unsigned>(setting.seed));  // same mesh on every call
  CGAL::Surface_mesh<Point> out;
  if (!CGAL::poisson_surface_reconstruction_delaunay(pn.begin(), pn.end(),
                                                     CGAL::First_of_pair_property_map<PointNormal>(),
                                                     CGAL::Second_of_pair_property_map<PointNormal>(), out, spacing,
                                                     setting.sm_angle, setting.sm_radius, setting.sm_distance))
    throw std::runtime_error("poisson: the implicit function could not be solved or its surface is empty");

  const NearestPoint nearest(pts);
  const double keep_sq = (setting.trim * spacing) * (setting.trim * spacing);
  SurfaceMesh mesh;
  std::vector<bool> near_data;
  for (auto v : out.vertices()) {
    const auto [i, d2] = nearest(out.point(v));
    const auto& p = out.point(v);
    mesh.vertices.push_back(
        {Eigen::Vector3f(float(p.x()), float(p.y()), float(p.z())), points[i].r, points[i].g, points[i].b});
    near_data.push_back(d2 <= keep_sq);
  }
  for (auto f : out.faces()) {
    Triangle t;
    int k = 0;
    bool keep = true;
    for (auto v : CGAL::vertices_around_face(out.halfedge(f), out)) {
      if (k < 3) t.v[k] = uint32_t(v.idx());
      ++k;
      keep = keep && near_data[v.idx()];
    }
    if (keep && k == 3) mesh.faces.push_back(t);
  }
  if (mesh.faces.empty()) throw std::runtime_error("poisson: no face of the surface lies near the points");
  return canonical(compact(mesh));
}

}  // namespace rgbd::blocks
