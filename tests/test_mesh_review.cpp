// The mesh review on planted geometry (apps/analysis/mesh_scoring.hpp, blocks/meshing/nearest_distance.hpp,
// tsdf.hpp, mesh_render.hpp): a square against itself shifted along its normal and against its half, the
// kd-tree's distances against brute force, a map with one pose perturbed by 5 cm whose heatmap rises only
// where that frame's points lie, the TSDF of a wall at a known depth, error_m in the PLY, cameras that frame
// what they are fitted to, and the review settings' errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "algorithms/blocks/mapping/fuse_map.hpp"
#include "algorithms/blocks/meshing/advancing_front.hpp"
#include "algorithms/blocks/meshing/cloud_io.hpp"
#include "algorithms/blocks/meshing/mesh_render.hpp"
#include "algorithms/blocks/meshing/mesh_stats.hpp"
#include "algorithms/blocks/meshing/nearest_distance.hpp"
#include "algorithms/blocks/meshing/oriented_normals.hpp"
#include "algorithms/blocks/meshing/tsdf.hpp"
#include "algorithms/methods.hpp"
#include "apps/analysis/map_fusion.hpp"
#include "apps/analysis/mesh_pictures.hpp"
#include "apps/analysis/mesh_results.hpp"
#include "apps/analysis/mesh_scoring.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/results/results_summary.hpp"
#include "harness/runner/run_experiment.hpp"
#include "tests/analysis_support.hpp"
#include "tests/test_support.hpp"

#include <nlohmann/json.hpp>

namespace rgbd {
namespace {

using blocks::SurfaceMesh;

/// The square [0, width] x [0, 1] m at height z, two triangles.
SurfaceMesh square(double width, double z) {
  SurfaceMesh m;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {width, 0}, {width, 1}, {0, 1}})
    m.vertices.push_back({Eigen::Vector3f(float(x), float(y), float(z)), 128, 128, 128});
  m.faces = {{{0, 1, 2}}, {{0, 2, 3}}};
  return m;
}

/// Sampling density of the planted tests: 10^5 per m2 (mean spacing 1.6 mm). A recall of N samples has
/// a binomial sd of sqrt(p (1 - p) / N), 0.0016 at 10^5; the half square's strip is also measured to its
/// samples rather than its edge, which takes at most the spacing off the strip's width.
constexpr double kDensity = 1e5;

ReconstructionScores planted(const SurfaceMesh& reconstruction, const SurfaceMesh& reference,
                             const std::vector<double>& tau) {
  const auto rec =
      blocks::sample_surface(reconstruction, size_t(kDensity * blocks::mesh_stats(reconstruction).area_m2), 3);
  const auto ref = blocks::sample_surface(reference, size_t(kDensity * blocks::mesh_stats(reference).area_m2), 4);
  return reconstruction_scores(blocks::NearestPoints(ref).distances(rec, 2),
                               blocks::NearestPoints(rec).distances(ref, 2), tau);
}

TEST(PlantedGeometry, ASquareShiftedOneCentimetreAlongItsNormal) {
  const auto s = planted(square(1, 0.01), square(1, 0), {0.005, 0.02});
  // Every distance is at least the 1 cm shift: none within 0.5 cm; and at most sqrt(1 + d^2) cm for an
  // in-plane gap d that exceeds 1.7 cm with probability exp(-density pi d^2) < 1e-30 per sample.
  EXPECT_EQ(s.precision[0], 0.0);
  EXPECT_EQ(s.recall[0], 0.0);
  EXPECT_EQ(s.precision[1], 1.0);
  EXPECT_EQ(s.recall[1], 1.0);
  EXPECT_NEAR(s.accuracy_median_m, 0.01, 0.0005);
}

TEST(PlantedGeometry, HalfASquareHasFullPrecisionAndRecallHalfPlusTau) {
  const std::vector<double> tau = {0.01, 0.02, 0.05};
  const auto s = planted(square(0.5, 0), square(1, 0), tau);
  for (size_t k = 0; k < tau.size(); ++k) {
    EXPECT_EQ(s.precision[k], 1.0) << tau[k];
    // 0.5 covered, plus the strip of width tau beyond the cut (tau x 1 m over 1 m2); tolerance: 3 sd of
    // the binomial (0.005) plus the spacing taken off the strip (0.002).
    EXPECT_NEAR(s.recall[k], 0.5 + tau[k], 0.007) << tau[k];
  }
}

