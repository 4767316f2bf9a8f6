#include "algorithms/blocks/meshing/oriented_normals.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/property_map.h>

namespace rgbd::blocks {

std::vector<Eigen::Vector3f> viewpoints_for(const std::vector<ColoredPoint>& points, const std::vector<Pose>& cameras,
                                            const ViewFrustum& frustum) {
  if (cameras.empty()) throw std::invalid_argument("viewpoints: no camera poses to orient normals towards");
  const double tx = std::tan(frustum.half_fov_x_deg * M_PI / 180), ty = std::tan(frustum.half_fov_y_deg * M_PI / 180);
  std::vector<Eigen::Matrix4f> world_to_camera;
  for (const auto& c : cameras) world_to_camera.push_back(c.inverse().matrix().cast<float>());
  std::vector<Eigen::Vector3f> out(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i].xyz;
    float best_seen = std::numeric_limits<float>::infinity(), best_any = best_seen;
    Eigen::Vector3f seen = Eigen::Vector3f::Zero(), any = seen;
    for (size_t c = 0; c < cameras.size(); ++c) {
      const Eigen::Vector3f centre = cameras[c].translation().cast<float>();
      const float d = (p - centre).squaredNorm();
      if (d < best_any) best_any = d, any = centre;
      const Eigen::Vector3f q = (world_to_camera[c] * p.homogeneous()).head<3>();
      const bool inside =
          q.z() > 0 && q.z() <= frustum.max_depth && std::abs(q.x()) <= tx * q.z() && std::abs(q.y()) <= ty * q.z();
      if (inside && d < best_seen) best_seen = d, seen = centre;
    }
    out[i] = std::isfinite(best_seen) ? seen : any;
  }
  return out;
}

std::vector<Eigen::Vector3f> JetNormals::estimate(const std::vector<ColoredPoint>& points,
                                                  const std::vector<Eigen::Vector3f>& viewpoints) const {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using PointNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
  if (points.size() <= setting.neighbours)
    throw std::invalid_argument("jet normals: " + std::to_string(points.size()) + " points, need more than " +
                                std::to_string(setting.neighbours) + " neighbours");
  if (viewpoints.size() != points.size()) throw std::invalid_argument("jet normals: one viewpoint per point expected");
  std::vector<PointNormal> pn;
  pn.reserve(points.size());
  for (const auto& p : points)
    pn.emplace_back(Kernel::Point_3(p.xyz.x(), p.xyz.y(), p.xyz.z()), Kernel::Vector_3(0, 0, 0));
  // Sequential: the runner owns the parallelism, and the result must not depend on the thread count.
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(
      pn, setting.neighbours,
      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointNormal>())
          .normal_map(CGAL::Second_of_pair_property_map<PointNormal>()));
  std::vector<Eigen::Vector3f> normals(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& v = pn[i].second;
    Eigen::Vector3f n(float(v.x()), float(v.y()), float(v.z()));
    n.normalize();
    if (n.dot(viewpoints[i] - points[i].xyz) < 0) n = -n;  // face the camera that saw the point
    normals[i] = n;
  }
  return normals;
}

}  // namespace rgbd::blocks
