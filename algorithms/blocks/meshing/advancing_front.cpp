#include "algorithms/blocks/meshing/advancing_front.hpp"

#include <stdexcept>
#include <string>

#include "algorithms/blocks/meshing/deterministic_afsr.hpp"
#include "algorithms/blocks/meshing/face_orientation.hpp"

namespace rgbd::blocks {

SurfaceMesh AdvancingFront::reconstruct(const std::vector<ColoredPoint>& points,
                                        const std::vector<Eigen::Vector3f>& viewpoints) const {
  if (points.size() < 3)
    throw std::invalid_argument("advancing front: " + std::to_string(points.size()) + " point(s), need at least 3");
  std::vector<afsr::Kernel::Point_3> pts;
  pts.reserve(points.size());
  for (const auto& p : points) pts.emplace_back(p.xyz.x(), p.xyz.y(), p.xyz.z());
  SurfaceMesh mesh{points, {}};
  for (const auto& f : afsr::facets(pts, setting.max_edge, setting.radius_ratio_bound, setting.beta))
    mesh.faces.push_back({{uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2])}});
  orient_faces(mesh, viewpoints);  // CGAL's orientation is arbitrary per process state
  return canonical(compact(mesh));
}

}  // namespace rgbd::blocks
