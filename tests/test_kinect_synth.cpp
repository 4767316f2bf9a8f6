// The ray-traced synthetic Kinect: Embree ray casting, the box room as a mesh against the
// original analytic renderer, the sensor model's known answers (disparity steps, projector shadow, shot
// noise), mesh files, and determinism over thread counts.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include <gtest/gtest.h>
#include <omp.h>

#include "harness/core/error.hpp"
#include "harness/synth/camera_paths.hpp"
#include "harness/synth/generator.hpp"
#include "harness/synth/kinect_renderer.hpp"
#include "harness/synth/mesh_scene.hpp"
#include "harness/synth/raycaster.hpp"
#include "harness/synth/renderer.hpp"
#include "test_support.hpp"

using namespace rgbd;
using namespace rgbd::synth;

namespace {

/// A wall quad at z = `z` spanning +-`half` in x and y, material `mat`.
void add_wall(TriangleMesh& m, float z, float half, int mat) {
  add_quad(m, {-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}, mat);
}

/// Every random effect off: what is left is deterministic geometry (the shadow).
KinectSetting only_geometry() {
  KinectSetting s;
  s.quantise = false, s.axial_noise = false, s.lateral_px = 0;
  s.grazing_start_deg = 89.9, s.grazing_end_deg = 90;
  s.dark_dropout = s.specular_dropout = 0, s.edge_dropout = 0, s.fattening_px = 0;
  return s;
}

}  // namespace

TEST(RayCaster, HitsAKnownMeshWhereExpected) {
  TriangleMesh m;
  const int mat = m.add_material(Material{});
  add_wall(m, 3.f, 2.f, mat);                                                                       // triangles 0, 1
  add_box(m, Eigen::Isometry3f(Eigen::Translation3f(1.f, 0.f, 1.5f)), {0.25f, 0.25f, 0.25f}, mat);  // 2-13
  const RayCaster rc(m);
  const Ray rays[4] = {
      {{0, 0, 0}, {0, 0, 1}},            // straight at the wall: t = 3
      {{0, 0, 0}, {1.f / 1.25f, 0, 1}},  // at the box's front face z = 1.25, x = 1: t = 1.25 (unit z)
      {{0, 0, 0}, {0, 0, -1}},           // away from everything
      {{0, 0, 0}, {0.5f, 0.5f, 1}},      // the wall at (1.5, 1.5, 3): t = 3
  };
  RayHit hits[4];
  rc.intersect(rays, hits, 4);
  EXPECT_NEAR(hits[0].t, 3.f, 1e-5f);
  EXPECT_TRUE(hits[0].triangle == 0 || hits[0].triangle == 1);
  EXPECT_NEAR(hits[1].t, 1.25f, 1e-5f);
  EXPECT_GE(hits[1].triangle, 2);
  EXPECT_EQ(hits[2].triangle, -1);
  EXPECT_NEAR(hits[3].t, 3.f, 1e-5f);
  // Barycentrics reproduce the hit point.
  const Eigen::Vector3i t = m.triangles[hits[3].triangle];
  const Eigen::Vector3f p =
      (1 - hits[3].b1 - hits[3].b2) * m.vertices[t[0]] + hits[3].b1 * m.vertices[t[1]] + hits[3].b2 * m.vertices[t[2]];
  EXPECT_NEAR((p - Eigen::Vector3f(1.5f, 1.5f, 3.f)).norm(), 0.f, 1e-5f);
  // Occlusion: the box lies between the origin and the wall along ray 1, nothing along ray 0 before t = 2.
  Ray shadow[2] = {{{0, 0, 0}, {1.f / 1.25f * 3, 0, 3}, 0.f, 0.99f}, {{0, 0, 0}, {0, 0, 1}, 0.f, 2.f}};
  uint8_t blocked[2];
  rc.occluded(shadow, blocked, 2);
  EXPECT_EQ(blocked[0], 1);
  EXPECT_EQ(blocked[1], 0);
  EXPECT_THROW({ const RayCaster empty{TriangleMesh{}}; }, InputError);
}

