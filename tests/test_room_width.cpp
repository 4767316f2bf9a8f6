// Paper 002 Table 1's measurement: a RANSAC plane through a noisy wall with outliers, and
// wall-to-wall widths of a sampled room: exact walls give the real widths, a wall moved outwards by 5 cm
// gives 5 cm more at every place, a bent wall shows along the wall, and places no point covers are NaN.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include <gtest/gtest.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/sample_consensus/sac_model_plane.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "algorithms/blocks/mapping/plane_fit.hpp"
#include "analysis_support.hpp"
#include "apps/analysis/room_width.hpp"
#include "harness/io/data_root.hpp"
#include "harness/results/experiment.hpp"
#include "test_support.hpp"

namespace rgbd {
namespace {

/// Points on the four walls of `scene`, 2 cm apart, with Gaussian noise; wall +x moved by shift(y).
std::vector<Eigen::Vector3d> sample_walls(
    const synth::Scene& scene, double sigma,
    const std::function<double(double)>& shift_plus_x = [](double) { return 0.0; }) {
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d lo = scene.room_min, hi = scene.room_max;
  for (double z = lo.z(); z <= hi.z(); z += 0.02) {
    for (double y = lo.y(); y <= hi.y(); y += 0.02) {
      pts.emplace_back(lo.x() + noise(rng), y, z);
      pts.emplace_back(hi.x() + shift_plus_x(y) + noise(rng), y, z);
    }
    for (double x = lo.x(); x <= hi.x(); x += 0.02) {
      pts.emplace_back(x, lo.y() + noise(rng), z);
      pts.emplace_back(x, hi.y() + noise(rng), z);
    }
  }
  return pts;
}

synth::Scene room(double width, double length) {
  synth::Scene s;
  s.room_min = Eigen::Vector3d::Zero();
  s.room_max = Eigen::Vector3d(width, length, 3.0);
  return s;
}

TEST(PlaneFit, FindsANoisyPlaneAmongOutliers) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-2, 2);
  std::normal_distribution<double> noise(0, 0.005);
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.1, 1.0).normalized();
  const double offset = -0.7;  // n . x = 0.7
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 2000; ++i) {
    Eigen::Vector3d p(u(rng), u(rng), 0);
    p.z() = (-offset - n.x() * p.x() - n.y() * p.y()) / n.z();
    pts.push_back(p + n * noise(rng));
  }
  for (int i = 0; i < 800; ++i) pts.emplace_back(u(rng), u(rng), u(rng));  // 29% outliers
  const auto r = blocks::PlaneFit{}.fit(pts);
  ASSERT_TRUE(r.ok);
  const double sign = r.normal.dot(n) < 0 ? -1 : 1;
  EXPECT_LT(std::acos(std::min(1.0, sign * r.normal.dot(n))) * 180 / M_PI, 0.5);
  EXPECT_NEAR(sign * r.offset, offset, 0.005);
  EXPECT_GE(r.inliers.size(), 2000u);  // every plane point, plus outliers that fall inside the 3 cm band
  EXPECT_LT(r.inliers.size(), 2100u);
  EXPECT_FALSE(blocks::PlaneFit{}.fit({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}).ok);
}

TEST(PlaneFit, SegmentsPlanesLargestFirstWithoutSharingPoints) {
  // Three exact planes of 2500, 1600 and 900 points (50x50, 40x40, 30x30 grids 2 cm apart) and nothing
  // else: three planes in that order, each with exactly its own points; a fourth needs >= 100 points.
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) pts.emplace_back(0.02 * i, 0.02 * j, 0.0);  // z = 0
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) pts.emplace_back(2.0, 0.02 * i, 0.5 + 0.02 * j);  // x = 2
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) pts.emplace_back(0.02 * i, 3.0, 0.5 + 0.02 * j);  // y = 3
  const auto planes = blocks::PlaneFit{}.segment(pts, 10, 100);
  ASSERT_EQ(planes.size(), 3u);
  const size_t sizes[3] = {2500, 1600, 900}, first[3] = {0, 2500, 4100};
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(planes[k].inliers.size(), sizes[k]) << k;
    EXPECT_EQ(size_t(*std::min_element(planes[k].inliers.begin(), planes[k].inliers.end())), first[k]) << k;
  }
  EXPECT_NEAR(std::abs(planes[1].normal.x()), 1.0, 1e-9);
  EXPECT_EQ(blocks::PlaneFit{}.segment(pts, 2, 100).size(), 2u);
}

