// Paper 002 Table 1's measurement: a RANSAC plane through a noisy wall with outliers, and
// wall-to-wall widths of a sampled room: exact walls give the real widths, a wall moved outwards by 5 cm
// gives 5 cm more at every place, a bent wall shows along the wall, and places no point covers are NaN.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "algorithms/blocks/mapping/plane_fit.hpp"
#include "apps/analysis/room_width.hpp"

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

}  // namespace
}  // namespace rgbd
