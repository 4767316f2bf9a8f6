#include "algorithms/blocks/meshing/mesh_stats.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <unordered_map>

#include <Eigen/Geometry>  // cross(): declared by Eigen/Core, defined here (it once resolved from a PCL library)

#include "harness/metrics/stats.hpp"

namespace rgbd::blocks {
namespace {

uint64_t edge_key(uint32_t a, uint32_t b) { return a < b ? (uint64_t(a) << 32) | b : (uint64_t(b) << 32) | a; }

Eigen::Vector3d corner(const SurfaceMesh& m, const Triangle& t, int k) { return m.vertices[t.v[k]].xyz.cast<double>(); }

double area(const SurfaceMesh& m, const Triangle& t) {
  return 0.5 * (corner(m, t, 1) - corner(m, t, 0)).cross(corner(m, t, 2) - corner(m, t, 0)).norm();
}

/// Union-find over faces.
struct Components {
  std::vector<size_t> parent;
  explicit Components(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), size_t(0)); }
  size_t find(size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(size_t a, size_t b) { parent[find(a)] = find(b); }
};

}  // namespace

MeshStats mesh_stats(const SurfaceMesh& mesh) {
  MeshStats s;
  s.vertices = mesh.vertices.size();
  s.faces = mesh.faces.size();
  std::unordered_map<uint64_t, std::pair<size_t, size_t>> edges;  // edge -> (faces, first face)
  Components comp(mesh.faces.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    s.area_m2 += area(mesh, t);
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = edges.try_emplace(edge_key(t.v[k], t.v[(k + 1) % 3]), 0, f);
      if (!inserted) comp.join(f, it->second.second);
      ++it->second.first;
    }
  }
  for (const auto& [key, e] : edges) {
    s.boundary_edges += e.first == 1;
    s.non_manifold_edges += e.first >= 3;
  }
  for (size_t f = 0; f < mesh.faces.size(); ++f) s.components += comp.find(f) == f;
  return s;
}

std::vector<Eigen::Vector3d> sample_surface(const SurfaceMesh& mesh, size_t n, uint64_t seed) {
  std::vector<Eigen::Vector3d> out;
  if (mesh.faces.empty() || n == 0) return out;
  std::vector<double> cumulative(mesh.faces.size());
  double total = 0;
  for (size_t f = 0; f < mesh.faces.size(); ++f) cumulative[f] = total += area(mesh, mesh.faces[f]);
  if (!(total > 0)) return out;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const double a = u01(rng) * total;
    const size_t f = std::min(size_t(std::upper_bound(cumulative.begin(), cumulative.end(), a) - cumulative.begin()),
                              mesh.faces.size() - 1);
    double r1 = u01(rng), r2 = u01(rng);
    if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;  // fold the square onto the triangle
    const auto& t = mesh.faces[f];
    out.push_back(corner(mesh, t, 0) + r1 * (corner(mesh, t, 1) - corner(mesh, t, 0)) +
                  r2 * (corner(mesh, t, 2) - corner(mesh, t, 0)));
  }
  return out;
}

SurfaceDistance surface_distance(const std::vector<Eigen::Vector3d>& samples,
                                 const std::function<double(const Eigen::Vector3d&)>& distance) {
  std::vector<double> d;
  d.reserve(samples.size());
  for (const auto& p : samples) d.push_back(distance(p));
  SurfaceDistance r;
  r.samples = d.size();
  if (d.empty()) return r;
  const ErrorStats s = summarize(d);
  r.mean_m = s.mean;
  r.rms_m = s.rmse;
  r.p95_m = quantile(d, 0.95);
  return r;
}

}  // namespace rgbd::blocks
