#include "algorithms/blocks/meshing/face_orientation.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include <Eigen/Geometry>

namespace rgbd::blocks {
namespace {

uint64_t edge_key(uint32_t a, uint32_t b) { return a < b ? (uint64_t(a) << 32) | b : (uint64_t(b) << 32) | a; }

/// Whether triangle t runs along a -> b (rather than b -> a).
bool runs_along(const Triangle& t, uint32_t a, uint32_t b) {
  for (int k = 0; k < 3; ++k)
    if (t.v[k] == a && t.v[(k + 1) % 3] == b) return true;
  return false;
}

void flip(Triangle& t) { std::swap(t.v[1], t.v[2]); }

}  // namespace

void orient_faces(SurfaceMesh& mesh, const std::vector<Eigen::Vector3f>& viewpoints) {
  if (!viewpoints.empty() && viewpoints.size() != mesh.vertices.size())
    throw std::invalid_argument("orient_faces: " + std::to_string(viewpoints.size()) + " viewpoints for " +
                                std::to_string(mesh.vertices.size()) + " vertices");
  auto& faces = mesh.faces;
  // Forget the incoming orientation and order, so that nothing below depends on them.
  for (auto& f : faces) std::sort(f.v.begin(), f.v.end());
  std::sort(faces.begin(), faces.end(), [](const Triangle& a, const Triangle& b) { return a.v < b.v; });
  std::unordered_map<uint64_t, std::vector<uint32_t>> edge_faces;
  for (uint32_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) edge_faces[edge_key(faces[i].v[k], faces[i].v[(k + 1) % 3])].push_back(i);

  auto position = [&](uint32_t v) -> Eigen::Vector3d { return mesh.vertices[v].xyz.cast<double>(); };
  std::vector<bool> seen(faces.size(), false);
  std::vector<uint32_t> component;
  for (uint32_t germ = 0; germ < faces.size(); ++germ) {
    if (seen[germ]) continue;
    // Breadth first from the lowest unvisited face; a neighbour across a manifold edge must run along
    // that edge the other way.
    component.assign(1, germ);
    seen[germ] = true;
    for (size_t head = 0; head < component.size(); ++head) {
      const Triangle t = faces[component[head]];
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = t.v[k], b = t.v[(k + 1) % 3];
        const auto& shared = edge_faces.at(edge_key(a, b));
        if (shared.size() != 2) continue;
        const uint32_t n = shared[0] == component[head] ? shared[1] : shared[0];
        if (seen[n]) continue;
        if (runs_along(faces[n], a, b)) flip(faces[n]);
        seen[n] = true;
        component.push_back(n);
      }
    }
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double area2 = 0;
    for (uint32_t i : component) {
      const auto& f = faces[i];
      const Eigen::Vector3d n = (position(f.v[1]) - position(f.v[0])).cross(position(f.v[2]) - position(f.v[0]));
      centroid += n.norm() * (position(f.v[0]) + position(f.v[1]) + position(f.v[2])) / 3.0;
      area2 += n.norm();
    }
    if (area2 > 0) centroid /= area2;
    // Area-weighted vote: n (|n| = twice the area) against the unit direction to the face's cameras or
    // from the component's centroid.
    double vote = 0;
    for (uint32_t i : component) {
      const auto& f = faces[i];
      const Eigen::Vector3d p0 = position(f.v[0]), p1 = position(f.v[1]), p2 = position(f.v[2]);
      const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0), c = (p0 + p1 + p2) / 3.0;
      Eigen::Vector3d towards = c - centroid;
      if (!viewpoints.empty())
        towards = (viewpoints[f.v[0]].cast<double>() + viewpoints[f.v[1]].cast<double>() +
                   viewpoints[f.v[2]].cast<double>()) /
                      3.0 -
                  c;
      if (towards.norm() > 0) vote += n.dot(towards.normalized());
    }
    if (vote < 0)
      for (uint32_t i : component) flip(faces[i]);
  }
}

}  // namespace rgbd::blocks
