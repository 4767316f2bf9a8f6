// Streamed frames (RunOptions::frame_window, issue 55): a cell prepares and pairs its frames window by
// window and releases each window's prepared frames once paired, so that its heap does not grow with the
// sequence; the numbers are those of the cell that keeps every frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <opencv2/imgcodecs.hpp>

#include "algorithms/methods.hpp"
#include "harness/io/csv.hpp"
#include "harness/runner/run_experiment.hpp"
#include "harness/runner/runner.hpp"
#include "test_support.hpp"

namespace rgbd {
namespace {

/// `frames` frames of a still camera 1.5-2.5 m from a ridged wall (QVGA): every pair's truth is the identity,
/// and each frame's prepared cloud is the same size.
std::string still_wall(const std::string& dir, size_t frames) {
  namespace fs = std::filesystem;
  fs::create_directories(dir + "/rgb");
  fs::create_directories(dir + "/depth");
  cv::Mat depth(240, 320, CV_16UC1), rgb(240, 320, CV_8UC3);
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const double z = 1.5 + u / 320.0 + 0.05 * std::sin(u / 9.0) * std::cos(v / 7.0);
      depth.at<uint16_t>(v, u) = uint16_t(z * 5000);
      rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(uint8_t(u % 256), uint8_t(v % 256), uint8_t((u * v) % 256));
    }
  cv::imwrite(dir + "/rgb/still.png", rgb);
  cv::imwrite(dir + "/depth/still.png", depth);
  std::ofstream(dir + "/intrinsics.txt") << "262.5 262.5 159.5 119.5 0 0 0 0 0 5000 320 240\n";
  std::ofstream rgb_list(dir + "/rgb.txt"), depth_list(dir + "/depth.txt"), gt(dir + "/groundtruth.txt");
  for (size_t i = 0; i < frames; ++i) {
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "%.6f", 1.0 + double(i) / 30.0);
    rgb_list << stamp << " rgb/still.png\n";
    depth_list << stamp << " depth/still.png\n";
    gt << stamp << " 0 0 0 0 0 0 1\n";
  }
  return dir;
}

TEST(StreamedFrames, AStreamedCellGivesTheNumbersOfOneThatKeepsEveryFrame) {
  synth::SequenceConfig c;
  c.scene = "room-4x5";
  c.frames = 12;
  c.seed = 9;
  const Sequence seq = open_dataset(test::synthetic_sequence(c, "streamed_12"));
  Registry reg;
  register_builtin_methods(reg);
  const auto m = reg.create("open3d_icp_point_to_plane", {});
  ASSERT_EQ(frame_window(reg, "open3d_icp_point_to_plane", *m), kStreamedFrameWindow);
  ASSERT_EQ(frame_window(reg, "harris_surf_constrained", *reg.create("harris_surf_constrained", {})), 0u)
      << "a method with a global step keeps every frame";
  RunOptions kept, streamed;
  kept.threads = streamed.threads = 2;
  streamed.frame_window = 5;  // windows of 5, 5 and 2 frames: pairs across both window edges
  const CellResult a = run_cell(*m, seq, kept), b = run_cell(*m, seq, streamed);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i)
    EXPECT_EQ(a.trajectory[i].pose.matrix(), b.trajectory[i].pose.matrix()) << "frame " << i;
  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  for (size_t k = 0; k < a.pairs.size(); ++k) {
    EXPECT_EQ(a.pairs[k].source, b.pairs[k].source);
    EXPECT_EQ(a.pairs[k].result.inliers, b.pairs[k].result.inliers);
    EXPECT_EQ(a.pairs[k].gt_outliers, b.pairs[k].gt_outliers);
  }
}

/// The identity for every pair, with `n` exact correspondences: the harness counts them, then frees them.
class ManyCorrespondences final : public RegistrationMethod {
 public:
  explicit ManyCorrespondences(int n = 500) : n_(n) {}
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame&, const Intrinsics&, StageTimes&) const override {
    return std::make_unique<PreparedFrame>();
  }
  PairResult register_pair(const PreparedFrame&, const PreparedFrame&, const PairContext&) const override {
    PairResult r;
    r.ok = true;
    for (int i = 0; i < n_; ++i) r.correspondences.emplace_back(Eigen::Vector3d(i, 1, 2), Eigen::Vector3d(i, 1, 2));
    return r;
  }

 private:
  int n_;
};

