// Map fusion: paper 000's 10 cm insertion rule and the voxel-downsampled model written as PLY.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "algorithms/blocks/mapping/fuse_map.hpp"
#include "algorithms/blocks/mapping/greedy_triangulation.hpp"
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
  const auto r = fusion.fuse(
      poses,
      [&](size_t i) {
        loaded.push_back(i);
        return wall;
      },
      K);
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

TEST(GreedyTriangulation, MeshesAFlatGridWithTwoTrianglesPerCellAndWritesPly) {
  // A 1 m x 1 m grid every 2 cm: 49 x 49 cells, ideally 2 triangles each.
  std::vector<ColoredPoint> grid;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) grid.push_back({Eigen::Vector3f(0.02f * i, 0.02f * j, 1.0f), 200, 100, 50});
  blocks::GreedyTriangulation mesher;
  mesher.setting.search_radius = 0.05;
  const auto faces = mesher.triangulate(grid);
  EXPECT_GT(faces.size(), size_t(0.9 * 2 * 49 * 49));
  EXPECT_LT(faces.size(), size_t(1.1 * 2 * 49 * 49));
  for (const auto& f : faces)
    for (uint32_t v : f.v) ASSERT_LT(v, grid.size());
  EXPECT_TRUE(mesher.triangulate({grid[0], grid[1]}).empty());
  const std::string path = test::scratch_dir("mesh") + "/grid_mesh.ply";
  write_ply_mesh(path, grid, faces);
  std::ifstream in(path, std::ios::binary);
  std::string header, line;
  while (std::getline(in, line) && line != "end_header") header += line + "\n";
  EXPECT_NE(header.find("element vertex 2500"), std::string::npos);
  EXPECT_NE(header.find("element face " + std::to_string(faces.size())), std::string::npos);
  const auto expected = header.size() + std::string("end_header\n").size() + 2500 * 15 + faces.size() * 13;
  EXPECT_EQ(std::filesystem::file_size(path), expected);
}
