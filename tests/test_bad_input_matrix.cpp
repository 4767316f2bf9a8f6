// The rest of the bad-input matrix (test_bad_input.cpp has the dataset- and run-level cases):
// truncated PNG and JPEG, malformed Redwood .log lines, NaN, zero-quaternion, repeated and unordered
// lines in trajectories, non-finite points in clouds, too few or collinear correspondences, a blank wall. Each input
// gives an error naming it and the problem, or is handled as the TUM tools handle it.
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/blocks/estimate/rigid_transform.hpp"
#include "algorithms/blocks/meshing/cloud_io.hpp"
#include "algorithms/methods.hpp"
#include "harness/core/error.hpp"
#include "harness/io/dataset.hpp"
#include "harness/io/image_io.hpp"
#include "harness/io/ply_writer.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/registry/registry.hpp"
#include "harness/synth/generator.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

template <typename F>
std::string input_error(F&& f) {
  return test::input_error_message(std::forward<F>(f));
}

}  // namespace

TEST(BadInputMatrix, TruncatedPngAndJpegAreNamed) {
  const std::string dir = test::scratch_dir("images");
  const Intrinsics K = synth::synthetic_intrinsics();
  cv::Mat image(K.height, K.width, CV_8UC3);
  cv::randu(image, 0, 255);
  for (const char* ext : {".png", ".jpg"}) {
    std::vector<uchar> bytes;
    cv::imencode(ext, image, bytes);
    const std::string whole = dir + "/whole" + ext, cut = dir + "/truncated" + ext;
    write(whole, std::string(bytes.begin(), bytes.end()));
    write(cut, std::string(bytes.begin(), bytes.begin() + bytes.size() / 3));
    EXPECT_EQ(read_color_image(whole, K).cols, K.width) << ext;
    const std::string why = input_error([&] { read_color_image(cut, K); });
    EXPECT_NE(why.find("truncated" + std::string(ext)), std::string::npos) << ext << ": " << why;
  }
  // A depth image cut short fails the same way.
  cv::Mat depth(K.height, K.width, CV_16UC1, cv::Scalar(5000));
  std::vector<uchar> bytes;
  cv::imencode(".png", depth, bytes);
  const std::string cut = write(dir + "/depth_cut.png", std::string(bytes.begin(), bytes.begin() + bytes.size() / 2));
  EXPECT_NE(input_error([&] { read_depth_image(cut, K); }).find("depth_cut.png"), std::string::npos);
}

TEST(BadInputMatrix, MalformedRedwoodLogLinesNameFileAndLine) {
  const std::string dir = test::scratch_dir("log");
  const std::string good = write(dir + "/good.log", "0 0 1\n1 0 0 0.5\n0 1 0 0\n0 0 1 2\n0 0 0 1\n");
  ASSERT_EQ(read_redwood_log(good).size(), 1u);
  EXPECT_DOUBLE_EQ(read_redwood_log(good)[0].translation().x(), 0.5);
  const std::string cut = write(dir + "/cut.log", "0 0 1\n1 0 0 0.5\n0 1 0 0\n");
  EXPECT_NE(input_error([&] { read_redwood_log(cut); }).find("cut.log:3: truncated 4x4 matrix"), std::string::npos);
  const std::string word = write(dir + "/word.log", "0 0 1\n1 0 0 0.5\n0 1 zero 0\n0 0 1 2\n0 0 0 1\n");
  EXPECT_NE(input_error([&] { read_redwood_log(word); }).find("word.log:3: expected 4 numbers"), std::string::npos);
  EXPECT_NE(input_error([&] { read_redwood_log(dir + "/none.log"); }).find("none.log: cannot open"), std::string::npos);
}