/// The reference PlaneFit::fit follows: PCL's SACSegmentation (plane, RANSAC, optimised coefficients) as is.
blocks::PlaneFit::Result pcl_segmentation(const std::vector<Eigen::Vector3d>& points, const blocks::PlaneFit& fit) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(fit.setting.distance_threshold);
  seg.setMaxIterations(fit.setting.max_iterations);
  seg.setOptimizeCoefficients(true);
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients c;
  seg.segment(inliers, c);
  blocks::PlaneFit::Result r;
  if (inliers.indices.size() < 3 || c.values.size() != 4) return r;
  const Eigen::Vector3d n(c.values[0], c.values[1], c.values[2]);
  r.ok = true;
  r.normal = n.normalized();
  r.offset = c.values[3] / n.norm();
  r.inliers = inliers.indices;
  return r;
}

// RANSAC's inlier count equals PCL's for random planes through a cloud, and for points within an ulp of the
// threshold on either side (the band's edge: PCL compares the float distance with the double threshold).
TEST(PlaneFit, CountsThePointsPclCountsToThePoint) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-3, 3);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i < 20000; ++i) cloud->push_back(pcl::PointXYZ(u(rng), u(rng), 0.1f * u(rng)));
  const float edge = float(0.03);
  for (const float z : {std::nextafter(edge, 0.f), edge, std::nextafter(edge, 1.f), -edge, 0.03f * 1.0000001f})
    for (int i = 0; i < 50; ++i) cloud->push_back(pcl::PointXYZ(u(rng), u(rng), z));
  std::vector<Eigen::Vector4f> planes = {{0, 0, 1, 0}, {0, 0, -1, 0}};
  std::uniform_real_distribution<double> ulps(-4e-9, 4e-9);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3f n = Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized();
    planes.emplace_back(n.x(), n.y(), n.z(), 0.1f * u(rng));
    // Points 3 cm (+- a few ulps) off this tilted plane: where the order of the float additions decides.
    for (int i = 0; i < 100; ++i) {
      const Eigen::Vector3d on = Eigen::Vector3d(u(rng), u(rng), u(rng)), nd = n.cast<double>();
      const Eigen::Vector3d p = on - nd * (nd.dot(on) + planes.back()[3]) + nd * ((i % 2 ? 1 : -1) * 0.03 + ulps(rng));
      cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
    }
  }
  std::vector<float> x, y, z;
  for (const auto& p : *cloud) x.push_back(p.x), y.push_back(p.y), z.push_back(p.z);
  const pcl::SampleConsensusModelPlane<pcl::PointXYZ> pcl_model(cloud);
  for (const double threshold : {0.03, 0.05, double(edge)})
    for (const auto& plane : planes) {
      const Eigen::VectorXf c = plane;
      ASSERT_EQ(blocks::count_plane_inliers(x.data(), y.data(), z.data(), x.size(), plane, threshold),
                pcl_model.countWithinDistance(c, threshold))
          << "plane " << plane.transpose() << ", threshold " << threshold;
    }
}

