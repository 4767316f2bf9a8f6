// Surface meshing: each CGAL reconstruction closes a sampled sphere and box within a known
// distance of the true surface; mesh statistics and surface sampling against hand-counted cases; the
// synthetic scene's exact surface distance; normal orientation towards the cameras; bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "algorithms/blocks/meshing/advancing_front.hpp"
#include "algorithms/blocks/meshing/cloud_io.hpp"
#include "algorithms/blocks/meshing/face_orientation.hpp"
#include "algorithms/blocks/meshing/mesh_preview.hpp"
#include "algorithms/blocks/meshing/mesh_stats.hpp"
#include "algorithms/blocks/meshing/oriented_normals.hpp"
#include "algorithms/blocks/meshing/poisson.hpp"
#include "algorithms/blocks/meshing/scale_space.hpp"
#include "apps/analysis/mesh_results.hpp"
#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/synth/scene.hpp"
#include "tests/test_support.hpp"

namespace rgbd {
namespace {

using blocks::SurfaceMesh;

/// n points on a sphere of radius r (Fibonacci lattice: even spacing, no randomness).
std::vector<ColoredPoint> sphere(size_t n, double r) {
  std::vector<ColoredPoint> pts;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (size_t i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, rho = std::sqrt(1.0 - z * z), phi = golden * i;
    pts.push_back(
        {Eigen::Vector3f(float(r * rho * std::cos(phi)), float(r * rho * std::sin(phi)), float(r * z)), 200, 100, 50});
  }
  return pts;
}

/// Points on the six faces of the cube [0, a]^3, a grid with `per_side` points along each edge.
std::vector<ColoredPoint> cube(int per_side, double a) {
  std::vector<ColoredPoint> pts;
  const double h = a / (per_side - 1);
  for (int axis = 0; axis < 3; ++axis)
    for (double c : {0.0, a})
      for (int i = 0; i < per_side; ++i)
        for (int j = 0; j < per_side; ++j) {
          Eigen::Vector3d p;
          p[axis] = c;
          p[(axis + 1) % 3] = i * h;
          p[(axis + 2) % 3] = j * h;
          // Edges and corners are shared by faces: emit each point once.
          bool duplicate = false;
          for (int other = 0; other < axis; ++other)
            if (p[other] == 0.0 || p[other] == a) duplicate = true;
          if (!duplicate) pts.push_back({p.cast<float>(), 128, 128, 128});
        }
  return pts;
}

double sphere_distance(const Eigen::Vector3d& p, double r) { return std::abs(p.norm() - r); }

double cube_distance(const Eigen::Vector3d& p, double a) {
  const Eigen::Vector3d q = p.cwiseMax(Eigen::Vector3d::Zero()).cwiseMin(Eigen::Vector3d::Constant(a));
  if ((q - p).norm() > 0) return (q - p).norm();  // outside
  return std::min({p.x(), p.y(), p.z(), a - p.x(), a - p.y(), a - p.z()});
}

blocks::SurfaceDistance distance_to(const SurfaceMesh& m, const std::function<double(const Eigen::Vector3d&)>& d) {
  return blocks::surface_distance(blocks::sample_surface(m, 20000, 7), d);
}

/// Six times the signed volume the faces enclose: positive when they face outwards.
double signed_volume6(const SurfaceMesh& m) {
  double v = 0;
  for (const auto& f : m.faces) {
    const Eigen::Vector3d a = m.vertices[f.v[0]].xyz.cast<double>(), b = m.vertices[f.v[1]].xyz.cast<double>(),
                          c = m.vertices[f.v[2]].xyz.cast<double>();
    v += a.dot(b.cross(c));
  }
  return v;
}

TEST(Meshing, AdvancingFrontClosesASampledSphere) {
  const auto pts = sphere(3000, 0.5);
  const SurfaceMesh m = blocks::AdvancingFront{}.reconstruct(pts);
  const auto s = blocks::mesh_stats(m);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.non_manifold_edges, 0u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.vertices, pts.size());       // interpolates every point
  EXPECT_EQ(s.faces, 2 * pts.size() - 4);  // Euler: a closed genus-0 triangle mesh has F = 2V - 4
  EXPECT_NEAR(s.area_m2, 4 * M_PI * 0.25, 0.02);
  // 3000 points on a 0.5 m sphere are ~3.2 cm apart: triangles of circumradius rho ~1.9 cm, whose
  // planes sag rho^2 / 2r ~0.4 mm below the sphere at most.
  EXPECT_LT(distance_to(m, [](const Eigen::Vector3d& p) { return sphere_distance(p, 0.5); }).p95_m, 6e-4);
  EXPECT_EQ(m.vertices[0].r, 200);  // colours carried
}

TEST(Meshing, AdvancingFrontClosesACube) {
  const auto pts = cube(21, 0.4);
  const SurfaceMesh m = blocks::AdvancingFront{}.reconstruct(pts);
  const auto s = blocks::mesh_stats(m);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_NEAR(s.area_m2, 6 * 0.16, 0.01);
  EXPECT_LT(distance_to(m, [](const Eigen::Vector3d& p) { return cube_distance(p, 0.4); }).p95_m, 1e-3);
}

TEST(Meshing, ScaleSpaceClosesASampledSphere) {
  const SurfaceMesh m = blocks::ScaleSpace{}.reconstruct(sphere(3000, 0.5));
  const auto s = blocks::mesh_stats(m);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_LT(distance_to(m, [](const Eigen::Vector3d& p) { return sphere_distance(p, 0.5); }).p95_m, 6e-4);  // as above
}

TEST(Meshing, PoissonClosesASphereFromNormalsFacingOutsideViewpoints) {
  const auto pts = sphere(3000, 0.5);
  std::vector<Eigen::Vector3f> viewpoints;
  for (const auto& p : pts) viewpoints.push_back(3.f * p.xyz);  // a camera outside, looking at each point
  const auto normals = blocks::JetNormals{}.estimate(pts, viewpoints);
  for (size_t i = 0; i < pts.size(); ++i) ASSERT_GT(normals[i].dot(pts[i].xyz.normalized()), 0.99f) << i;
  const SurfaceMesh m = blocks::PoissonReconstruction{}.reconstruct(pts, normals);
  const auto s = blocks::mesh_stats(m);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_GT(s.vertices, 100u);
  const auto d = distance_to(m, [](const Eigen::Vector3d& p) { return sphere_distance(p, 0.5); });
  // The mesher's approximation bound is sm_distance (0.375) x the average spacing (~3.2 cm): 1.2 cm.
  EXPECT_LT(d.p95_m, 0.012);
  EXPECT_LT(d.mean_m, 0.006);
  EXPECT_EQ(m.vertices[0].g, 100);  // colour of the nearest input point
}

TEST(Meshing, ReconstructionDependsOnTheSurfaceNotOnTheProcessHistory) {
  // CGAL's advancing front returned this sphere inside out in one call of five, depending on what the
  // process had allocated before (CI failed on it, 2026-12); it also orders equal candidates by address.
  // orient_faces and deterministic_afsr.hpp take both from the surface instead: between calls, other
  // meshers and allocations of many sizes churn the heap, and the meshes stay identical face by face.
  auto pts = sphere(3000, 0.5);
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.f, 0.001f);
  for (auto& p : pts) p.xyz += Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
  auto expect_same = [](const SurfaceMesh& x, const SurfaceMesh& y) {
    ASSERT_EQ(x.faces.size(), y.faces.size());
    for (size_t i = 0; i < x.faces.size(); ++i) ASSERT_EQ(x.faces[i].v, y.faces[i].v) << i;
  };
  // A grid: squares of equal Delaunay radius tie by the thousand (~5% of its triangles changed with the
  // heap before deterministic_afsr.hpp).
  const auto grid = cube(15, 0.3);
  const auto a = blocks::AdvancingFront{}.reconstruct(pts);
  const auto s = blocks::ScaleSpace{}.reconstruct(pts);
  const auto g = blocks::AdvancingFront{}.reconstruct(grid);
  for (int round = 0; round < 6; ++round) {
    std::vector<std::vector<char>> churn;  // allocations of many sizes, some of them freed again
    for (int i = 0; i < 5000 * (round + 1); ++i) churn.emplace_back(size_t(16 + (i * 37 + round * 11) % 900));
    for (size_t i = round % 3; i < churn.size(); i += 2 + round % 3) churn[i] = {};
    if (round % 2) blocks::ScaleSpace{}.reconstruct(cube(15, 0.3));
    expect_same(a, blocks::AdvancingFront{}.reconstruct(pts));
    expect_same(g, blocks::AdvancingFront{}.reconstruct(grid));
    if (round < 2) expect_same(s, blocks::ScaleSpace{}.reconstruct(pts));
  }
  EXPECT_GT(signed_volume6(a), 0);
  EXPECT_GT(signed_volume6(s), 0);
}

