// Method sift_projection (paper 002) end to end: synthetic accuracy and the real fr1/xyz sequence.
#include <iostream>

#include <gtest/gtest.h>

#include "algorithms/methods.hpp"
#include "harness/registry/registry.hpp"
#include "harness/runner/runner.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {
CellResult run(const std::string& dir, const std::map<std::string, std::string>& params, int threads = 2) {
  Registry reg;
  register_builtin_methods(reg);
  const auto m = reg.create("sift_projection", params);
  RunOptions opt;
  opt.threads = threads;
  return run_cell(*m, open_dataset(dir), opt);
}

// One folder for both tests that read it: test::synthetic_sequence generates it once under a lock, and the
// other test process waits and reuses it.
std::string synthetic60() {
  synth::SequenceConfig c;  // room-7x10 (paper 002's room), hand-held, Kinect noise
  c.frames = 60;
  c.seed = 1;
  return test::synthetic_sequence(c, "sift_projection_60");
}

void print(const char* what, const CellResult& r) {
  std::cout << what << ": ATE RMSE " << (r.ate ? r.ate->error.rmse * 100 : -1) << " cm, RPE/frame trans mean "
            << (r.rpe_frame ? r.rpe_frame->trans.mean * 100 : -1) << " cm, RPE/s trans RMSE "
            << (r.rpe_second ? r.rpe_second->trans.rmse * 100 : -1) << " cm, " << r.total_s << " s\n";
}
}  // namespace

TEST(SiftProjection, RigidVariantOnSixtySyntheticFramesIsUnderOneCentimetre) {
  const CellResult r = run(synthetic60(), {{"estimator", "rigid"}});
  print("synthetic 60, rigid", r);
  ASSERT_TRUE(r.ate) << r.metrics_note;
  EXPECT_EQ(r.ate->error.count, 60u);
  EXPECT_LT(r.ate->error.rmse, 0.01);
  for (const auto& p : r.pairs) {
    EXPECT_TRUE(p.result.ok) << p.result.failure;
    EXPECT_GT(p.result.matches, 100);
  }
}

TEST(SiftProjection, PaperAffineVariantRunsAndReportsItsConditioning) {
  // The paper's 12-unknown least squares is ill-conditioned when the matched points are nearly
  // coplanar (a wall filling the view): it runs on every pair, and its error is reported, not hidden.
  const CellResult r = run(synthetic60(), {});
  print("synthetic 60, affine (paper)", r);
  ASSERT_TRUE(r.ate);
  size_t ok = 0;
  for (const auto& p : r.pairs) {
    ok += p.result.ok;
    bool has_nonrigidity = false;
    for (const auto& [name, v] : p.result.counts) has_nonrigidity |= name == "affine_nonrigidity";
    if (p.result.ok) EXPECT_TRUE(has_nonrigidity);
  }
  EXPECT_EQ(ok, r.pairs.size());
  // Well-conditioned pairs are accurate: the median pair is within 3 cm of ground truth.
  std::vector<double> e;
  for (const auto& p : r.pairs) e.push_back(p.error.trans_cm);
  std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
  EXPECT_LT(e[e.size() / 2], 3.0);
}

TEST(SiftProjection, TumFr1XyzAllFramesWithRansacUnderFiveCentimetres) {
  REQUIRE_SHARED_DATASET(dir, "tum_fr1_xyz");
  const CellResult r = run(dir, {{"estimator", "rigid"}, {"ransac", "true"}});
  print("fr1/xyz 240 frames, rigid + RANSAC", r);
  ASSERT_TRUE(r.ate) << r.metrics_note;
  EXPECT_EQ(r.frames.size(), 234u);
  EXPECT_GE(r.ate->error.count, 232u);
  EXPECT_LT(r.ate->error.rmse, 0.05);
  size_t ok = 0;
  for (const auto& p : r.pairs) ok += p.gt_success;
  EXPECT_GT(double(ok) / r.pairs.size(), 0.97);
}

TEST(SiftProjection, TumFr1XyzAllFramesPaperPipelineEndToEnd) {
  // The published pipeline (no outlier rejection, affine least squares) on all 240 frames: every
  // frame prepares, every pair produces an estimate, and the metrics are computed. Its accuracy is
  // reported (closing note, experiments/fr1_xyz.yaml), not bounded here.
  REQUIRE_SHARED_DATASET(dir, "tum_fr1_xyz");
  const CellResult r = run(dir, {});
  print("fr1/xyz 240 frames, paper (affine, no RANSAC)", r);
  ASSERT_TRUE(r.ate) << r.metrics_note;
  ASSERT_TRUE(r.rpe_frame && r.rpe_second);
  EXPECT_EQ(r.frames.size(), 234u);
  for (const auto& f : r.frames) EXPECT_TRUE(f.ok) << f.failure;
  for (const auto& p : r.pairs) EXPECT_TRUE(p.result.ok) << p.result.failure;
  EXPECT_EQ(r.trajectory.size(), 234u);
}