TEST(KinectRenderer, BoxRoomMeshGivesTheAnalyticRenderersExactDepth) {
  SceneConfig c;
  c.seed = 3;
  const Scene scene = build_scene(c);
  const MeshScene mesh = box_room_mesh(scene);
  const Intrinsics K = synthetic_intrinsics();
  const KinectRenderer r(mesh, K, KinectSetting{});
  const Pose T = look_along({3.5, 5.0, 1.4}, {0.6, 0.8, -0.1});
  RenderOptions exact;
  exact.noise = false;
  exact.max_depth = 100;
  cv::Mat bgr, d_analytic, d_mesh;
  render_view(scene, K, T, exact, 1, bgr, d_analytic);
  r.render_depth([&](double) { return T; }, 0.0, false, 1, d_mesh);
  int agree = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) agree += std::abs(d_mesh.at<float>(v, u) - d_analytic.at<float>(v, u)) < 1e-4f;
  EXPECT_GE(agree, int(0.999 * K.width * K.height));  // a few pixels exactly on a box edge may differ
}

TEST(KinectModel, DisparityQuantisationStepsGrowWithDepthSquared) {
  const KinectSetting s;  // b = 7.5 cm, IR focal length 580 px, 1/8 px
  const double f = 580.0;
  for (double z : {1.0, 2.0, 4.0}) {
    const double expected = z * z / (8 * f * 0.075);  // Khoshelham & Oude Elberink 2012, eq. 10
    EXPECT_NEAR(depth_step(z, s), expected, 1e-12);
    // Scan depths around z: the quantised values are levels one expected step apart (to first order).
    std::vector<double> levels;
    for (double zz = z - 2 * expected; zz < z + 2 * expected; zz += expected / 50) {
      const double q = quantise_depth(zz, s);
      if (levels.empty() || std::abs(q - levels.back()) > 1e-9) levels.push_back(q);
    }
    ASSERT_GE(levels.size(), 3u);
    // Neighbouring levels n, n + 1 of 8 f b / z: exactly z_n z_(n+1) / (8 f b) apart, ~z^2 / (8 f b) near z.
    for (size_t i = 1; i < levels.size(); ++i) {
      EXPECT_NEAR(levels[i] - levels[i - 1], levels[i] * levels[i - 1] / (8 * f * 0.075), 1e-9) << z;
      EXPECT_NEAR(levels[i] - levels[i - 1], expected, 0.06 * expected) << z;
    }
  }
  EXPECT_NEAR(depth_step(1.0, s) * 1000, 2.87, 0.01);  // mm at 1, 2, 4 m: 2.9, 11.5, 46.0
  EXPECT_NEAR(depth_step(2.0, s) * 1000, 11.49, 0.01);
  EXPECT_NEAR(depth_step(4.0, s) * 1000, 45.98, 0.01);
}

TEST(KinectRenderer, ProjectorShadowLiesBesideTheForegroundEdgeAwayFromTheProjector) {
  // A wall at 3 m and a box 60 cm wide at 1.5 m straight ahead; the projector 7.5 cm to the camera's +x.
  // Geometry: the wall between x = -0.675 and -0.6 m is seen by the camera but hidden from the projector
  // (left of the box in the image, ~13 px wide at 3 m), while on the right the projector sees past the box.
  MeshScene scene;
  const int mat = scene.mesh.add_material(Material{});
  add_wall(scene.mesh, 3.f, 4.f, mat);
  add_box(scene.mesh, Eigen::Isometry3f(Eigen::Translation3f(0, 0, 1.5f)), {0.3f, 0.3f, 0.05f}, mat);
  const KinectRenderer r(scene, synthetic_intrinsics(), only_geometry());
  cv::Mat depth;
  r.render_depth([](double) { return Pose::Identity(); }, 0.0, true, 1, depth);
  const int v = 240;
  // Box edges in the image: u = 319.5 +- 525 * 0.3 / 1.45 (its front face is at z = 1.45).
  const int left_edge = int(319.5 - 525 * 0.3 / 1.45), right_edge = int(319.5 + 525 * 0.3 / 1.45) + 1;
  int left_missing = 0, right_missing = 0;
  for (int u = left_edge - 30; u < left_edge - 1; ++u) left_missing += depth.at<float>(v, u) == 0;
  for (int u = right_edge + 2; u < right_edge + 30; ++u) right_missing += depth.at<float>(v, u) == 0;
  EXPECT_NEAR(left_missing, 525 * 0.075 / 3.0, 3);  // ~13 px
  EXPECT_EQ(right_missing, 0);
  EXPECT_NEAR(depth.at<float>(v, 320), 1.45f, 1e-4f);
}