TEST(FaceOrientation, TurnsAnInconsistentPatchTowardsItsCameraAndKeepsTheTriangles) {
  // A unit square in z = 0 as two triangles of opposite orientation, plus a separate triangle seen from below.
  SurfaceMesh m;
  for (auto p : {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(1, 1, 0), Eigen::Vector3f(0, 1, 0),
                 Eigen::Vector3f(3, 0, 0), Eigen::Vector3f(4, 0, 0), Eigen::Vector3f(3, 1, 0)})
    m.vertices.push_back({p, 0, 0, 0});
  m.faces = {{{0, 1, 2}}, {{0, 3, 2}}, {{4, 5, 6}}};
  std::vector<Eigen::Vector3f> viewpoints(7, Eigen::Vector3f(0.5f, 0.5f, 2.f));
  for (int i = 4; i < 7; ++i) viewpoints[i] = Eigen::Vector3f(3.3f, 0.3f, -1.f);
  blocks::orient_faces(m, viewpoints);
  ASSERT_EQ(m.faces.size(), 3u);
  auto normal_z = [&](const Triangle& f) {
    const Eigen::Vector3f a = m.vertices[f.v[0]].xyz, b = m.vertices[f.v[1]].xyz, c = m.vertices[f.v[2]].xyz;
    return (b - a).cross(c - a).z();
  };
  std::set<std::array<uint32_t, 3>> triangles;
  for (const auto& f : m.faces) {
    auto t = f.v;
    std::sort(t.begin(), t.end());
    triangles.insert(t);
    EXPECT_FLOAT_EQ(normal_z(f), t[0] >= 4 ? -1.f : 1.f) << t[0] << " " << t[1] << " " << t[2];
  }
  EXPECT_EQ(triangles, (std::set<std::array<uint32_t, 3>>{{0, 1, 2}, {0, 2, 3}, {4, 5, 6}}));
  // Without cameras, a closed tetrahedron given with every face inwards comes out facing outwards.
  SurfaceMesh tet;
  for (auto p :
       {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 1, 0), Eigen::Vector3f(0, 0, 1)})
    tet.vertices.push_back({p, 0, 0, 0});
  tet.faces = {{{0, 1, 2}}, {{0, 3, 1}}, {{0, 2, 3}}, {{1, 3, 2}}};  // outward would be 0 2 1, 0 1 3, ...
  EXPECT_LT(signed_volume6(tet), 0);
  blocks::orient_faces(tet, {});
  EXPECT_NEAR(signed_volume6(tet), 1.0, 1e-12);
  EXPECT_THROW(blocks::orient_faces(tet, viewpoints), std::invalid_argument);  // 7 viewpoints, 4 vertices
}

