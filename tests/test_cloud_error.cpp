// Paper 004 sec. 7.2's cloud error: the displacement of each depth point between its estimated
// and its true placement. The true trajectory gives zero, whatever world frame it is written in; a
// trajectory whose every pose after the first is 2 cm off along one world axis gives that 2 cm, expressed
// in the first camera's axes, averaged over the frames that carry it; a trajectory sharing no stamp with
// the frames is an input error.
#include <cmath>

#include <gtest/gtest.h>

#include "apps/analysis/cloud_error.hpp"
#include "harness/io/dataset.hpp"
#include "harness/synth/generator.hpp"
#include "test_support.hpp"

namespace rgbd {
namespace {

Sequence sequence() {
  synth::SequenceConfig c;
  c.scene = "room-4x5";
  c.trajectory = "handheld";
  c.frames = 6;
  c.seed = 8;
  return open_dataset(test::synthetic_sequence(c, "cloud_error_6"));
}

Trajectory true_trajectory(const Sequence& seq, const Pose& world = Pose::Identity()) {
  Trajectory t;
  for (const auto& f : seq.frames) t.push_back({f.stamp, world * *f.gt_pose});
  return t;
}

TEST(CloudError, TheTrueTrajectoryPlacesEveryPointWhereItBelongs) {
  const Sequence seq = sequence();
  const CloudError e = cloud_error(seq, true_trajectory(seq));
  EXPECT_EQ(e.frames, 6u);
  EXPECT_GT(e.points, 6u * 3000u);
  EXPECT_LT(e.mean_norm, 1e-9);
  // Another world frame is only another anchor: still zero.
  Pose world = Pose::Identity();
  world.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  world.translation() = Eigen::Vector3d(5, -2, 1);
  EXPECT_LT(cloud_error(seq, true_trajectory(seq, world)).mean_norm, 1e-9);
}

TEST(CloudError, AnOffsetAfterTheFirstFrameShowsInTheFirstCamerasAxes) {
  const Sequence seq = sequence();
  Trajectory est = true_trajectory(seq);
  const Eigen::Vector3d offset(0.02, 0, 0);  // world x
  for (size_t i = 1; i < est.size(); ++i) est[i].pose.translation() += offset;
  const CloudError e = cloud_error(seq, est);
  // Every point of frames 1..5 moves by the offset, none of frame 0's. Per frame the point count is
  // nearly the same (full depth on a synthetic room), so the mean is close to 5/6 of it.
  const Eigen::Vector3d in_first_camera = seq.frames[0].gt_pose->rotation().transpose() * offset;
  const double share = 5.0 / 6.0;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(e.mean_abs[a], std::abs(in_first_camera[a]) * share, 0.001) << "axis " << a;
  EXPECT_NEAR(e.mean_norm, 0.02 * share, 0.001);
  EXPECT_NEAR(e.rms_norm, 0.02 * std::sqrt(share), 0.001);
}

TEST(CloudError, ATrajectoryOfOtherStampsIsAnInputError) {
  const Sequence seq = sequence();
  Trajectory est = true_trajectory(seq);
  for (auto& p : est) p.stamp += 1000;
  EXPECT_NE(test::input_error_message([&] { cloud_error(seq, est); }).find("no estimated pose shares a stamp"),
            std::string::npos);
}

}  // namespace
}  // namespace rgbd
