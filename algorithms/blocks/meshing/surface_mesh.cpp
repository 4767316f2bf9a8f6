#include "algorithms/blocks/meshing/surface_mesh.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <tuple>

namespace rgbd::blocks {

SurfaceMesh compact(const SurfaceMesh& mesh) {
  constexpr uint32_t kUnused = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> renumber(mesh.vertices.size(), kUnused);
  SurfaceMesh out;
  out.faces.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) {
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      uint32_t& id = renumber.at(f.v[k]);
      if (id == kUnused) {
        id = uint32_t(out.vertices.size());
        out.vertices.push_back(mesh.vertices[f.v[k]]);
      }
      t.v[k] = id;
    }
    out.faces.push_back(t);
  }
  return out;
}

SurfaceMesh canonical(const SurfaceMesh& mesh) {
  std::vector<uint32_t> order(mesh.vertices.size());
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](uint32_t i) {
    const auto& v = mesh.vertices[i];
    return std::make_tuple(v.xyz.x(), v.xyz.y(), v.xyz.z(), v.r, v.g, v.b);
  };
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
  std::vector<uint32_t> rank(order.size());
  SurfaceMesh out;
  out.vertices.reserve(order.size());
  for (uint32_t r = 0; r < order.size(); ++r) {
    rank[order[r]] = r;
    out.vertices.push_back(mesh.vertices[order[r]]);
  }
  out.faces.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) {
    Triangle t{{rank.at(f.v[0]), rank.at(f.v[1]), rank.at(f.v[2])}};
    std::rotate(t.v.begin(), std::min_element(t.v.begin(), t.v.end()), t.v.end());  // orientation kept
    out.faces.push_back(t);
  }
  std::sort(out.faces.begin(), out.faces.end(), [](const Triangle& a, const Triangle& b) { return a.v < b.v; });
  return out;
}

}  // namespace rgbd::blocks
