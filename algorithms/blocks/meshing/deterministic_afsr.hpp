#pragma once
// CGAL 5.5's advancing front reconstruction (Cohen-Steiner & Da 2004), made independent of heap addresses.
// Internal to algorithms/blocks/meshing: advancing_front.cpp and scale_space.cpp (its mesher) include it.
//
// Why: two things in CGAL follow heap addresses, and with them which triangles close the front:
// - the front's candidate edges are a std::set<std::pair<criteria, IO_edge_type*>>, so candidates of equal
//   plausibility (common: a grid's squares have equal Delaunay radii, and on a fused TUM map 3 candidates
//   shared one value in places) are taken in the order of their std::list nodes' addresses. Here they are
//   ordered by the input indices of the candidate's in-facet vertices. The std::less specialisation that
//   does it is legal because the key holds a program-defined type (TimeStamped, below). The pointer stays
//   as the last key, so two entries are equivalent exactly when they were before, and CGAL's erase-by-key
//   finds what it found before;
// - the clean-up removes vertices from the triangulation, and the hole filling walks std::maps keyed by
//   handles. Time-stamped bases (below) make handles compare by creation order.
// Measured: a grid-sampled cube and a fused fr1/xyz map (30k points), each meshed after different heap
// histories, gave up to 175 resp. 51 different triangles with either measure alone, none with both.
// The orientation CGAL gives the result has the same problem; face_orientation.hpp decides it instead.
#include <array>
#include <cstddef>
#include <functional>
#include <tuple>
#include <utility>
#include <vector>

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_3.h>

namespace rgbd::blocks::afsr {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// CGAL's time stamps (Time_stamper.h, the mechanism that makes Mesh_3 deterministic): a handle with a
/// Has_timestamp tag compares and hashes by creation order instead of address. The advancing front's
/// clean-up removes vertices from the triangulation (T.remove), whose hole filling walks std::maps keyed
/// by handles; by address, the new cells' order, and every later loop over cells, depended on the heap.
/// It wraps a vertex or a cell base; it is also the program-defined type that makes std::less below legal.
template <class Base>
struct TimeStamped : Base {
  template <class Tds2>
  struct Rebind_TDS {
    using Other = TimeStamped<typename Base::template Rebind_TDS<Tds2>::Other>;
  };
  using Base::Base;
  using Has_timestamp = CGAL::Tag_true;
  std::size_t time_stamp() const { return time_stamp_; }
  void set_time_stamp(const std::size_t& ts) { time_stamp_ = ts; }
  std::size_t time_stamp_ = std::size_t(-1);
};

using VertexBase =
    CGAL::Advancing_front_surface_reconstruction_vertex_base_3<Kernel,
                                                               TimeStamped<CGAL::Triangulation_vertex_base_3<Kernel>>>;
using CellBase =
    CGAL::Advancing_front_surface_reconstruction_cell_base_3<Kernel,
                                                             TimeStamped<CGAL::Triangulation_cell_base_3<Kernel>>>;
using Triangulation =
    CGAL::Delaunay_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<VertexBase, CellBase>>;
using IOEdge = Triangulation::Vertex::IO_edge_type;

/// Input indices of the three vertices of a front edge's in-facet: its two edge vertices, then the third.
inline std::array<std::size_t, 3> in_facet_ids(const IOEdge& e) {
  const auto& edge = e.first.first;  // (cell, i1, i2)
  const int facet = e.first.second;  // the facet opposite this vertex index of the cell
  const int third = 6 - facet - edge.second - edge.third;
  return {edge.first->vertex(edge.second)->id(), edge.first->vertex(edge.third)->id(), edge.first->vertex(third)->id()};
}

/// CGAL's default plausibility (smallest empty Delaunay sphere radius, paper sec. 4.1) for triangles whose
/// edges are all at most max_edge; infinity (never chosen) for longer ones, so holes stay holes.
struct MaxEdgePriority {
  double max_edge;  ///< m; 0: no bound
  template <typename Afsr, typename CellHandle>
  double operator()(const Afsr& reconstruction, CellHandle& cell, const int& facet) const {
    if (max_edge > 0) {
      const double bound_sq = max_edge * max_edge;
      const auto& a = cell->vertex((facet + 1) % 4)->point();
      const auto& b = cell->vertex((facet + 2) % 4)->point();
      const auto& c = cell->vertex((facet + 3) % 4)->point();
      if (CGAL::squared_distance(a, b) > bound_sq || CGAL::squared_distance(b, c) > bound_sq ||
          CGAL::squared_distance(c, a) > bound_sq)
        return reconstruction.infinity();
    }
    return reconstruction.smallest_radius_delaunay_sphere(cell, facet);
  }
};

}  // namespace rgbd::blocks::afsr

/// The front's order (see the top of this file): plausibility, then the in-facet's input indices, then CGAL's
/// own pointer order, which is now reached only by two entries of the same edge.
template <>
struct std::less<std::pair<double, rgbd::blocks::afsr::IOEdge*>> {
  bool operator()(const std::pair<double, rgbd::blocks::afsr::IOEdge*>& a,
                  const std::pair<double, rgbd::blocks::afsr::IOEdge*>& b) const {
    if (a.first != b.first) return a.first < b.first;
    if (a.second == b.second) return false;
    const auto ka = rgbd::blocks::afsr::in_facet_ids(*a.second), kb = rgbd::blocks::afsr::in_facet_ids(*b.second);
    if (ka != kb) return ka < kb;
    return std::less<rgbd::blocks::afsr::IOEdge*>()(a.second, b.second);
  }
};

// Defined after the specialisation above: CGAL's class is instantiated here, and must see it.
namespace rgbd::blocks::afsr {

/// Facets of the advancing front surface over `points`, as triples of indices into `points`.
inline std::vector<std::array<std::size_t, 3>> facets(const std::vector<Kernel::Point_3>& points, double max_edge,
                                                      double radius_ratio_bound, double beta) {
  std::vector<std::pair<Kernel::Point_3, std::size_t>> indexed;
  indexed.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) indexed.emplace_back(points[i], i);
  Triangulation triangulation(indexed.begin(), indexed.end());
  CGAL::Advancing_front_surface_reconstruction<Triangulation, MaxEdgePriority> reconstruction(
      triangulation, MaxEdgePriority{max_edge});
  reconstruction.run(radius_ratio_bound, beta);
  std::vector<std::array<std::size_t, 3>> out;
  CGAL::write_triple_indices(std::back_inserter(out), reconstruction);
  return out;
}

}  // namespace rgbd::blocks::afsr