TEST(Meshing, TinyCloudsAreRefusedWithAReason) {
  const std::vector<ColoredPoint> two = {{Eigen::Vector3f(0, 0, 0)}, {Eigen::Vector3f(1, 0, 0)}};
  try {
    blocks::AdvancingFront{}.reconstruct(two);
    FAIL() << "two points meshed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 point(s), need at least 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(blocks::ScaleSpace{}.reconstruct(two), std::invalid_argument);
  EXPECT_THROW(blocks::PoissonReconstruction{}.reconstruct(two, {{0, 0, 1}, {0, 0, 1}}), std::invalid_argument);
  EXPECT_THROW(blocks::JetNormals{}.estimate(two, {{0, 0, 1}, {0, 0, 1}}), std::invalid_argument);
  EXPECT_THROW(blocks::AdvancingFront{}.reconstruct({}), std::invalid_argument);
}

TEST(MeshStats, CountsBoundariesComponentsAndNonManifoldEdgesByHand) {
  SurfaceMesh m;
  for (auto v : {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 1, 0), Eigen::Vector3f(0, 0, 1),
                 Eigen::Vector3f(5, 5, 5), Eigen::Vector3f(6, 5, 5), Eigen::Vector3f(5, 6, 5)})
    m.vertices.push_back({v});
  m.faces = {{{0, 1, 2}}};
  auto s = blocks::mesh_stats(m);
  EXPECT_EQ(s.boundary_edges, 3u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_DOUBLE_EQ(s.area_m2, 0.5);
  m.faces = {{{0, 1, 2}}, {{0, 2, 3}}};  // two triangles sharing edge 0-2
  s = blocks::mesh_stats(m);
  EXPECT_EQ(s.boundary_edges, 4u);
  EXPECT_EQ(s.components, 1u);
  m.faces = {{{0, 1, 2}}, {{0, 2, 3}}, {{0, 3, 1}}, {{1, 3, 2}}};  // tetrahedron: closed
  s = blocks::mesh_stats(m);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.non_manifold_edges, 0u);
  m.faces.push_back({{4, 5, 6}});  // plus a separate triangle
  s = blocks::mesh_stats(m);
  EXPECT_EQ(s.components, 2u);
  EXPECT_EQ(s.boundary_edges, 3u);
  m.faces = {{{0, 1, 2}}, {{0, 1, 3}}, {{0, 1, 4}}};  // three faces on edge 0-1
  s = blocks::mesh_stats(m);
  EXPECT_EQ(s.non_manifold_edges, 1u);
  EXPECT_EQ(s.components, 1u);
}