TEST(BadInputMatrix, TrajectoryLinesAreReadAsTheTumToolsReadThem) {
  const std::string dir = test::scratch_dir("trajectory");
  // Unordered stamps are sorted; a repeated stamp keeps its last line (the scripts' dict); NaN lines and
  // zero quaternions are skipped with a warning; a word where a number belongs is an error with the line.
  const std::string path = write(dir + "/gt.txt",
                                 "# stamp tx ty tz qx qy qz qw\n"
                                 "3.0 3 0 0 0 0 0 1\n"
                                 "1.0 1 0 0 0 0 0 1\n"
                                 "2.0 nan 0 0 0 0 0 1\n"
                                 "1.0 7 0 0 0 0 0 1\n"
                                 "4.0 4 0 0 0 0 0 0\n");
  testing::internal::CaptureStderr();
  const Trajectory t = read_tum_trajectory(path);
  const std::string warnings = testing::internal::GetCapturedStderr();
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0].stamp, 1.0);
  EXPECT_DOUBLE_EQ(t[0].pose.translation().x(), 7.0);  // the later of the two lines at 1.0
  EXPECT_DOUBLE_EQ(t[1].stamp, 3.0);
  EXPECT_NE(warnings.find("gt.txt:4: NaN in pose, line skipped"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("gt.txt:6: zero quaternion, line skipped"), std::string::npos) << warnings;
  const std::string bad = write(dir + "/bad.txt", "1.0 1 0 0 0 0 0 1\n2.0 1 0 x 0 0 0 1\n");
  EXPECT_NE(input_error([&] { read_tum_trajectory(bad); }).find("bad.txt:2: pose values are not numbers"),
            std::string::npos);
}

TEST(BadInputMatrix, NonFinitePointsInACloudAreDroppedAndAnAllNanCloudIsNamed) {
  const std::string dir = test::scratch_dir("cloud");
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  write_ply(dir + "/mixed.ply",
            {{Eigen::Vector3f(0, 0, 1)}, {Eigen::Vector3f(nan, 0, 1)}, {Eigen::Vector3f(0, inf, 1)}});
  EXPECT_EQ(blocks::read_colored_cloud(dir + "/mixed.ply").size(), 1u);
  write_ply(dir + "/nan.ply", {{Eigen::Vector3f(nan, nan, nan)}});
  EXPECT_NE(input_error([&] {
              blocks::read_colored_cloud(dir + "/nan.ply");
            }).find("nan.ply: the cloud holds no finite point"),
            std::string::npos);
  write(dir + "/words.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\nhello\n");
  EXPECT_NE(input_error([&] {
              blocks::read_colored_cloud(dir + "/words.ply");
            }).find("words.ply: not a readable point cloud"),
            std::string::npos);
}

TEST(BadInputMatrix, TooFewOrCollinearCorrespondencesGiveNoTransformAndAReason) {
  std::string why;
  const std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(blocks::estimate_rigid(two, two, &why));
  EXPECT_FALSE(why.empty());
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  why.clear();
  EXPECT_FALSE(blocks::estimate_rigid(line, line, &why));  // rotation about the line is free
  EXPECT_NE(why.find("collinear"), std::string::npos) << why;
  // A planar wall's points determine a rigid motion (not an affine one: see AffineEstimate tests).
  const std::vector<Eigen::Vector3d> wall = {{0, 0, 2}, {1, 0, 2}, {0, 1, 2}, {1, 1, 2}};
  std::vector<Eigen::Vector3d> moved;
  for (const auto& p : wall) moved.push_back(p + Eigen::Vector3d(0.1, 0, 0));
  const auto T = blocks::estimate_rigid(wall, moved);
  ASSERT_TRUE(T);
  EXPECT_NEAR(T->translation().x(), 0.1, 1e-9);
}

// A blank planar wall (uniform colour, constant depth): no method can register it. Feature methods find no
// keypoints and say so; the pair fails with that reason instead of returning a made-up motion.
TEST(BadInputMatrix, ABlankPlanarWallFailsThePairWithAReason) {
  Registry reg;
  register_builtin_methods(reg);
  const Intrinsics K = synth::synthetic_intrinsics();
  RgbdFrame wall;
  wall.bgr = cv::Mat(K.height, K.width, CV_8UC3, cv::Scalar(128, 128, 128));
  wall.depth = cv::Mat(K.height, K.width, CV_32FC1, cv::Scalar(2.0f));
  for (const char* key : {"sift_projection", "surf_ndt", "sift_fpfh_icp"}) {
    const auto method = reg.create(key, {});
    StageTimes times;
    std::unique_ptr<PreparedFrame> a, b;
    try {
      a = method->prepare(wall, K, times);
      b = method->prepare(wall, K, times);
    } catch (const std::exception& e) {  // refusing the frame is as good: the runner marks it failed
      EXPECT_FALSE(std::string(e.what()).empty()) << key;
      continue;
    }
    PairContext ctx{0, 1, 1, &K};
    const PairResult r = method->register_pair(*a, *b, ctx);
    EXPECT_FALSE(r.ok) << key;
    EXPECT_FALSE(r.failure.empty()) << key;
  }
}
