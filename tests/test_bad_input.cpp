// Bad input gets a clear message naming the input, the frame or pair is marked failed, the rest runs.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/methods.hpp"
#include "harness/core/error.hpp"
#include "harness/io/dataset.hpp"
#include "harness/registry/registry.hpp"
#include "harness/runner/runner.hpp"
#include "test_support.hpp"

using namespace rgbd;
namespace fs = std::filesystem;

namespace {

/// A private copy of a 6-frame synthetic sequence that a test may damage.
std::string damaged_copy() {
  synth::SequenceConfig c;
  c.scene = "room-4x5";
  c.frames = 6;
  c.seed = 11;
  const std::string clean = test::synthetic_sequence(c, "bad_input_clean");
  const std::string dir = test::scratch_dir("copy") + "/seq";
  fs::copy(clean, dir, fs::copy_options::recursive);
  return dir;
}

std::string frame_file(const Sequence& s, size_t i, bool depth) {
  return depth ? s.frames[i].depth_path : s.frames[i].rgb_path;
}

CellResult run_sift(const std::string& dir) {
  Registry reg;
  register_builtin_methods(reg);
  const auto m = reg.create("sift_projection", {{"estimator", "rigid"}});
  return run_cell(*m, open_dataset(dir), RunOptions{});
}

}  // namespace

TEST(BadInput, MissingFolderIsNamed) {
  try {
    open_dataset("/nonexistent/tum_fr1_xyz");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "dataset folder /nonexistent/tum_fr1_xyz: not found");
  }
}

TEST(BadInput, FolderWithoutKnownLayoutIsNamed) {
  const std::string dir = test::scratch_dir("empty");
  try {
    open_dataset(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no known layout"), std::string::npos);
  }
}

TEST(BadInput, MissingCorruptAndWrongSizeFramesFailAloneAndTheRunCarriesOn) {
  const std::string dir = damaged_copy();
  const Sequence seq = open_dataset(dir);
  const std::string missing = frame_file(seq, 1, false), corrupt = frame_file(seq, 3, true),
                    small = frame_file(seq, 4, true);
  fs::remove(missing);
  std::ofstream(corrupt, std::ios::trunc) << "\x89PNG\r\n\x1a\ngarbage";
  cv::imwrite(small, cv::Mat(240, 320, CV_16UC1, cv::Scalar(5000)));

  const CellResult r = run_sift(dir);
  ASSERT_EQ(r.frames.size(), 6u);
  EXPECT_FALSE(r.frames[1].ok);
  EXPECT_NE(r.frames[1].failure.find(missing + ": file not found"), std::string::npos) << r.frames[1].failure;
  EXPECT_FALSE(r.frames[3].ok);
  EXPECT_NE(r.frames[3].failure.find(corrupt), std::string::npos);
  EXPECT_NE(r.frames[3].failure.find("cannot be decoded"), std::string::npos);
  EXPECT_FALSE(r.frames[4].ok);
  EXPECT_NE(r.frames[4].failure.find("size 320x240, expected 640x480"), std::string::npos) << r.frames[4].failure;
  // Frames 0, 2, 5 remain and are chained across the gaps: 2 pairs, 3 poses.
  EXPECT_TRUE(r.frames[0].ok && r.frames[2].ok && r.frames[5].ok);
  EXPECT_EQ(r.pairs.size(), 2u);
  EXPECT_EQ(r.trajectory.size(), 3u);
}

TEST(BadInput, AllZeroDepthFailsThePairWithAReason) {
  const std::string dir = damaged_copy();
  const Sequence seq = open_dataset(dir);
  cv::imwrite(frame_file(seq, 2, true), cv::Mat(480, 640, CV_16UC1, cv::Scalar(0)));
  const CellResult r = run_sift(dir);
  ASSERT_EQ(r.pairs.size(), 5u);
  EXPECT_FALSE(r.pairs[1].result.ok);  // (1, 2)
  EXPECT_NE(r.pairs[1].result.failure.find("only 0 matches with depth"), std::string::npos)
      << r.pairs[1].result.failure;
  EXPECT_FALSE(r.pairs[2].result.ok);  // (2, 3)
  EXPECT_TRUE(r.pairs[0].result.ok);
  EXPECT_TRUE(r.pairs[3].result.ok);
}

TEST(BadInput, MalformedListLineAndEightBitDepthAreNamed) {
  const std::string dir = damaged_copy();
  {
    std::ofstream(dir + "/rgb.txt", std::ios::app) << "not_a_stamp rgb/x.png\n";
    try {
      open_dataset(dir);
      FAIL();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("rgb.txt:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'not_a_stamp' is not a number"), std::string::npos) << e.what();
    }
  }
  const std::string dir2 = damaged_copy();
  const Sequence seq = open_dataset(dir2);
  cv::imwrite(frame_file(seq, 0, true), cv::Mat(480, 640, CV_8UC1, cv::Scalar(40)));
  const CellResult r = run_sift(dir2);
  EXPECT_FALSE(r.frames[0].ok);
  EXPECT_NE(r.frames[0].failure.find("8-bit"), std::string::npos) << r.frames[0].failure;
  EXPECT_EQ(r.pairs.size(), 4u);
}

TEST(BadInput, IdenticalFramesGiveIdentity) {
  const std::string dir = damaged_copy();
  const Sequence seq = open_dataset(dir);
  fs::copy_file(frame_file(seq, 0, false), frame_file(seq, 1, false), fs::copy_options::overwrite_existing);
  fs::copy_file(frame_file(seq, 0, true), frame_file(seq, 1, true), fs::copy_options::overwrite_existing);
  const CellResult r = run_sift(dir);
  ASSERT_TRUE(r.pairs[0].result.ok);
  EXPECT_LT((r.pairs[0].result.T_target_source.matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-9);
}

TEST(BadInput, LibraryMessagesBecomeOnePlainLine) {
  // Open3D colours its exception text; results tables get it without terminal codes or line breaks.
  EXPECT_EQ(plain_message("\x1b[1;31m[Open3D Error] No correspondences found.\n\x1b[0;m"),
            "[Open3D Error] No correspondences found.");
  EXPECT_EQ(plain_message("two\nlines"), "two lines");
  EXPECT_EQ(plain_message(""), "");
}