TEST(MeshStats, SamplesAreUniformOnTheSurfaceAndReproducible) {
  SurfaceMesh square;  // the unit square z = 0 as two triangles of equal area
  for (auto v :
       {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(1, 1, 0), Eigen::Vector3f(0, 1, 0)})
    square.vertices.push_back({v});
  square.faces = {{{0, 1, 2}}, {{0, 2, 3}}};
  const auto a = blocks::sample_surface(square, 40000, 3), b = blocks::sample_surface(square, 40000, 3);
  ASSERT_EQ(a.size(), 40000u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  size_t left_quarter = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i], b[i]);
    ASSERT_TRUE(a[i].x() >= 0 && a[i].x() <= 1 && a[i].y() >= 0 && a[i].y() <= 1 && a[i].z() == 0) << a[i].transpose();
    mean += a[i];
    left_quarter += a[i].x() < 0.25;
  }
  mean /= double(a.size());
  EXPECT_NEAR(mean.x(), 0.5, 0.01);
  EXPECT_NEAR(mean.y(), 0.5, 0.01);
  EXPECT_NEAR(double(left_quarter) / a.size(), 0.25, 0.01);
  EXPECT_TRUE(blocks::sample_surface(SurfaceMesh{}, 10, 1).empty());
}

TEST(SceneSurface, DistanceToAnAxisAlignedRectangleByHand) {
  synth::Scene scene;
  synth::Face floor;  // z = 0, x in [0, 1], y in [0, 2]
  floor.axis = 2;
  floor.coord = 0;
  floor.u0 = 0, floor.u1 = 1, floor.v0 = 0, floor.v1 = 2;
  scene.faces.push_back(floor);
  EXPECT_DOUBLE_EQ(synth::distance_to_surface(scene, {0.5, 1.0, 2.0}), 2.0);             // above the face
  EXPECT_DOUBLE_EQ(synth::distance_to_surface(scene, {0.5, 1.0, -0.3}), 0.3);            // below
  EXPECT_DOUBLE_EQ(synth::distance_to_surface(scene, {3.0, 1.0, 0.0}), 2.0);             // beside, in its plane
  EXPECT_DOUBLE_EQ(synth::distance_to_surface(scene, {2.0, 3.0, 1.0}), std::sqrt(3.0));  // off a corner
  synth::Face wall;  // x = 1, y in [0, 2], z in [0, 3]
  wall.axis = 0;
  wall.coord = 1;
  wall.u0 = 0, wall.u1 = 2, wall.v0 = 0, wall.v1 = 3;
  scene.faces.push_back(wall);
  EXPECT_NEAR(synth::distance_to_surface(scene, {0.9, 1.0, 2.0}), 0.1, 1e-12);    // nearer the wall than the floor
  EXPECT_NEAR(synth::distance_to_surface(scene, {0.9, 1.0, 0.05}), 0.05, 1e-12);  // nearer the floor
}

TEST(OrientedNormals, ViewpointIsTheNearestCameraThatSeesThePoint) {
  // Camera A at the origin looking along +z; camera B nearer the point but looking away (-z).
  Pose a = Pose::Identity(), b = Pose::Identity();
  b.translation() = Eigen::Vector3d(0, 0, 1.5);
  b.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const std::vector<ColoredPoint> p = {{Eigen::Vector3f(0, 0, 2)}, {Eigen::Vector3f(0, 0, 1)}};
  const auto v = blocks::viewpoints_for(p, {a, b});
  EXPECT_EQ(v[0], Eigen::Vector3f(0, 0, 0));    // B is nearer but the point is behind it
  EXPECT_EQ(v[1], Eigen::Vector3f(0, 0, 1.5));  // in B's view (0.5 m ahead of it) and nearer B
  EXPECT_THROW(blocks::viewpoints_for(p, {}), std::invalid_argument);
}