TEST(NearestPoints, DistancesEqualABruteForceSearchForAnyThreadCount) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> points(700), queries(400);
  for (auto& p : points) p = {u(rng), u(rng), 0.2 * u(rng)};
  for (auto& q : queries) q = {1.5 * u(rng), 1.5 * u(rng), u(rng)};
  const blocks::NearestPoints tree(points);
  const auto one = tree.distances(queries, 1), two = tree.distances(queries, 2);
  for (size_t i = 0; i < queries.size(); ++i) {
    double best = INFINITY;
    for (const auto& p : points) best = std::min(best, (p - queries[i]).norm());
    ASSERT_NEAR(one[i], best, 1e-12) << i;
    ASSERT_EQ(one[i], two[i]) << i;
  }
  auto sorted = queries;
  blocks::sort_spatially(sorted);
  EXPECT_TRUE(std::is_permutation(sorted.begin(), sorted.end(), queries.begin()));
  EXPECT_TRUE(std::isinf(blocks::NearestPoints({}).distances({{0, 0, 0}})[0]));
}

/// A frame looking along +z at a flat wall `depth` metres ahead, of `K`'s size.
RgbdFrame wall_frame(double depth, const Intrinsics& K = {}) {
  RgbdFrame f;
  f.bgr = cv::Mat(K.height, K.width, CV_8UC3, cv::Scalar(120, 140, 160));
  f.depth = cv::Mat(K.height, K.width, CV_32FC1, cv::Scalar(float(depth)));
  return f;
}

/// The default Kinect's field of view (58 x 45 degrees) at a quarter of its resolution: a quick frame.
Intrinsics quarter_vga() {
  Intrinsics K;
  K.width = 160, K.height = 120, K.fx = K.fy = 131.25, K.cx = 79.5, K.cy = 59.5;
  return K;
}

Pose camera_at(double x) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, 0, 0);
  return p;
}

TEST(ErrorHeatmap, OnePosePerturbedBy5cmRaisesTheErrorOnlyWhereItsFramePointsLie) {
  // Three frames of a wall 1 m ahead, 0.75 m apart: each sees +-0.61 m about its centre, so only the middle
  // frame sees x in [0.61, 0.89] m, and only the outer ones x < 0.14 or x > 1.36 m.
  const std::vector<Pose> truth = {camera_at(0), camera_at(0.75), camera_at(1.5)};
  std::vector<Pose> perturbed = truth;
  perturbed[1].translation().z() += 0.05;              // the middle frame's points land 5 cm behind the wall
  const blocks::MapFusion fusion{{-1, 0.02, 4, 4.0}};  // every frame, 2 cm voxels, every 4th pixel (0.8 cm apart)
  const auto load = [](size_t) { return wall_frame(1.0); };
  const auto reference = fusion.fuse(truth, load, Intrinsics{}).points;
  const auto map = fusion.fuse(perturbed, load, Intrinsics{}).points;
  const SurfaceMesh mesh = blocks::AdvancingFront{}.reconstruct(map, blocks::viewpoints_for(map, perturbed));
  const auto judged = judge_mesh(mesh, {judge_reference("ref", positions(reference))}, {20000, 5000, 1, 2});
  ASSERT_EQ(judged.vertex_error_m.size(), mesh.vertices.size());
  size_t only_middle = 0, outside = 0;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const double x = mesh.vertices[i].xyz.x(), e = judged.vertex_error_m[i];
    if (x > 0.65 && x < 0.85) {
      ++only_middle;
      EXPECT_NEAR(e, 0.05, 0.012) << "x " << x;  // 5 cm, give or take a 2 cm voxel's offset along the wall
      EXPECT_GT(heat_colour(e, 0.05).x(), 0.45) << "x " << x;  // the top of the scale: dark red
    }
    if (x < 0.1 || x > 1.4) {
      ++outside;
      EXPECT_LT(e, 0.012) << "x " << x;  // the same points as the reference's, up to a voxel's centroid
      EXPECT_LT(heat_colour(e, 0.05).x(), 0.3) << "x " << x;  // the bottom of the scale: blue
    }
    EXPECT_LT(e, 0.062);  // nowhere more than the perturbation (and a voxel's offset)
  }
  EXPECT_GT(only_middle, 200u);
  EXPECT_GT(outside, 200u);
}

