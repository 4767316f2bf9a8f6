// Bad input at scale: a 2,000-frame sequence with 1% unreadable frames (missing, garbage, cut short) completes
// through the runner and the results writer, every failed frame named with its file in frames.csv and the rest
// chained across the gaps, with the frame cache on (bad frames are never stored). Tiny 64 x 48 images of a still
// camera and a method that does no work (NoopMethod) keep it to seconds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "harness/io/csv.hpp"
#include "harness/registry/registry.hpp"
#include "harness/runner/run_experiment.hpp"
#include "test_support.hpp"
#include "tests/external/noop_method.hpp"

namespace rgbd {
namespace {
namespace fs = std::filesystem;

constexpr size_t kFrames = 2000;

/// Frame i of the sequence is unreadable when i % 100 == 37: its colour file missing, garbage, or its depth PNG
/// cut short, in turn. Returns the unreadable files by frame.
std::map<size_t, std::string> write_sequence(const std::string& dir) {
  fs::create_directories(dir + "/rgb");
  fs::create_directories(dir + "/depth");
  cv::imwrite(dir + "/rgb/still.png", cv::Mat(48, 64, CV_8UC3, cv::Scalar(40, 90, 200)));
  cv::imwrite(dir + "/depth/still.png", cv::Mat(48, 64, CV_16UC1, cv::Scalar(5000)));
  std::ofstream(dir + "/intrinsics.txt") << "52.5 52.5 31.5 23.5 0 0 0 0 0 5000 64 48\n";
  std::ofstream rgb(dir + "/rgb.txt"), depth(dir + "/depth.txt"), gt(dir + "/groundtruth.txt");
  std::map<size_t, std::string> bad;
  for (size_t i = 0; i < kFrames; ++i) {
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "%.6f", 1.0 + double(i) / 30.0);
    std::string r = "rgb/still.png", d = "depth/still.png";
    if (i % 100 == 37) {
      const size_t kind = (i / 100) % 3;
      if (kind == 0) r = "rgb/missing_" + std::to_string(i) + ".png";
      if (kind == 1) std::ofstream(dir + "/" + (r = "rgb/garbage_" + std::to_string(i) + ".png")) << "not a PNG";
      if (kind == 2) {
        fs::copy_file(dir + "/depth/still.png", dir + "/" + (d = "depth/short_" + std::to_string(i) + ".png"));
        fs::resize_file(dir + "/" + d, fs::file_size(dir + "/" + d) / 2);
      }
      bad[i] = dir + "/" + (kind == 2 ? d : r);
    }
    rgb << stamp << " " << r << "\n";
    depth << stamp << " " << d << "\n";
    gt << stamp << " 0 0 0 0 0 0 1\n";
  }
  return bad;
}

TEST(BadInputAtScale, TwoThousandFramesWithOnePercentUnreadableCompleteNamingEachOne) {
  const std::string dir = test::scratch_dir("scale"), seq = dir + "/seq", out = dir + "/results";
  const auto bad = write_sequence(seq);
  ASSERT_EQ(bad.size(), kFrames / 100);
  Registry reg;
  reg.add<NoopMethod>();  // the camera never moves: the identity is every pair's truth
  const Experiment ex =
      parse_experiment("name: bad_input_scale\nthreads: [2]\ndatasets:\n  - {name: big, path: " + seq +
                           "}\nmethods:\n  - method: noop\n",
                       "bad_input_scale.yaml", "", out + "/data");
  ExperimentFlags flags;
  flags.progress = false;
  flags.frame_cache = std::make_shared<FrameCache>(dir + "/cache", uint64_t(1) << 30);
  EXPECT_EQ(run_experiment(ex, reg, out, flags), 0u) << "the run itself fails only when a whole cell does";

  const CsvTable frames = read_csv(out + "/frames.csv");
  ASSERT_EQ(frames.rows.size(), kFrames);
  const int c_frame = frames.column("frame"), c_ok = frames.column("ok"), c_failure = frames.column("failure");
  std::set<size_t> failed;
  for (const auto& row : frames.rows) {
    const size_t i = std::stoul(row[c_frame]);
    if (row[c_ok] == "1") continue;
    failed.insert(i);
    ASSERT_TRUE(bad.count(i)) << "frame " << i << " failed: " << row[c_failure];
    EXPECT_NE(row[c_failure].find(bad.at(i)), std::string::npos) << "frame " << i << ": " << row[c_failure];
  }
  EXPECT_EQ(failed.size(), bad.size());
  const CsvTable runs = read_csv(out + "/runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_EQ(runs.rows[0][runs.column("status")], "ok");
  EXPECT_EQ(runs.rows[0][runs.column("frames_failed")], std::to_string(bad.size()));
  EXPECT_EQ(runs.rows[0][runs.column("pairs")], std::to_string(kFrames - bad.size() - 1));
  EXPECT_EQ(runs.rows[0][runs.column("ate_rmse_m")], "0.000000");
  // Two entries in the cache (the still frame's colour and depth); no bad file was stored.
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir + "/cache")) entries += e.path().extension() == ".raw";
  EXPECT_EQ(entries, 2u);
}

}  // namespace
}  // namespace rgbd
