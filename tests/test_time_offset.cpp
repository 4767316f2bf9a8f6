// The clock-offset diagnostic (apps/analysis/time_offset.hpp) on a trajectory whose stamps lag the
// ground truth by a known 30 ms.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "apps/analysis/time_offset.hpp"
#include "harness/core/error.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/synth/generator.hpp"

using namespace rgbd;

namespace {

/// A hand-held-like camera: it sways on a 0.5 m arc with varying speed and bobs up and down, so a shift in
/// time is no rigid motion of the whole path (the ATE's alignment cannot absorb it).
Pose sway_pose(double t) {
  const double a = 0.8 * std::sin(2.0 * t);
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix() *
               Eigen::AngleAxisd(0.2 * std::sin(5.0 * t), Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.5 * std::sin(a), 0.1 * std::sin(3.0 * t), 0.5 * std::cos(a));
  return T;
}

}  // namespace

TEST(TimeOffset, FindsTheLagOfAPerfectEstimateAndCountsPairsAtTheHarnessOffsetToo) {
  // Ground truth at 100 Hz; the estimate every 40 ms, stamped 30 ms after the pose it holds (a lagging
  // camera clock), e.g. stamp 0.0405 holds the true pose of 0.0105.
  Trajectory gt, est;
  for (int k = 0; k < 300; ++k) gt.push_back({0.01 * k + 0.0005, sway_pose(0.01 * k + 0.0005)});
  for (int i = 2; i < 70; ++i) est.push_back({0.04 * i + 0.0005, sway_pose(0.04 * i + 0.0005 - 0.03)});
  SuccessThresholds success;
  success.max_rot_deg = 0.2;
  TimeOffsetSetting s;
  s.from = -0.05, s.to = 0.01, s.step = 0.01;
  const auto curve = offset_curve(gt, est, success, s);
  ASSERT_EQ(curve.size(), 7u);
  const OffsetPoint* best = &curve[0];
  for (const auto& p : curve) {
    EXPECT_EQ(p.pairs, est.size() - 1) << p.offset;
    if (p.ate_rmse < best->ate_rmse) best = &p;
  }
  EXPECT_NEAR(best->offset, -0.03, 1e-9);
  EXPECT_LT(best->ate_rmse, 1e-9);
  EXPECT_EQ(best->pairs_ok, best->pairs);
  EXPECT_LT(best->rot_median_deg, 1e-6);
  // At 0 (the harness's evaluation) every pose is judged against the truth 30 ms later: errors a perfect
  // registration cannot remove.
  const OffsetPoint& zero = curve[5];
  EXPECT_NEAR(zero.offset, 0.0, 1e-12);
  EXPECT_GT(zero.ate_rmse, 0.005) << zero.ate_rmse;
  EXPECT_GT(zero.rot_median_deg, 0.2) << zero.rot_median_deg;
  EXPECT_LT(zero.pairs_ok, zero.pairs);
  // One offset alone, on or off the grid, is evaluated the same way as the curve's points.
  const OffsetPoint exact = evaluate_offset(gt, est, success, -0.03);
  EXPECT_EQ(exact.pairs_ok, best->pairs_ok);
  EXPECT_DOUBLE_EQ(exact.ate_rmse, best->ate_rmse);
  const OffsetPoint between = evaluate_offset(gt, est, success, -0.0275);  // still matches the -0.03 samples
  EXPECT_LT(between.ate_rmse, 1e-9);
  EXPECT_THROW(offset_curve(gt, est, success, TimeOffsetSetting{0.0, -0.1, 0.01}), InputError);
  // Here the ground truth's 10 ms grid contains every estimate stamp, which reads as written per frame;
  // moved 3.7 ms off that grid it is a clock of its own, as motion capture is.
  Trajectory mocap;
  for (const auto& p : gt) mocap.push_back({p.stamp + 0.0037, p.pose});
  EXPECT_TRUE(ground_truth_has_own_clock(mocap, est));
  EXPECT_FALSE(ground_truth_has_own_clock(gt, est));
  EXPECT_FALSE(ground_truth_has_own_clock(est, est));
}

TEST(TimeOffset, RecoversTheSyntheticKinectsSimulatedGroundTruthClockOffset) {
  // the generator samples its ground truth at 100 Hz on a clock 30 ms late; a perfect estimate
  // (the true pose of each colour frame at the colour frame's stamp: the per-frame ground truth of the
  // same sequence without the offset) must then agree best with it at offset +30 ms, to within 5 ms.
  synth::SequenceConfig c;
  c.scene = "room-4x5";
  c.sensor = "kinect";
  c.frames = 40;
  c.seed = 4;
  const auto root = std::filesystem::temp_directory_path() / "rgbd_time_offset_synthetic";
  std::filesystem::remove_all(root);
  synth::generate_sequence(c, (root / "exact").string());
  c.kinect.groundtruth_offset_s = 0.030;
  c.kinect.groundtruth_rate_hz = 100;
  synth::generate_sequence(c, (root / "late").string());
  const Trajectory estimate = read_tum_trajectory((root / "exact" / "groundtruth.txt").string());
  const Trajectory late = read_tum_trajectory((root / "late" / "groundtruth.txt").string());
  EXPECT_TRUE(ground_truth_has_own_clock(late, estimate));
  TimeOffsetSetting s;  // the command's range (-80 to +40 ms) in 1 ms steps
  s.step = 0.001;
  const auto curve = offset_curve(late, estimate, SuccessThresholds{}, s);
  const OffsetPoint* best = nullptr;
  for (const auto& p : curve)
    if (std::isfinite(p.ate_rmse) && (!best || p.ate_rmse < best->ate_rmse)) best = &p;
  ASSERT_NE(best, nullptr);
  EXPECT_NEAR(best->offset, 0.030, 0.005 + 1e-9);
  std::filesystem::remove_all(root);
}