TEST(KinectModel, AxialNoiseLeavesTheQuantisationsShareToTheQuantisation) {
  // Nguyen et al.'s sigma_z at 2 m is 1.2 + 1.9 (1.6)^2 = 6.064 mm of quantised output; the 11.494 mm step
  // (4 / (8 * 580 * 0.075)) rounds with variance step^2 / 12, so 5.0757 mm is left to draw before it.
  KinectSetting s;
  EXPECT_NEAR(pre_quantisation_sigma(2.0, s), std::sqrt(0.006064 * 0.006064 - 0.011494 * 0.011494 / 12), 1e-6);
  EXPECT_NEAR(pre_quantisation_sigma(2.0, s), 0.0050757, 1e-6);
  s.quantise = false;  // nothing rounds, so all of sigma_z is drawn
  EXPECT_NEAR(pre_quantisation_sigma(2.0, s), 0.006064, 1e-9);
}

TEST(KinectRenderer, LateralNoiseMovesDepthEdgesButNotTheDepthOfATiltedSurface) {
  // A wall tilted 50 deg about the vertical (z = 2.5 + x tan 50 deg) behind the 60 cm box at 1.5 m. With a
  // lateral jitter of 0.8 px every wall pixel away from the box keeps its exact depth (the jitter picks the
  // surface, the pixel's own ray gives the depth), while along the box's edges pixels change surface.
  MeshScene scene;
  const int mat = scene.mesh.add_material(Material{});
  const float t = std::tan(50.f * float(M_PI) / 180.f);
  add_quad(scene.mesh, {-1.5f, -3.f, 2.5f - 1.5f * t}, {1.5f, -3.f, 2.5f + 1.5f * t}, {1.5f, 3.f, 2.5f + 1.5f * t},
           {-1.5f, 3.f, 2.5f - 1.5f * t}, mat);
  add_box(scene.mesh, Eigen::Isometry3f(Eigen::Translation3f(0, 0, 1.5f)), {0.3f, 0.3f, 0.05f}, mat);
  KinectSetting jitter = only_geometry();
  jitter.projector_shadow = false;
  KinectSetting still = jitter;
  jitter.lateral_px = 0.8;
  cv::Mat exact, jittered;
  KinectRenderer(scene, synthetic_intrinsics(), still)
      .render_depth([](double) { return Pose::Identity(); }, 0.0, true, 3, exact);
  KinectRenderer(scene, synthetic_intrinsics(), jitter)
      .render_depth([](double) { return Pose::Identity(); }, 0.0, true, 3, jittered);
  int wall = 0, wall_moved = 0, edge_changed = 0;
  for (int v = 2; v < exact.rows - 2; ++v)
    for (int u = 2; u < exact.cols - 2; ++u) {
      const float z = exact.at<float>(v, u), zj = jittered.at<float>(v, u);
      if (z <= 0) continue;
      bool near_box = false, near_border = false;  // within 4 px of the box (depth 1.45 m), of the wall's end
      for (int dv = -4; dv <= 4; ++dv)
        for (int du = -4; du <= 4; ++du) {
          const float zn =
              exact.at<float>(std::clamp(v + dv, 0, exact.rows - 1), std::clamp(u + du, 0, exact.cols - 1));
          near_box |= std::abs(zn - 1.45f) < 1e-3f;
          near_border |= zn <= 0;
        }
      if (std::abs(z - 1.45f) < 1e-3f || near_border) continue;  // the box's own face is frontal: nothing to tell
      if (!near_box)
        wall += 1, wall_moved += std::abs(zj - z) > 1e-4f * z;
      else
        edge_changed += std::abs(zj - z) > 0.1f;
    }
  EXPECT_GT(wall, 100000);
  EXPECT_LE(wall_moved, wall / 1000);  // at most a few pixels on the image border or the triangles' seam
  EXPECT_GT(edge_changed, 50);         // ~40% of the ~1000 edge pixels within one jitter of the edge
}

