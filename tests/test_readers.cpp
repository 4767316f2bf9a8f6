// Every real dataset folder in ../shared/datasets opens with the right camera, frame count and ground
// truth (numbers from each folder's SOURCE.txt).
#include <gtest/gtest.h>

#include "harness/io/dataset.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {
std::pair<float, float> depth_range(const cv::Mat& d) {
  float lo = 1e9f, hi = 0.f;
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u)
      if (const float z = d.at<float>(v, u); z > 0) lo = std::min(lo, z), hi = std::max(hi, z);
  return {lo, hi};
}
}  // namespace

TEST(Readers, TumFr1Xyz) {
  REQUIRE_SHARED_DATASET(dir, "tum_fr1_xyz");
  const Sequence seq = open_dataset(dir);
  EXPECT_EQ(seq.format, "tum");
  EXPECT_EQ(seq.intrinsics.name, "fr1");
  EXPECT_EQ(seq.frames.size(), 234u);        // 240 RGB, 6 without depth within 20 ms (SOURCE.txt)
  EXPECT_EQ(seq.groundtruth.size(), 3000u);  // complete original groundtruth.txt
  size_t with_gt = 0;
  for (const auto& f : seq.frames) with_gt += f.gt_pose.has_value();
  EXPECT_GE(with_gt, 232u);  // 2 RGB frames fall in a mocap gap
  const RgbdFrame f = load_frame(seq, 0);
  const auto [lo, hi] = depth_range(f.depth);
  EXPECT_GT(lo, 0.4f);
  EXPECT_LT(hi, 4.0f);  // SOURCE.txt: 0.58 .. 3.72 m over three frames
  EXPECT_NEAR(cv::countNonZero(f.depth) / double(640 * 480), 0.75, 0.05);
}

TEST(Readers, TumStrideAndRange) {
  REQUIRE_SHARED_DATASET(dir, "tum_fr1_xyz");
  DatasetOptions o;
  o.stride = 5;
  EXPECT_EQ(open_dataset(dir, o).frames.size(), 47u);  // ceil(234 / 5)
  o.stride = 1;
  o.first = 10;
  o.last = 20;
  const Sequence s = open_dataset(dir, o);
  ASSERT_EQ(s.frames.size(), 10u);
  EXPECT_EQ(s.frames[0].stamp, open_dataset(dir).frames[10].stamp);
}

TEST(Readers, TumFr1DeskAndFr3Cabinet) {
  REQUIRE_SHARED_DATASET(desk, "tum_fr1_desk_9frames");
  REQUIRE_SHARED_DATASET(cabinet, "tum_fr3_cabinet_keyframes");
  const Sequence d = open_dataset(desk);
  EXPECT_EQ(d.frames.size(), 9u);
  EXPECT_EQ(d.intrinsics.name, "fr1");
  for (const auto& f : d.frames) EXPECT_TRUE(f.gt_pose);
  const Sequence c = open_dataset(cabinet);
  EXPECT_EQ(c.frames.size(), 58u);
  EXPECT_EQ(c.intrinsics.name, "fr3");
  EXPECT_DOUBLE_EQ(c.intrinsics.fx, 535.4);
  const RgbdFrame f = load_frame(c, 3);  // JPEG colour
  EXPECT_EQ(f.bgr.type(), CV_8UC3);
  EXPECT_TRUE(c.frames[3].gt_pose);
}

TEST(Readers, RedwoodLivingRoom) {
  REQUIRE_SHARED_DATASET(dir, "open3d_test_data_v0.15.1/RGBD");
  const Sequence seq = open_dataset(dir);
  EXPECT_EQ(seq.format, "redwood");
  EXPECT_EQ(seq.frames.size(), 5u);
  EXPECT_EQ(seq.groundtruth.size(), 5u);
  EXPECT_DOUBLE_EQ(seq.intrinsics.fx, 525.0);
  EXPECT_DOUBLE_EQ(seq.intrinsics.cx, 319.5);
  EXPECT_DOUBLE_EQ(seq.intrinsics.depth_scale, 1000.0);
  const RgbdFrame f = load_frame(seq, 1);
  const auto [lo, hi] = depth_range(f.depth);
  EXPECT_GT(lo, 0.1f);
  EXPECT_LT(hi, 10.0f);
  ASSERT_TRUE(seq.frames[1].gt_pose);
}