TEST(OrientedNormals, JetNormalsOfAPlaneFaceTheCamera) {
  std::vector<ColoredPoint> plane;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) plane.push_back({Eigen::Vector3f(0.01f * i, 0.01f * j, 0.f)});
  for (float side : {1.f, -1.f}) {
    const auto n = blocks::JetNormals{}.estimate(plane, std::vector<Eigen::Vector3f>(plane.size(), {0.1f, 0.1f, side}));
    for (const auto& v : n) ASSERT_NEAR(v.z(), side, 1e-4);
  }
}

TEST(MeshCommand, MeshesACloudFileAndRecordsItsStatistics) {
  const std::string dir = test::scratch_dir("cloud");
  const std::string ply = dir + "/sphere.ply";
  write_ply(ply, sphere(2000, 0.3));
  MeshOptions o;
  o.algorithms = {"advancing_front", "poisson"};
  o.preview = false;
  const auto r = mesh_cloud(ply, dir, o);
  EXPECT_EQ(r.meshed, 2u);
  EXPECT_EQ(r.failed, 0u);
  const CsvTable t = read_csv(dir + "/meshes/mesh_stats.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][t.column("status")], "ok");
  EXPECT_EQ(t.rows[0][t.column("vertices")], "2000");
  EXPECT_EQ(t.rows[0][t.column("boundary_edges")], "0");
  EXPECT_TRUE(std::filesystem::exists(dir + "/meshes/sphere__cloud__advancing_front.ply"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/meshes/meshes.md"));
}

TEST(MeshCommand, BadInputIsReportedAndRecorded) {
  const std::string dir = test::scratch_dir("bad");
  MeshOptions o;
  o.preview = false;
  // A missing file and a corrupt one: failed rows with the reason, no exception.
  auto r = mesh_cloud(dir + "/missing.ply", dir, o);
  EXPECT_EQ(r.failed, 1u);
  CsvTable t = read_csv(dir + "/meshes/mesh_stats.csv");
  EXPECT_NE(t.rows[0][t.column("note")].find("missing.ply: not found"), std::string::npos);
  std::ofstream(dir + "/corrupt.ply") << "ply\nformat binary_little_endian 1.0\nelement vertex 100\n";
  r = mesh_cloud(dir + "/corrupt.ply", dir, o);
  EXPECT_EQ(r.failed, 1u);
  // A tiny cloud: refused with the count.
  write_ply(dir + "/two.ply", {{Eigen::Vector3f(0, 0, 0)}, {Eigen::Vector3f(1, 0, 0)}});
  r = mesh_cloud(dir + "/two.ply", dir, o);
  EXPECT_EQ(r.failed, 1u);
  t = read_csv(dir + "/meshes/mesh_stats.csv");
  EXPECT_NE(t.rows[0][t.column("note")].find("need at least 3"), std::string::npos) << t.rows[0][t.column("note")];
  // A results folder without maps, and unknown algorithms: errors that say what to do.
  EXPECT_THROW(mesh_results(dir, o, ""), InputError);
  o.algorithms = {"marching_cubes"};
  EXPECT_THROW(mesh_cloud(dir + "/two.ply", dir, o), ConfigError);
}

TEST(MeshPreview, RendersThreeViewsUnderAnXDisplay) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    const std::string why = "no X display (scripts/test.sh runs the tests under xvfb-run)";
    if (test::running_in_ci()) FAIL() << why << "; CI=true requires it";
    GTEST_SKIP() << why;
  }
  const std::string png = test::scratch_dir("preview") + "/sphere.png";
  const SurfaceMesh m = blocks::AdvancingFront{}.reconstruct(sphere(1000, 0.5));
  blocks::MeshPreview preview;
  const auto views = blocks::views_from_cameras({Pose::Identity()});
  ASSERT_EQ(views.size(), 3u);
  ASSERT_EQ(preview.render(m, views, png), "");
  const cv::Mat img = cv::imread(png);
  ASSERT_EQ(img.cols, 3 * preview.setting.width);
  ASSERT_EQ(img.rows, preview.setting.height);
  // Each view shows the (orange) sphere in its centre on a white background.
  for (int v = 0; v < 3; ++v) {
    const cv::Vec3b centre = img.at<cv::Vec3b>(img.rows / 2, v * preview.setting.width + preview.setting.width / 2);
    const cv::Vec3b corner = img.at<cv::Vec3b>(2, v * preview.setting.width + 2);
    EXPECT_GT(int(centre[2]), int(centre[0]) + 40) << "view " << v;  // red over blue: the mesh's colour
    EXPECT_EQ(corner, cv::Vec3b(255, 255, 255)) << "view " << v;
  }
  EXPECT_EQ(preview.render(SurfaceMesh{}, views, png), "empty mesh");
}

}  // namespace
}  // namespace rgbd
