// The execution policy shared by the runner and the pairwise benchmark (harness/runner/execution.hpp):
// failures become reasons, never exceptions; parallel_for visits every index once for any thread count.
#include <atomic>
#include <vector>

#include <gtest/gtest.h>

#include "harness/core/error.hpp"
#include "harness/runner/execution.hpp"

using namespace rgbd;

namespace {

struct Throws : RegistrationMethod {
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame&, const Intrinsics&, StageTimes&) const override {
    return nullptr;  // a method bug: no frame
  }
  PairResult register_pair(const PreparedFrame&, const PreparedFrame&, const PairContext& ctx) const override {
    if (ctx.source_index == 1) throw InputError("no matches between frames 0 and 1");
    return PairResult{};  // not ok, no reason given
  }
};

}  // namespace

TEST(Execution, ParallelForVisitsEveryIndexOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3}) {
    std::vector<std::atomic<int>> seen(100);
    parallel_for(seen.size(), threads, [&](size_t i) { ++seen[i]; });
    for (const auto& s : seen) EXPECT_EQ(s.load(), 1) << threads << " threads";
  }
}

TEST(Execution, AThrowingOrSilentPairBecomesAFailureWithAReason) {
  Throws m;
  PreparedFrame a, b;
  PairContext ctx;
  ctx.source_index = 1;
  EXPECT_EQ(register_pair(m, a, b, ctx).failure, "no matches between frames 0 and 1");
  ctx.source_index = 2;
  const PairResult silent = register_pair(m, a, b, ctx);
  EXPECT_FALSE(silent.ok);
  EXPECT_EQ(silent.failure, "method reported failure");
}

TEST(Execution, AMissingFrameOrANullPreparedFrameIsAReasonNotACrash) {
  Sequence seq;
  seq.intrinsics.width = 640, seq.intrinsics.height = 480;
  seq.frames.push_back({0.0, "/nonexistent/rgb.png", "/nonexistent/depth.png", std::nullopt});
  Throws m;
  StageTimes times;
  const auto p = prepare_frame(m, seq, 0, times);
  EXPECT_EQ(p.frame, nullptr);
  EXPECT_NE(p.failure.find("/nonexistent/rgb.png"), std::string::npos) << p.failure;
}

TEST(Execution, OutliersAreCountedUnderTheTrueMotionAndUnknownWithoutCorrespondences) {
  PairResult r;
  EXPECT_EQ(count_gt_outliers(r, Pose::Identity(), 3), -1);
  Pose truth = Pose::Identity();
  truth.translation() = Eigen::Vector3d(0.1, 0, 0);
  r.correspondences = {{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.1, 0, 1)},      // exact
                       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.12, 0, 1)},     // 2 cm off: inlier at 3 cm
                       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.1, 0.05, 1)}};  // 5 cm off: outlier
  EXPECT_EQ(count_gt_outliers(r, truth, 3), 1);
}