// PlaneFit counts RANSAC's inliers itself (faster than PCL's count) with PCL's arithmetic: on a noisy room with
// clutter and with points placed on the inlier band's edge, every plane of a sequential segmentation is PCL's to
// the bit, inliers and coefficients.
TEST(PlaneFit, GivesPclsSegmentationToTheBit) {
  auto pts = sample_walls(room(4, 5), 0.01);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 4);
  for (int i = 0; i < 3000; ++i) pts.emplace_back(u(rng), 1.25 * u(rng), 0.75 * u(rng));  // clutter
  // Points at the band's edge of the floor plane z = 0: float distances within a few ulps of the threshold.
  for (int k = -40; k <= 40; ++k)
    pts.emplace_back(0.05 * (k + 40), 2.0, k == 0 ? 0.03f : std::nextafter(0.03f, k < 0 ? 0.f : 1.f));
  for (int k = 0; k < 2000; ++k) pts.emplace_back(0.002 * k, 0.003 * k, 0.0);  // the floor
  const blocks::PlaneFit fit;
  std::vector<int> rest(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) rest[i] = int(i);
  const auto planes = fit.segment(pts, 6, 200);
  ASSERT_GE(planes.size(), 4u);
  for (size_t k = 0; k < planes.size(); ++k) {  // the reference, sequentially on what is left
    std::vector<Eigen::Vector3d> remaining;
    for (int i : rest) remaining.push_back(pts[size_t(i)]);
    const auto ref = pcl_segmentation(remaining, fit);
    ASSERT_TRUE(ref.ok) << "plane " << k;
    std::vector<int> ref_inliers;
    for (int i : ref.inliers) ref_inliers.push_back(rest[size_t(i)]);
    EXPECT_EQ(planes[k].inliers, ref_inliers) << "plane " << k;
    EXPECT_EQ(planes[k].normal, ref.normal) << "plane " << k;
    EXPECT_EQ(planes[k].offset, ref.offset) << "plane " << k;
    std::vector<char> taken(pts.size(), 0);
    for (int i : ref_inliers) taken[size_t(i)] = 1;
    std::vector<int> next;
    for (int i : rest)
      if (!taken[size_t(i)]) next.push_back(i);
    rest.swap(next);
  }
}

TEST(RoomWidth, ExactWallsGiveTheRealWidthAtEveryPlace) {
  const auto scene = room(7, 10);
  const auto widths = measure_room_widths(sample_walls(scene, 0.01), scene);
  ASSERT_EQ(widths.size(), 20u);  // 10 places x 2 wall pairs
  for (const auto& w : widths) {
    EXPECT_NEAR(w.measured_m, w.walls == "x" ? 7.0 : 10.0, 0.002) << w.walls << " " << w.place;
    EXPECT_EQ(w.real_m, w.walls == "x" ? 7.0 : 10.0);
    EXPECT_GT(w.points_a, 100u);
  }
}

TEST(RoomWidth, AShiftedOrBentWallShowsWhereItIs) {
  const auto scene = room(7, 10);
  // +x wall 5 cm out: every x width reads 7.05; y widths unchanged.
  for (const auto& w : measure_room_widths(sample_walls(scene, 0.005, [](double) { return 0.05; }), scene))
    EXPECT_NEAR(w.measured_m, w.walls == "x" ? 7.05 : 10.0, 0.002) << w.walls << " " << w.place;
  // Bent: 1 cm per metre along y; the plane fit takes the mean direction, each slice its own place.
  const auto bent = measure_room_widths(sample_walls(scene, 0.002, [](double y) { return 0.01 * (y - 5); }), scene);
  for (const auto& w : bent)
    if (w.walls == "x") EXPECT_NEAR(w.measured_m, 7.0 + 0.01 * (w.along_m - 5), 0.003) << w.place;
  // No points on one wall: nothing to measure there, and the reason is given.
  auto pts = sample_walls(scene, 0.005);
  pts.erase(std::remove_if(pts.begin(), pts.end(), [](const Eigen::Vector3d& p) { return p.x() > 6.5; }), pts.end());
  for (const auto& w : measure_room_widths(pts, scene))
    if (w.walls == "x") {
      EXPECT_TRUE(std::isnan(w.measured_m));
      EXPECT_NE(w.why.find("no plane found for the wall at x = 7.00"), std::string::npos) << w.why;
    }
}