TEST(Tsdf, AWallAtAKnownDepthMeshesWithinAVoxelOfIt) {
  blocks::TsdfIntegration tsdf;
  tsdf.setting.voxel = 0.02;  // coarse, so the test is quick; the wall is 1.5 m ahead, inside the 3 m cut
  const SurfaceMesh m = tsdf.integrate(
      {Pose::Identity()}, [](size_t) { return wall_frame(1.5); }, Intrinsics{});
  ASSERT_GT(m.faces.size(), 1000u);
  for (const auto& v : m.vertices) ASSERT_NEAR(v.xyz.z(), 1.5, 0.02);
  EXPECT_NEAR(m.vertices[0].r, 160, 2);  // colour from the frame (RGB of the BGR 120, 140, 160)
  tsdf.setting.max_depth = 1.0;          // the wall beyond the cut: nothing integrated
  EXPECT_THROW(tsdf.integrate(
                   {Pose::Identity()}, [](size_t) { return wall_frame(1.5); }, Intrinsics{}),
               std::runtime_error);
}

TEST(ErrorPly, TheVertexPropertyIsWrittenAfterTheColoursAndReadersStillReadTheMesh) {
  const std::string path = test::scratch_dir("error_ply") + "/square.ply";
  const SurfaceMesh m = square(1, 0);
  write_ply_mesh(path, m.vertices, m.faces, {{"error_m", {0.0f, 0.01f, 0.02f, 0.05f}}});
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const std::string s = bytes.str();
  const size_t end = s.find("end_header\n") + 11;
  EXPECT_NE(s.find("property uchar blue\nproperty float error_m\nelement face 2"), std::string::npos);
  float third;
  std::memcpy(&third, s.data() + end + 2 * 19 + 15, sizeof(float));  // vertex 2: xyz, rgb, error
  EXPECT_EQ(third, 0.02f);
  EXPECT_EQ(blocks::read_colored_cloud(path).size(), 4u);
  EXPECT_THROW(write_ply_mesh(path, m.vertices, m.faces, {{"error_m", {0.0f}}}), std::invalid_argument);
}

TEST(RenderCamera, AFittedCameraSeesEveryPointAndFillsTheFrame) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) points.push_back({4.0 * (i & 1), 5.0 * ((i >> 1) & 1), 2.5 * (i >> 2)});
  for (const Eigen::Vector3d front :
       {Eigen::Vector3d(0, -1, 0.3), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(-1, -1, 1)}) {
    const auto c = blocks::fit_camera(
        points, front.normalized(),
        Eigen::Vector3d::UnitZ().cross(front).norm() > 1e-6 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY(), 320,
        240);
    double widest = 0;
    for (const auto& p : points) {
      const Eigen::Vector3d q = blocks::project(c, p);
      EXPECT_GT(q.z(), 0);
      EXPECT_GE(q.x(), 0);
      EXPECT_LE(q.x(), 319);
      EXPECT_GE(q.y(), 0);
      EXPECT_LE(q.y(), 239);
      widest = std::max({widest, std::abs(q.x() - 159.5) / 160, std::abs(q.y() - 119.5) / 120});
    }
    EXPECT_GT(widest, 0.95);  // some point reaches the margin: the box fills the frame
  }
}