TEST(KinectRenderer, ForegroundFatteningSpreadsTheNearerDepthByItsRadiusOnBothSides) {
  // The scene of the shadow test: with fattening_px = 4 the box's depth covers 4 more pixels on each side
  // of row 240 (over the wall on the right, into the shadow on the left), and the 13 px shadow shrinks by
  // 4 px from each side: a window straddling it matches the box on one side, the wall on the other.
  MeshScene scene;
  const int mat = scene.mesh.add_material(Material{});
  add_wall(scene.mesh, 3.f, 4.f, mat);
  add_box(scene.mesh, Eigen::Isometry3f(Eigen::Translation3f(0, 0, 1.5f)), {0.3f, 0.3f, 0.05f}, mat);
  KinectSetting fat = only_geometry();
  fat.fattening_px = 4;
  cv::Mat sharp, fattened;
  KinectRenderer(scene, synthetic_intrinsics(), only_geometry())
      .render_depth([](double) { return Pose::Identity(); }, 0.0, true, 1, sharp);
  KinectRenderer(scene, synthetic_intrinsics(), fat)
      .render_depth([](double) { return Pose::Identity(); }, 0.0, true, 1, fattened);
  auto count = [](const cv::Mat& d, auto&& pred) {
    int n = 0;
    for (int u = 0; u < d.cols; ++u) n += pred(d.at<float>(240, u));
    return n;
  };
  const auto box = [](float z) { return std::abs(z - 1.45f) < 1e-3f; };
  const auto none = [](float z) { return z == 0.f; };
  EXPECT_EQ(count(fattened, box), count(sharp, box) + 8);
  const int shadow_sharp = count(sharp, none), shadow_fat = count(fattened, none);  // the shadow and the border
  EXPECT_EQ(shadow_sharp - shadow_fat, 8);
  // Away from the edges nothing moves: the wall keeps its depth, the box its own.
  EXPECT_NEAR(fattened.at<float>(240, 600), sharp.at<float>(240, 600), 1e-6f);
  EXPECT_NEAR(fattened.at<float>(240, 320), 1.45f, 1e-4f);
}

