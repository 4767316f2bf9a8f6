// Map fusion: paper 000's 10 cm insertion rule and the voxel-downsampled model written as PLY.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "algorithms/blocks/mapping/fuse_map.hpp"
#include "test_support.hpp"

using namespace rgbd;

TEST(MapFusion, InsertsAFrameOnlyAfterTenCentimetresAndDownsamples) {
  Intrinsics K;
  RgbdFrame wall;  // a flat wall 2 m ahead, one colour
  wall.depth = cv::Mat(480, 640, CV_32F, cv::Scalar(2.0f));
  wall.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(10, 20, 30));
  std::vector<Pose> poses;
  for (double x : {0.0, 0.05, 0.12, 0.15, 0.30}) {
    Pose T = Pose::Identity();
    T.translation().x() = x;
    poses.push_back(T);
  }
  std::vector<size_t> loaded;
  blocks::MapFusion fusion;
  const auto r = fusion.fuse(poses, [&](size_t i) { loaded.push_back(i); return wall; }, K);
  EXPECT_EQ(loaded, (std::vector<size_t>{0, 2, 4}));  // 0.05 and 0.15 are within 10 cm of the last insert
  EXPECT_EQ(r.frames_fused, 3u);
  // The wall spans x in [-1.22, 1.22] + 0.30 at z = 2; a 2 cm grid keeps about one point per 4 cm^2.
  ASSERT_FALSE(r.points.empty());
  EXPECT_LT(r.points.size(), 3u * 640 * 480 / 16);
  for (const auto& p : r.points) {
    EXPECT_NEAR(p.xyz.z(), 2.0f, 1e-4f);
    EXPECT_EQ(p.r, 30);
    EXPECT_EQ(p.b, 10);
  }
  const std::string path = test::scratch_dir("ply") + "/map.ply";
  write_ply(path, r.points);
  std::ifstream in(path, std::ios::binary);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "ply");
  EXPECT_EQ(std::filesystem::file_size(path) > r.points.size() * 15, true);
}