TEST(ReviewSettings, BadValuesAreRefusedByKey) {
  for (const std::string& bad :
       {"{review: {colour: 1}}", "{review: {sheet_mesher: marching_cubes}}",
        "{review: {samples_per_m2: 100, accuracy_samples_per_m2: 200}}", "{review: {up: [0, 0]}}",
        "{tsdf: {voxel: 0.05, sdf_trunc: 0.01}}", "{review: {slice_m: 1.0}}"}) {
    const std::string why = test::config_error_message([&] { parse_map_settings(bad, "x.yaml.map"); });
    EXPECT_NE(why.find("x.yaml.map."), std::string::npos) << bad << ": " << why;
  }
  const auto m = parse_map_settings("{tsdf: {}, review: {slice_m: {room: 1.2}, panel: [256, 192]}}", "x");
  ASSERT_TRUE(m.tsdf);
  EXPECT_DOUBLE_EQ(m.tsdf->voxel, 3.0 / 512);  // Open3D's reconstruction system's default
  EXPECT_DOUBLE_EQ(m.review.slice_m.at("room"), 1.2);
  EXPECT_EQ(m.review.panel_width, 256);
}

TEST(MeshPictures, TheSliceDrawsTheMapInRedOverItsReferenceInBlue) {
  // A wall along y at x = 1 (the reference) and the map's copy 10 cm off it, both 0 to 2 m high.
  std::vector<Eigen::Vector3d> reference, map;
  for (int i = 0; i <= 200; ++i)
    for (double z : {0.99, 1.0, 1.01}) reference.push_back({1.0, 0.01 * i, z}), map.push_back({1.1, 0.01 * i, z});
  const cv::Mat img = slice_overlay("t", {{"reference", reference, {}}, {"m", reference, map}},
                                    Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), 1.0, 0.04);
  size_t red = 0, blue = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
      red += c == cv::Vec3b(30, 30, 220);
      blue += c == cv::Vec3b(200, 120, 20);
    }
  EXPECT_GT(red, 200u);   // the map's wall, in the second panel only
  EXPECT_GT(blue, 400u);  // the reference's, in both
}

TEST(MeshPictures, ASheetRowShowsTheMeshShadedAndInItsErrorColour) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    const std::string why = "no X display (scripts/test.sh runs the tests under xvfb-run)";
    if (test::running_in_ci()) FAIL() << why << "; CI=true requires it";
    GTEST_SKIP() << why;
  }
  SurfaceMesh floor = square(1, 0);  // seen from a camera above it, facing down
  const Pose camera = Pose(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())) * Pose::Identity();
  Pose above = camera;
  above.translation() = Eigen::Vector3d(0.5, 0.5, 2.0);
  std::vector<Eigen::Vector3d> points;
  for (const auto& v : floor.vertices) points.push_back(v.xyz.cast<double>());
  const ReviewViews views = review_views({above}, points, Eigen::Vector3d::UnitZ(), 160, 120);
  const SheetRow row = render_row({"floor"}, floor, std::vector<float>(4, 0.05f), views, 0.05);
  ASSERT_EQ(row.shaded.size(), 3u) << row.why;
  const cv::Vec3b shaded = row.shaded[2].at<cv::Vec3b>(60, 80), heat = row.error[2].at<cv::Vec3b>(60, 80);
  EXPECT_EQ(shaded[0], shaded[1]);   // grey
  EXPECT_LT(shaded[0], 250);         // not the background
  EXPECT_GT(heat[2], heat[0] + 40);  // the top of the scale: red over blue
  const cv::Mat sheet = contact_sheet("t", {row, row}, views, true, 0.05);
  EXPECT_EQ(sheet.cols, 200 + 3 * 160);
  EXPECT_EQ(sheet.rows, 34 + 22 + 2 * 120 + 64);  // title, view names, two rows, the legend
}

/// A results folder of one method on six frames of the synthetic room, with TSDF and review settings made
/// small enough for a test (4 cm voxels, 1000 samples per m2, 50 resamples).
std::string tiny_review_folder() {
  const std::string out = test::scratch_dir("mesh_review");
  const Experiment ex = parse_experiment(R"(
name: mesh_review_test
seed: 3
threads: [1]
map: {min_translation: 0.02, voxel: 0.04, tsdf: {voxel: 0.03, sdf_trunc: 0.09},
      review: {samples_per_m2: 1000, accuracy_samples_per_m2: 250, resamples: 50, poisson_repeats: 1}}
datasets:
  - name: tiny
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 6, seed: 2}
methods:
  - {method: sift_projection, label: sp_rigid, params: {estimator: rigid}}
)",
                                         "mesh_review_test.yaml", resolve_data_root(), out + "/data");
  EXPECT_EQ(test::run_with_analysis_steps(ex, out), 0u);
  return out;
}

