// Method sift_projection (paper 002) end to end: synthetic accuracy and the real fr1/xyz sequence.
#include <iostream>

#include <gtest/gtest.h>

#include "algorithms/methods.hpp"
#include "harness/io/trajectory_io.hpp"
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

/// The published pipeline, and beside it the rigid + RANSAC variant on the same prepared frames: the two variants
/// differ only in their pair step, so the fr1/xyz test detects each frame's SIFT features once, not twice.
class PaperAndRansac final : public RegistrationMethod {
 public:
  PaperAndRansac(std::unique_ptr<RegistrationMethod> paper, std::unique_ptr<RegistrationMethod> ransac, size_t pairs)
      : paper_(std::move(paper)), ransac_(std::move(ransac)), ransac_results_(pairs) {}
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& f, const Intrinsics& K, StageTimes& t) const override {
    return paper_->prepare(f, K, t);
  }
  PairResult register_pair(const PreparedFrame& a, const PreparedFrame& b, const PairContext& c) const override {
    ransac_results_.at(c.target_index) = ransac_->register_pair(a, b, c);  // every frame prepares: pair k is (k, k + 1)
    return paper_->register_pair(a, b, c);
  }
  std::vector<PairResult> ransac_results() const { return ransac_results_; }

 private:
  std::unique_ptr<RegistrationMethod> paper_, ransac_;
  mutable std::vector<PairResult> ransac_results_;  ///< one slot per pair: threads never write the same one
};

TEST(SiftProjection, TumFr1XyzAllFramesPaperPipelineEndToEndAndWithRansacUnderFiveCentimetres) {
  REQUIRE_SHARED_DATASET(dir, "tum_fr1_xyz");
  Registry reg;
  register_builtin_methods(reg);
  const Sequence seq = open_dataset(dir);
  PaperAndRansac both(reg.create("sift_projection", {}),
                      reg.create("sift_projection", {{"estimator", "rigid"}, {"ransac", "true"}}),
                      seq.frames.size() - 1);
  RunOptions opt;
  opt.threads = 2;
  const CellResult r = run_cell(both, seq, opt);
  // The published pipeline (no outlier rejection, affine least squares) on all 240 frames: every frame prepares,
  // every pair produces an estimate, and the metrics are computed. Its accuracy is reported (closing note,
  // experiments/fr1_xyz.yaml), not bounded here.
  print("fr1/xyz 240 frames, paper (affine, no RANSAC)", r);
  ASSERT_TRUE(r.ate) << r.metrics_note;
  ASSERT_TRUE(r.rpe_frame && r.rpe_second);
  ASSERT_EQ(r.frames.size(), 234u);
  for (const auto& f : r.frames) ASSERT_TRUE(f.ok) << f.failure;
  for (const auto& p : r.pairs) EXPECT_TRUE(p.result.ok) << p.result.failure;
  EXPECT_EQ(r.trajectory.size(), 234u);
  // Rigid + RANSAC: chained as the runner chains (a failed pair adds no motion), judged against the truth.
  const auto ransac = both.ransac_results();
  Trajectory chained{{seq.frames[0].stamp, Pose::Identity()}};
  size_t ok = 0;
  for (size_t k = 0; k < ransac.size(); ++k) {
    const Pose motion = ransac[k].ok ? ransac[k].T_target_source : Pose::Identity();
    chained.push_back({seq.frames[k + 1].stamp, chained.back().pose * motion});
    const Pose truth = seq.frames[k].gt_pose->inverse() * *seq.frames[k + 1].gt_pose;
    ok += ransac[k].ok && pair_succeeded(pair_error(ransac[k].T_target_source, truth), SuccessThresholds{});
  }
  const AteResult ate = compute_ate(seq.groundtruth, as_written(chained));
  std::cout << "fr1/xyz 240 frames, rigid + RANSAC: ATE RMSE " << ate.error.rmse * 100 << " cm\n";
  EXPECT_GE(ate.error.count, 232u);
  EXPECT_LT(ate.error.rmse, 0.05);
  EXPECT_GT(double(ok) / double(ransac.size()), 0.97);
}