// A long cell keeps a record per pair, but not its correspondences: once counted (gt_outliers) their buffers are
// freed, streamed or not. Clearing them without freeing kept about 7 KiB a pair for surf_ndt, which grew its heap
// peak with the sequence.
TEST(StreamedFrames, EveryPairsCorrespondencesAreCountedThenFreed) {
  const Sequence seq = open_dataset(still_wall(test::scratch_dir("streamed_correspondences") + "/seq", 30));
  ManyCorrespondences m;
  for (size_t window : {size_t(0), size_t(8)}) {
    RunOptions opt;
    opt.threads = 2;
    opt.frame_window = window;
    const CellResult r = run_cell(m, seq, opt);
    ASSERT_EQ(r.pairs.size(), 29u);
    for (const auto& p : r.pairs) {
      EXPECT_EQ(p.gt_outliers, 0) << "window " << window << ", pair to frame " << p.source;
      EXPECT_EQ(p.result.correspondences.capacity(), 0u) << "window " << window << ", pair to frame " << p.source;
    }
  }
}

// A streamed cell frees each pair's correspondences as it goes, not only when the cell ends: with 10,000 a pair
// (about 0.5 MiB), a cell that kept them until then would peak at about 137 MiB over 300 frames; freed, the peak
// is what the pairs in flight hold (a few MiB).
TEST(StreamedFrames, AStreamedCellFreesEachPairsCorrespondencesAsItGoes) {
  constexpr size_t kFrames = 300, kPerPair = 10000;
  ManyCorrespondences m{int(kPerPair)};
  RunOptions opt;
  opt.threads = 2;
  opt.frame_window = 16;
  const Sequence seq = open_dataset(still_wall(test::scratch_dir("streamed_correspondence_heap") + "/seq", kFrames));
  const double heap = run_cell(m, seq, opt).heap_peak_mib;
  const double kept =
      double((kFrames - 1) * kPerPair * sizeof(std::pair<Eigen::Vector3d, Eigen::Vector3d>)) / (1 << 20);
  std::cout << "heap peak " << heap << " MiB; kept to the end, the correspondences would hold " << kept << " MiB\n";
  EXPECT_GT(heap, 0.0);
  EXPECT_LT(heap, kept / 4);
}

// Issue 55's check: at 600 frames, open3d_icp_point_to_plane's heap peak stays below 1.3x its peak at 300 (a
// cell that kept every prepared frame doubled it).
TEST(StreamedFrames, TheHeapPeakOfSixHundredFramesIsBelowOnePointThreeTimesThatOfThreeHundred) {
  const std::string dir = test::scratch_dir("streamed_heap");
  still_wall(dir + "/seq", 600);
  Registry reg;
  register_builtin_methods(reg);
  const Experiment ex = parse_experiment(
      "name: streamed_heap\nthreads: [2]\nframe_cache: false\ndatasets:\n"
      "  - {name: n300, path: " +
          dir +
          "/seq, frames: \"0:300\"}\n"
          "  - {name: n600, path: " +
          dir +
          "/seq}\nmethods:\n"
          "  - {method: open3d_icp_point_to_plane, params: {voxel: 0.05}}\n",  // 5 cm: about 2,000 points a frame
      "streamed_heap.yaml", "", dir + "/data");
  ExperimentFlags flags;
  flags.progress = false;
  ASSERT_EQ(run_experiment(ex, reg, dir + "/results", flags), 0u);
  const CsvTable runs = read_csv(dir + "/results/runs.csv");
  const int c_dataset = runs.column("dataset"), c_heap = runs.column("heap_peak_mib");
  std::map<std::string, double> heap;
  for (const auto& row : runs.rows) heap[row[c_dataset]] = std::stod(row[c_heap]);
  ASSERT_EQ(heap.size(), 2u);
  std::cout << "open3d_icp_point_to_plane heap peak: " << heap["n300"] << " MiB at 300 frames, " << heap["n600"]
            << " MiB at 600\n";
  EXPECT_GT(heap["n300"], 0.0);
  EXPECT_LT(heap["n600"], 1.3 * heap["n300"]);
}

}  // namespace
}  // namespace rgbd
