// Paper 002 Table 1's measurement (issue 8): a RANSAC plane through a noisy wall with outliers, and
// wall-to-wall widths of a sampled room: exact walls give the real widths, a wall moved outwards by 5 cm
// gives 5 cm more at every place, a bent wall shows along the wall, and places no point covers are NaN.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "algorithms/blocks/mapping/plane_fit.hpp"
#include "harness/analysis/room_width.hpp"

namespace rgbd {
namespace {

/// Points on the four walls of `scene`, 2 cm apart, with Gaussian noise; wall +x moved by shift(y).
std::vector<Eigen::Vector3d> sample_walls(const synth::Scene& scene, double sigma,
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
  // No points on one wall: nothing to measure there.
  auto pts = sample_walls(scene, 0.005);
  pts.erase(std::remove_if(pts.begin(), pts.end(), [](const Eigen::Vector3d& p) { return p.x() > 6.5; }), pts.end());
  for (const auto& w : measure_room_widths(pts, scene))
    if (w.walls == "x") EXPECT_TRUE(std::isnan(w.measured_m));
}

}  // namespace
}  // namespace rgbd