TEST(MeshReview, AResultsFolderGetsReferencesScoresErrorPlysAndAnIndex) {
  const std::string dir = tiny_review_folder();
  // The runner wrote the run's map through the analysis layer's step.
  EXPECT_TRUE(std::filesystem::exists(dir + "/maps/sp_rigid__tiny__t1_r0.ply"));
  const CsvTable runs = read_csv(dir + "/runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_GT(std::stoi(runs.rows[0][runs.column("map_points")]), 1000);
  MeshOptions o;
  o.preview = false;
  o.distance_samples = 2000;
  const auto summary = mesh_results(dir, o, resolve_data_root());
  EXPECT_EQ(summary.failed, 0u);
  EXPECT_EQ(summary.meshed, 6u);  // the reference, the map, the map's reference: each advancing front and TSDF
  const CsvTable t = read_csv(dir + "/meshes/mesh_stats.csv");
  for (const auto& r : t.rows) {
    EXPECT_EQ(r[t.column("status")], "ok") << r[t.column("note")];
    const double f = parse_number(r[t.column("ref_fscore_2cm")]);
    EXPECT_TRUE(f >= 0 && f <= 1) << r[t.column("method")];
    EXPECT_LE(parse_number(r[t.column("ref_fscore_2cm_lo")]), f);
    EXPECT_FALSE(r[t.column("true_fscore_2cm")].empty());
    EXPECT_FALSE(r[t.column("all_recall_5cm")].empty());
  }
  EXPECT_LT(t.column("all_fscore_2cm"), 0);  // the every-frame reference judges completion only
  std::ifstream in(dir + "/meshes/index.json");
  const auto index = nlohmann::json::parse(in);
  EXPECT_EQ(index["format"], "rgbd-bench mesh index");
  const auto& d = index["datasets"]["tiny"];
  EXPECT_EQ(d["views"].size(), 3u);
  EXPECT_EQ(d["heatmap"]["hi_m"].get<double>(), 0.05);
  const auto& m = d["methods"]["sp_rigid"];
  EXPECT_EQ(m["note"], "");  // the replayed map is the run's
  EXPECT_EQ(std::to_string(m["frames"].get<int>()), runs.rows[0][runs.column("map_frames")]);
  for (const auto& mesh : {m["meshes"]["advancing_front"], m["reference_meshes"]["tsdf"],
                           d["references"][0]["meshes"]["advancing_front"]}) {
    EXPECT_EQ(mesh["error"]["property"], "error_m");
    const std::string ply = dir + "/" + mesh["ply"].get<std::string>();
    std::ifstream file(ply, std::ios::binary);
    std::string header(400, '\0');
    file.read(header.data(), 400);
    EXPECT_NE(header.find("property float error_m"), std::string::npos) << ply;
  }
  const auto estimated = read_tum_trajectory(dir + "/" + m["trajectory"].get<std::string>());
  EXPECT_EQ(estimated.size(), read_tum_trajectory(dir + "/" + m["groundtruth"].get<std::string>()).size());
  write_results_summary(dir);
  std::ifstream summary_json(dir + "/summary.json");
  EXPECT_EQ(nlohmann::json::parse(summary_json)["meshes"]["meshes"].size(), t.rows.size());
  EXPECT_GT(read_csv(dir + "/meshes/mesher_comparison.csv").rows.size(), 0u);
  // A folder whose config no longer names the dataset: its maps meshed as they are, each row saying why
  // there is no reference.
  std::filesystem::remove(dir + "/config.yaml");
  EXPECT_EQ(mesh_results(dir, o, resolve_data_root()).failed, 0u);
  const CsvTable plain = read_csv(dir + "/meshes/mesh_stats.csv");
  ASSERT_EQ(plain.rows.size(), 1u);
  EXPECT_NE(plain.rows[0][plain.column("note")].find("no reference: dataset tiny is not in the folder's config.yaml"),
            std::string::npos);
}

}  // namespace
}  // namespace rgbd