TEST(KinectModel, ShotNoiseVarianceGrowsLinearlyWithSignal) {
  KinectSetting s;
  s.gamma = 1.0, s.read_noise_e = 0, s.full_well_e = 1000;  // linear output, so variance is the electrons'
  const Exposure e{s.reference_exposure_s, 1.0};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  std::vector<double> ratio;
  for (double radiance : {0.1, 0.2, 0.4, 0.8}) {
    double sum = 0, sum2 = 0;
    const int n = 40000;
    for (int i = 0; i < n; ++i) {
      const double x = sensor_value(radiance, 1.0, e, s, normal(rng), 0);
      sum += x, sum2 += x * x;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    // Poisson: var(electrons) = electrons; in output levels var = (255 / full_well)^2 x electrons, plus
    // the 8-bit rounding's 1/12.
    const double electrons = radiance * s.full_well_e;
    ratio.push_back((var - 1.0 / 12) / (std::pow(255.0 / s.full_well_e, 2) * electrons));
    EXPECT_NEAR(mean, 255 * radiance, 0.5);
  }
  for (double r : ratio) EXPECT_NEAR(r, 1.0, 0.06);
  // Low light: the auto exposure lengthens the exposure first, then raises the gain.
  const KinectSetting d;
  EXPECT_DOUBLE_EQ(auto_exposure(1.0, d).time_s, d.reference_exposure_s);
  EXPECT_DOUBLE_EQ(auto_exposure(0.5, d).time_s, 2 * d.reference_exposure_s);
  EXPECT_DOUBLE_EQ(auto_exposure(0.5, d).gain, 1.0);
  EXPECT_DOUBLE_EQ(auto_exposure(0.1, d).time_s, d.max_exposure_s);
  EXPECT_NEAR(auto_exposure(0.1, d).gain, d.reference_exposure_s / (0.1 * d.max_exposure_s), 1e-12);
}

// The two optics options: the Bayer mosaic's interpolation correlates the noise of neighbouring pixels
// (independent without it), and the point-spread function widens a sharp edge's 10-90% rise to ~2.56 sigma.
TEST(KinectRenderer, BayerMosaicCorrelatesNeighbouringNoiseAndTheLensBlurWidensEdges) {
  MeshScene scene;
  Material dark, bright;
  dark.colour = cv::Vec3f(40, 40, 40), bright.colour = cv::Vec3f(220, 220, 220);
  const int wall = scene.mesh.add_material(dark), box = scene.mesh.add_material(bright);
  add_wall(scene.mesh, 3.f, 4.f, wall);
  add_box(scene.mesh, Eigen::Isometry3f(Eigen::Translation3f(0.5f, 0, 1.5f)), {0.5f, 1.f, 0.05f}, box);
  const auto still = [](double) { return Pose::Identity(); };
  auto render = [&](const KinectSetting& s) {
    cv::Mat bgr;
    KinectRenderer(scene, synthetic_intrinsics(), s).render_colour(still, 0.0, 1.0, true, 3, bgr);
    return bgr;
  };
  // Noise correlation of horizontal neighbours on the flat dark wall (rows 100-380, columns 20-140).
  auto neighbour_correlation = [](const cv::Mat& bgr) {
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, n = 0;
    for (int v = 100; v < 380; ++v)
      for (int u = 20; u < 140; u += 2) {
        const double x = bgr.at<cv::Vec3b>(v, u)[1], y = bgr.at<cv::Vec3b>(v, u + 1)[1];
        sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y, n += 1;
      }
    const double cov = sxy / n - sx / n * sy / n;
    return cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
  };
  KinectSetting plain;
  plain.full_well_e = 3000;  // noisy enough to measure its correlation
  KinectSetting mosaic = plain;
  mosaic.bayer = true;
  EXPECT_LT(std::abs(neighbour_correlation(render(plain))), 0.1);
  EXPECT_GT(neighbour_correlation(render(mosaic)), 0.3);
  // The box's left edge on row 240 (u = 319.5 - 525 * 0 / 1.45 = 319.5): its 10-90% rise in pixels.
  auto rise_px = [](const cv::Mat& bgr) {
    const double lo = bgr.at<cv::Vec3b>(240, 280)[1], hi = bgr.at<cv::Vec3b>(240, 360)[1];
    int a = -1, b = -1;
    for (int u = 280; u < 360; ++u) {
      const double x = bgr.at<cv::Vec3b>(240, u)[1];
      if (a < 0 && x > lo + 0.1 * (hi - lo)) a = u;
      if (b < 0 && x > lo + 0.9 * (hi - lo)) b = u;
    }
    return b - a;
  };
  KinectSetting sharp;
  sharp.full_well_e = 1e9;  // noise-free, so the rise is the optics'
  KinectSetting blurred = sharp;
  blurred.optical_blur_px = 2.0;
  EXPECT_LE(rise_px(render(sharp)), 1);
  EXPECT_NEAR(rise_px(render(blurred)), 2.56 * 2.0, 1.5);
}

TEST(KinectRenderer, SameImagesForAnyThreadCount) {
  SceneConfig c;
  c.width = 4, c.length = 5;
  const MeshScene scene = build_mesh_scene("clutter-4x5", c);
  const KinectRenderer r(scene, synthetic_intrinsics(), KinectSetting{});
  const PoseAt path = [&](double t) { return camera_pose_at("handheld", scene.room, t, 30, 30.0, 1); };
  cv::Mat d1, d2, c1, c2;
  omp_set_num_threads(1);
  r.render_depth(path, 0.2, true, 9, d1);
  r.render_colour(path, 0.21, 0.5, true, 9, c1);
  omp_set_num_threads(2);
  r.render_depth(path, 0.2, true, 9, d2);
  r.render_colour(path, 0.21, 0.5, true, 9, c2);
  EXPECT_EQ(cv::norm(d1, d2, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(c1, c2, cv::NORM_INF), 0.0);
  EXPECT_GT(scene.mesh.size(), 100000u);  // the clutter's curved objects are finely tessellated
}

TEST(MeshScene, PlanarTextureTurnsWithItsMaterial) {
  // A texture whose colour follows its column only (the texture's u axis), 1 cm texels, texel 0 at the origin.
  // Unturned, stepping along world x crosses columns and along world y does not; turned 90 deg, the other way
  // round: a sheet placed at a yaw carries its print turned with it.
  TriangleMesh m;
  Material mat;
  mat.texture = cv::Mat(64, 64, CV_8UC3);
  for (int col = 0; col < 64; ++col) mat.texture.col(col).setTo(cv::Scalar(4 * col, 4 * col, 4 * col));
  mat.texel_m = 0.01;
  const int id = m.add_material(mat);
  add_quad(m, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, id);
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  const auto grey = [&](float x, float y) { return surface_colour(m, 0, {x, y, 0}, up, 0.3f, 0.3f)[0]; };
  EXPECT_GT(std::abs(grey(0.305f, 0.105f) - grey(0.105f, 0.105f)), 50.f);  // 20 columns apart
  EXPECT_NEAR(grey(0.105f, 0.305f), grey(0.105f, 0.105f), 1e-3f);
  m.materials[size_t(id)].turn = M_PI / 2;
  EXPECT_NEAR(grey(-0.305f, 0.105f), grey(-0.105f, 0.105f), 1e-3f);  // world x is now along the texture's v
  EXPECT_GT(std::abs(grey(-0.105f, 0.305f) - grey(-0.105f, 0.105f)), 50.f);
}

TEST(MeshScene, PrintOnAnObjectsSidesReadsUprightAndUnmirrored) {
  // A texture whose grey level grows with its column (the reading direction) and, by less, with its row, on a
  // box turned by 0.4 rad, as the desk's books are. On each of the four sides, seen from outside: a point
  // to the viewer's right is further along the columns, and a point higher up further along the rows (the
  // stored rows run along +v, printed() flips its texture for that). The dominant-axis mapping mirrored two
  // of the four sides (the column fell to the right) and smeared the others along the turn.
  TriangleMesh m;
  Material mat;
  mat.texture = cv::Mat(200, 200, CV_8UC3);
  for (int row = 0; row < 200; ++row)
    for (int col = 0; col < 200; ++col) mat.texture.at<cv::Vec3b>(row, col) = cv::Vec3b::all(uchar(col + row / 4));
  mat.texel_m = 0.001;  // 20 cm of texture; with texel 0 at (-0.1, -0.1) no side's samples cross a repeat
  mat.u0 = -0.1, mat.v0 = -0.1;
  mat.turn = 0.4;
  mat.sides_upright = true;
  const int id = m.add_material(mat);
  const Eigen::Isometry3f pose(Eigen::Translation3f(0, 0, 0.1f) * Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitZ()));
  add_box(m, pose, {0.05f, 0.05f, 0.05f}, id);
  for (int side = 2; side < 6; ++side) {  // add_box's faces: -z, +z, -y, +y, -x, +x, two triangles each
    const int tri = 2 * side;
    const Eigen::Vector3f n = triangle_normal(m, tri);
    ASSERT_LT(std::abs(n.z()), 1e-5f);
    const Eigen::Vector3f right = Eigen::Vector3f::UnitZ().cross(n), c = pose.translation() + 0.05f * n;
    const auto grey = [&](const Eigen::Vector3f& p) { return surface_colour(m, tri, p, n, 0.3f, 0.3f)[0]; };
    EXPECT_NEAR(grey(c + 0.02f * right) - grey(c - 0.02f * right), 40.f, 1.f) << "side " << side;
    EXPECT_NEAR(grey(c + Eigen::Vector3f(0, 0, 0.02f)) - grey(c - Eigen::Vector3f(0, 0, 0.02f)), 10.f, 1.f)
        << "side " << side;
  }
}

TEST(MeshScene, LoadsAPlyFileWithVertexColoursAndRendersIt) {
  const auto dir = std::filesystem::temp_directory_path() / "rgbd_mesh_file_test";
  std::filesystem::create_directories(dir);
  const std::string ply = (dir / "quad.ply").string();
  std::ofstream(ply)
      << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 2\n"
         "property list uchar int vertex_indices\nend_header\n"
         "-2 -2 3 255 0 0\n2 -2 3 255 0 0\n2 2 3 255 0 0\n-2 2 3 255 0 0\n3 0 1 2\n3 0 2 3\n";
  const TriangleMesh m = load_mesh_file(ply);
  ASSERT_EQ(m.triangles.size(), 2u);
  ASSERT_EQ(m.vertex_colours.size(), 4u);
  EXPECT_NEAR(m.vertex_colours[0][2], 255.f, 1e-3f);  // red, stored BGR
  EXPECT_NEAR(m.vertices[0].z(), 3.f, 1e-6f);         // PLY is taken as z up: unchanged
  MeshScene scene;
  scene.mesh = m;
  const KinectRenderer r(scene, synthetic_intrinsics(), KinectSetting{});
  cv::Mat bgr, depth;
  r.render_colour([](double) { return Pose::Identity(); }, 0, 1.0, false, 1, bgr);
  r.render_depth([](double) { return Pose::Identity(); }, 0, false, 1, depth);
  EXPECT_NEAR(depth.at<float>(240, 320), 3.f, 1e-5f);
  const cv::Vec3b px = bgr.at<cv::Vec3b>(240, 320);
  EXPECT_GT(px[2], 100);
  EXPECT_LT(px[0], 5);
  EXPECT_THROW(load_mesh_file((dir / "missing.ply").string()), InputError);
  // The generated folder is keyed by the file's contents too: an edited mesh at the same path is new data.
  SequenceConfig c;
  c.scene = "mesh:" + ply;
  const std::string before = describe(c);
  std::ofstream(ply, std::ios::app) << "\n";
  EXPECT_NE(describe(c), before);
  EXPECT_EQ(describe(c), describe(c));
  std::filesystem::remove_all(dir);
}

TEST(Generator, KinectStampsAndGroundTruthClockFollowTheirOptions) {
  SequenceConfig c;
  c.scene = "room-4x5";
  c.sensor = "kinect";
  c.frames = 6;
  c.kinect.groundtruth_offset_s = 0.03;
  const auto dir = std::filesystem::temp_directory_path() / "rgbd_kinect_stamps_test";
  std::filesystem::remove_all(dir);
  generate_sequence(c, dir.string());
  auto stamps = [&](const std::string& file) {
    std::vector<double> out;
    std::ifstream in(dir / file);
    std::string line;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') out.push_back(std::stod(line));
    return out;
  };
  const auto rgb = stamps("rgb.txt"), depth = stamps("depth.txt"), gt = stamps("groundtruth.txt");
  ASSERT_EQ(rgb.size(), 6u);
  ASSERT_EQ(depth.size(), 6u);
  ASSERT_EQ(gt.size(), 6u);
  const KinectSetting d;
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(rgb[i] - depth[i], d.colour_offset_s, 2.5 * d.colour_jitter_s + 1e-6);  // clipped at 2.5 sigma
    EXPECT_NEAR(gt[i] - rgb[i], 0.03, 1e-6);
  }
  EXPECT_NE(describe(c).find("groundtruth_offset_s=0.03"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(KinectModel, OptionsOutsideTheirMeaningAreConfigErrors) {
  EXPECT_NO_THROW(validate_kinect(KinectSetting{}));
  auto rejects = [](const std::string& name, const std::string& value) {
    KinectSetting s;
    set_kinect_option(s, name, value);
    EXPECT_THROW(validate_kinect(s), ConfigError) << name << "=" << value;
  };
  rejects("dark_dropout", "1.5");
  rejects("grazing_end_deg", "60");  // below the default start, 70
  rejects("ir_focal_px", "0");
  rejects("max_depth", "0.3");  // below min_depth
  rejects("border_top_px", "-1");
  rejects("max_gain", "0.5");
  rejects("optical_blur_px", "-0.5");
  rejects("optical_blur_px", "6");
  rejects("registration_dx_px", "4");  // a registration error without the IR camera it registers
  rejects("registration_dy_px", "-2");
  KinectSetting with_ir;
  with_ir.ir_offset_m = 0.025, with_ir.registration_dx_px = 4;
  EXPECT_NO_THROW(validate_kinect(with_ir));
  KinectSetting s;
  EXPECT_THROW(set_kinect_option(s, "bayer", "rggb"), ConfigError);  // a flag: true or false
  EXPECT_THROW(set_kinect_option(s, "no_such_option", "1"), ConfigError);
  EXPECT_THROW(set_kinect_option(s, "quantise", "maybe"), ConfigError);
  EXPECT_THROW(set_kinect_option(s, "gamma", "2.2x"), ConfigError);
  // A generated sequence refuses them before it renders anything.
  SequenceConfig c;
  c.scene = "clutter-4x5";
  c.kinect.edge_dropout = 2;
  EXPECT_THROW(scene_config(c), ConfigError);
}

namespace {

/// Every pose of `poses` sees the desk centre of `room` in the image, at least `min_depth` m ahead.
void expect_desk_in_view(const std::vector<Pose>& poses, const SceneConfig& room, double min_depth, uint64_t seed) {
  const Intrinsics K = synthetic_intrinsics();
  for (const Pose& T : poses) {
    const Eigen::Vector3d p = T.inverse() * desk_centre(room);  // in the camera frame
    ASSERT_GT(p.z(), min_depth) << "seed " << seed;
    const double u = K.fx * p.x() / p.z() + K.cx, v = K.fy * p.y() / p.z() + K.cy;
    EXPECT_TRUE(u > 0 && u < 640 && v > 0 && v < 480) << "seed " << seed << ": desk centre at " << u << ", " << v;
  }
}

}  // namespace

// The default hand-held path moves as TUM publishes for fr1/desk (0.41 m/s, 23.3 deg/s) and keeps the
// office desk in view, for any seed: measured like the recording, over 0.5 s steps of its poses.
TEST(CameraPath, ScanMovesAtFr1DesksPublishedSpeedsAndKeepsTheDeskInView) {
  SceneConfig room;
  room.width = 7, room.length = 10, room.height = 3;
  for (uint64_t seed : {1, 2, 3, 100, 101}) {
    const double fps = 30, step = 0.5;
    const auto poses = make_camera_path("scan", room, 600, fps, seed);  // 20 s
    double metres = 0, degrees = 0;
    const size_t k = size_t(step * fps);
    for (size_t i = 0; i + k < poses.size(); i += k) {
      const Pose d = poses[i].inverse() * poses[i + k];
      metres += d.translation().norm();
      degrees += Eigen::AngleAxisd(d.rotation()).angle() * 180 / M_PI;
    }
    const double seconds = double((poses.size() - 1) / k) * step;
    EXPECT_NEAR(metres / seconds, 0.41, 0.08) << "seed " << seed;
    EXPECT_NEAR(degrees / seconds, 23.3, 6.0) << "seed " << seed;
    expect_desk_in_view(poses, room, 0.7, seed);
  }
}

// The desk path moves as fr1/xyz's frames 0-119 (its tune half) do: a stride-5 pair at 30 fps, median
// 6.1 cm and 2.4 deg there, for any seed (over 4 s, the length of that half); the desk stays in view.
TEST(CameraPath, DeskMovesAsFastAsFr1XyzsTuneHalf) {
  SceneConfig room;
  room.width = 7, room.length = 6.5, room.height = 3;  // experiments/realism.yaml's room
  for (uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8, 9, 100, 101}) {
    const auto poses = make_camera_path("desk", room, 120, 30, seed);
    std::vector<double> cm, deg;
    for (size_t i = 0; i + 5 < poses.size(); i += 5) {
      const Pose d = poses[i].inverse() * poses[i + 5];
      cm.push_back(100 * d.translation().norm());
      deg.push_back(Eigen::AngleAxisd(d.rotation()).angle() * 180 / M_PI);
    }
    std::sort(cm.begin(), cm.end()), std::sort(deg.begin(), deg.end());
    EXPECT_NEAR(cm[cm.size() / 2], 6.1, 1.5) << "seed " << seed;
    EXPECT_NEAR(deg[deg.size() / 2], 2.4, 1.0) << "seed " << seed;
    expect_desk_in_view(poses, room, 0.5, seed);
  }
}

// The desk path does not hold its gaze on the desk: fr1/xyz's operator moved the Kinect along its axes,
// so the desk moves in the image (26 px per stride-5 pair on the tune half, measured on depth pixels by
// results/tuning/desk_path). A path aimed at the desk centre keeps that point still in the image (below
// 10 px here); the desk path moves it a median 15 px or more for any seed. And it films the desk from
// fr1/xyz's distance (generator 8): the desk centre lies a median 1.0-1.2 m ahead along the optical axis
// (at generator 7's 1 m stance, 1.23-1.26 m).
TEST(CameraPath, DeskPathMovesTheDeskThroughTheImageAsFr1XyzDoes) {
  SceneConfig room;
  room.width = 7, room.length = 6.5, room.height = 3;  // experiments/realism.yaml's room
  const Eigen::Vector3d desk = desk_centre(room);
  for (uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8, 9, 100, 101}) {
    const auto poses = make_camera_path("desk", room, 120, 30, seed);
    auto pixel = [&](const Pose& p) {
      const Eigen::Vector3d c = p.inverse() * desk;
      return Eigen::Vector2d(525 * c.x() / c.z(), 525 * c.y() / c.z());
    };
    std::vector<double> px, ahead;
    for (size_t i = 0; i + 5 < poses.size(); i += 5) px.push_back((pixel(poses[i + 5]) - pixel(poses[i])).norm());
    for (const Pose& p : poses) ahead.push_back((p.inverse() * desk).z());
    std::sort(px.begin(), px.end()), std::sort(ahead.begin(), ahead.end());
    EXPECT_GT(px[px.size() / 2], 15.0) << "seed " << seed;
    EXPECT_NEAR(ahead[ahead.size() / 2], 1.1, 0.1) << "seed " << seed;
  }
}

// A path fixed in metres in a room too small for it is a ConfigError naming the frame, not images rendered
// from outside the walls; the rooms the project's configs use pass.
TEST(CameraPath, APathThatLeavesItsRoomIsAConfigError) {
  SceneConfig small;
  small.width = 3, small.length = 3, small.height = 3;
  try {
    require_path_inside_room("scan", small, 600, 30, 1);  // 20 s: the whole orbit
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("leaves the 3.00 x 3.00 x 3.00 m room"), std::string::npos) << e.what();
  }
  SequenceConfig c;
  c.scene = "desk-3x3", c.trajectory = "scan", c.frames = 600;
  EXPECT_THROW(generate_sequence(c, rgbd::test::scratch_dir("path_outside_room")), ConfigError);
  SceneConfig room;
  room.width = 7, room.length = 10, room.height = 3;
  for (const char* path : {"handheld", "robot", "rotate", "desk", "scan"})
    EXPECT_NO_THROW(require_path_inside_room(path, room, 300, 30, 1)) << path;
  room.length = 6.5;  // experiments/realism.yaml's desk room
  EXPECT_NO_THROW(require_path_inside_room("desk", room, 300, 30, 1));
}
