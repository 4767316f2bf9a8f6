#include "algorithms/blocks/mapping/greedy_triangulation.hpp"

#include <cmath>

#include <pcl/common/io.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>

namespace rgbd::blocks {

std::vector<Triangle> GreedyTriangulation::triangulate(const std::vector<ColoredPoint>& points) const {
  std::vector<Triangle> out;
  if (points.size() < 3) return out;
  pcl::PointCloud<pcl::PointXYZ>::Ptr xyz(new pcl::PointCloud<pcl::PointXYZ>);
  xyz->reserve(points.size());
  for (const auto& p : points) xyz->push_back(pcl::PointXYZ(p.xyz.x(), p.xyz.y(), p.xyz.z()));
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;  // single-threaded: deterministic
  pcl::PointCloud<pcl::Normal> normals;
  ne.setInputCloud(xyz);
  ne.setSearchMethod(tree);
  ne.setRadiusSearch(setting.normal_radius);
  ne.compute(normals);
  // Points whose neighbourhood gave no normal cannot be projected; they stay as isolated vertices so
  // the indices still refer to `points`.
  pcl::PointCloud<pcl::PointNormal>::Ptr with_normals(new pcl::PointCloud<pcl::PointNormal>);
  pcl::concatenateFields(*xyz, normals, *with_normals);
  for (auto& p : *with_normals)
    if (!std::isfinite(p.normal_x)) p.normal_x = 0, p.normal_y = 0, p.normal_z = 1;
  pcl::search::KdTree<pcl::PointNormal>::Ptr tree2(new pcl::search::KdTree<pcl::PointNormal>);
  tree2->setInputCloud(with_normals);
  pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
  gp3.setSearchRadius(setting.search_radius);
  gp3.setMu(setting.mu);
  gp3.setMaximumNearestNeighbors(setting.max_neighbours);
  gp3.setMaximumSurfaceAngle(M_PI / 4);  // PCL tutorial values: 45 deg between normals,
  gp3.setMinimumAngle(M_PI / 18);        // triangle angles between 10 and 120 deg
  gp3.setMaximumAngle(2 * M_PI / 3);
  gp3.setNormalConsistency(false);
  gp3.setInputCloud(with_normals);
  gp3.setSearchMethod(tree2);
  std::vector<pcl::Vertices> polygons;
  gp3.reconstruct(polygons);
  out.reserve(polygons.size());
  for (const auto& poly : polygons)
    if (poly.vertices.size() == 3)
      out.push_back({{uint32_t(poly.vertices[0]), uint32_t(poly.vertices[1]), uint32_t(poly.vertices[2])}});
  return out;
}

}  // namespace rgbd::blocks