TEST(RoomWidth, WallsAreFoundInTheMapNotNearWhereTheyShouldBe) {
  // The old measurement took wall points within 30 cm of the true wall, so a map
  // whose wall sits 40 cm out had no points there (NaN) or only stray ones. Segmented planes find it
  // wherever it is; the ground truth only says which wall it is.
  const auto scene = room(7, 10);
  for (const auto& w : measure_room_widths(sample_walls(scene, 0.005, [](double) { return 0.40; }), scene))
    EXPECT_NEAR(w.measured_m, w.walls == "x" ? 7.40 : 10.0, 0.003) << w.walls << " " << w.place << " " << w.why;
  // A cabinet front 35 cm in front of the -x wall, 1 m wide: a smaller plane, not the wall. The wall's
  // slices behind it still measure 7 m (the cabinet hides nothing in this point sample).
  auto pts = sample_walls(scene, 0.005);
  for (double z = 0; z <= 2.0; z += 0.02)
    for (double y = 4.0; y <= 5.0; y += 0.02) pts.emplace_back(0.35, y, z);
  for (const auto& w : measure_room_widths(pts, scene))
    EXPECT_NEAR(w.measured_m, w.walls == "x" ? 7.0 : 10.0, 0.003) << w.walls << " " << w.place;
  // Only part of a wall seen: the places it does not cover are unmeasured and say why.
  pts = sample_walls(scene, 0.005);
  pts.erase(std::remove_if(pts.begin(), pts.end(), [](const Eigen::Vector3d& p) { return p.x() > 6.9 && p.y() > 5.5; }),
            pts.end());
  int unmeasured = 0;
  for (const auto& w : measure_room_widths(pts, scene))
    if (w.walls == "x" && std::isnan(w.measured_m)) {
      ++unmeasured;
      EXPECT_GT(w.along_m, 5.5);
      EXPECT_NE(w.why.find("no wall point in the slice on the far wall"), std::string::npos) << w.why;
    }
  EXPECT_EQ(unmeasured, 4);  // the places at 6.5, 7.5, 8.5 and 9.5 m (the one at 5.5 m still has points)
}

// A map that cannot be read is named in the table and counted apart, and the others are still measured, so
// `rgbd-bench room-width` can exit 2 ("some items failed") rather than 0.
TEST(RoomWidth, AnUnreadableMapIsNamedAndCountedAndTheOthersMeasured) {
  const std::string out = test::scratch_dir("two_maps");
  const Experiment ex = parse_experiment(R"(
name: room_width_test
seed: 3
threads: [1]
map: {min_translation: 0.02, voxel: 0.05}
datasets:
  - name: tiny
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 6, seed: 2}
methods:
  - {method: sift_projection, label: sp_a}
  - {method: sift_projection, label: sp_b, params: {estimator: rigid}}
)",
                                         "room_width_test.yaml", resolve_data_root(), out + "/data");
  ASSERT_EQ(test::run_with_analysis_steps(ex, out), 0u);
  std::string broken;
  for (const auto& f : std::filesystem::directory_iterator(std::filesystem::path(out) / "maps"))
    if (f.path().filename().string().rfind("sp_b__", 0) == 0) broken = f.path().string();
  ASSERT_FALSE(broken.empty());
  std::ofstream(broken, std::ios::trunc) << "not a ply file\n";
  const RoomWidthCounts n = room_width_report(out, resolve_data_root());
  EXPECT_EQ(n.measured, 1u);
  EXPECT_EQ(n.failed, 1u);
  const std::string md = test::read_text(out + "/room_width.md");
  EXPECT_NE(md.find("| sp_b | tiny | – | not measured: "), std::string::npos) << md;
  EXPECT_NE(md.find("| sp_a | tiny |"), std::string::npos) << md;
}

}  // namespace
}  // namespace rgbd
