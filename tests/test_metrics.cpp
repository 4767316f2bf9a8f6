// ATE / RPE with the TUM scripts' semantics (docs/metrics.md) on hand-computed cases.
#include <cmath>

#include <gtest/gtest.h>

#include "harness/core/error.hpp"
#include "harness/metrics/ate.hpp"
#include "harness/metrics/pair_error.hpp"
#include "harness/metrics/rpe.hpp"
#include "harness/metrics/stats.hpp"

using namespace rgbd;

namespace {
Pose make(double x, double y, double z, double yaw = 0.0) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}
Trajectory circle(size_t n, double radius, double dt = 1.0) {
  Trajectory t;
  for (size_t i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    t.push_back({i * dt, make(radius * std::cos(a), radius * std::sin(a), 0.5, a)});
  }
  return t;
}
}  // namespace

TEST(Ate, RigidlyMovedCopyHasZeroError) {
  const Trajectory gt = circle(40, 2.0);
  Pose offset = make(1.0, -2.0, 0.3, 0.7);
  offset.linear() = offset.linear() * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Trajectory est;
  for (const auto& p : gt) est.push_back({p.stamp, offset * p.pose});
  const AteResult r = compute_ate(gt, est);
  EXPECT_EQ(r.error.count, 40u);
  EXPECT_LT(r.error.rmse, 1e-9);
  EXPECT_LT((r.rotation - offset.linear().transpose()).norm(), 1e-9);
}

TEST(Ate, ScaledCircleHasKnownError) {
  // Alignment has no scale: a circle of radius 1.1 against radius 1 is best aligned concentric, leaving
  // every point 0.1 m off: RMSE = mean = median = min = max = 0.1, std = 0.
  const Trajectory gt = circle(36, 1.0), est = circle(36, 1.1);
  const AteResult r = compute_ate(gt, est);
  EXPECT_NEAR(r.error.rmse, 0.1, 1e-12);
  EXPECT_NEAR(r.error.mean, 0.1, 1e-12);
  EXPECT_NEAR(r.error.median, 0.1, 1e-12);
  EXPECT_NEAR(r.error.std, 0.0, 1e-9);
  EXPECT_NEAR(r.error.max, 0.1, 1e-12);
}

TEST(Stats, FollowNumpyConventions) {
  // numpy: std is the population std, median of an even count is the mean of the middle two.
  const ErrorStats s = summarize({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(summarize({5, 1, 3}).median, 3.0);
}

TEST(Stats, GrowthExponentOfKnownPowerLaws) {
  // y = 3 x^1.5 exactly; y = x^2 with the middle point 10% high, which leaves the slope (numpy.polyfit(log x, log y, 1)
  // gives 2.000000000000001): the middle point moves the intercept only.
  EXPECT_NEAR(
      growth_exponent({300, 1000, 2000}, {3 * std::pow(300, 1.5), 3 * std::pow(1000, 1.5), 3 * std::pow(2000, 1.5)}),
      1.5, 1e-12);
  EXPECT_NEAR(growth_exponent({1, 2, 4}, {1, 4.4, 16}), 2.0, 1e-12);
  EXPECT_NEAR(growth_exponent({300, 2000}, {10, 10}), 0.0, 1e-12);  // flat memory
  EXPECT_TRUE(std::isnan(growth_exponent({300}, {1})));
  EXPECT_TRUE(std::isnan(growth_exponent({300, 300}, {1, 2})));
  EXPECT_TRUE(std::isnan(growth_exponent({300, 1000}, {0, 2})));
}

TEST(Stats, QuantileInterpolatesLinearlyAsNumpy) {
  // numpy.quantile([4, 1, 3, 2], q): 0.5 -> 2.5, 0.9 -> 3.7, 0.75 -> 3.25, 0 -> 1, 1 -> 4
  const std::vector<double> v{4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.9), 3.7);
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.95), 7.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(Ate, AssociationWindowIsTwentyMilliseconds) {
  const Trajectory gt = circle(10, 1.0);
  Trajectory near, far;
  for (const auto& p : gt) {
    near.push_back({p.stamp + 0.019, p.pose});
    far.push_back({p.stamp + 0.021, p.pose});
  }
  EXPECT_EQ(compute_ate(gt, near).error.count, 10u);
  EXPECT_THROW(compute_ate(gt, far), InputError);
}

TEST(Rpe, FindClosestIndexFollowsTheScriptsBinarySearch) {
  const std::vector<double> L{0, 1, 2, 3};
  EXPECT_EQ(find_closest_index(L, 1.5), 2u);  // tie: the script keeps the first improvement it meets
  EXPECT_EQ(find_closest_index(L, 0.4), 0u);
  EXPECT_EQ(find_closest_index(L, 9.0), 3u);
  EXPECT_EQ(find_closest_index(L, 2.0), 2u);
}

TEST(Rpe, ConstantDriftPerFrameAndTheLastPairIsDropped) {
  // Ground truth moves 1 m per frame along x, the estimate 1.1 m: every 1-frame error is 0.1 m.
  // With N frames the script keeps N-2 pairs: j == N-1 is dropped (so is the pair (N-2, N-1)).
  const size_t N = 12;
  Trajectory gt, est;
  for (size_t i = 0; i < N; ++i) {
    gt.push_back({double(i), make(1.0 * i, 0, 0)});
    est.push_back({double(i), make(1.1 * i, 0, 0)});
  }
  const RpeResult r = compute_rpe(gt, est, 1.0, DeltaUnit::Frames);
  EXPECT_EQ(r.pairs.size(), N - 2);
  EXPECT_NEAR(r.trans.rmse, 0.1, 1e-12);
  EXPECT_NEAR(r.trans.mean, 0.1, 1e-12);
  EXPECT_NEAR(r.rot.rmse, 0.0, 1e-7);
}

TEST(Rpe, ErrorIsComposedAsPeTimesQInverse) {
  // N = 4 keeps the pairs (0,1) and (1,2). Pair (0,1): Q = translate(1,0,0), Pe = rotz(90) + translate(1,0,0).
  // E = Pe Q^-1 has translation (1,0,0) - rotz(90)(1,0,0) = (1,-1,0): |.| = sqrt(2), angle 90 deg.
  // (Q^-1 Pe, the other convention, would give 0 translation.) Pair (1,2) moves 1 m forward in both.
  Trajectory gt = {{0, make(0, 0, 0)}, {1, make(1, 0, 0)}, {2, make(2, 0, 0)}, {3, make(3, 0, 0)}};
  const Pose p1 = make(1, 0, 0, M_PI / 2);
  Trajectory est = {{0, make(0, 0, 0)}, {1, p1}, {2, p1 * make(1, 0, 0)}, {3, make(0, 0, 0)}};
  const RpeResult r = compute_rpe(gt, est, 1.0, DeltaUnit::Frames);
  ASSERT_EQ(r.pairs.size(), 2u);
  EXPECT_NEAR(r.pairs[0].trans_error, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.pairs[0].rot_error, M_PI / 2, 1e-12);
  EXPECT_NEAR(r.pairs[1].trans_error, 0.0, 1e-12);
  EXPECT_NEAR(r.trans.mean, std::sqrt(2.0) / 2, 1e-12);
}

TEST(Rpe, FewerThanTwoPairsIsAnErrorAsInTheScript) {
  Trajectory gt = {{0, make(0, 0, 0)}, {1, make(1, 0, 0)}, {2, make(2, 0, 0)}};
  EXPECT_THROW(compute_rpe(gt, gt, 1.0, DeltaUnit::Frames), InputError);  // only (0,1) survives
}

TEST(Rpe, SecondsUnitUsesStampsAndGtGapsDropPairs) {
  Trajectory gt, est;
  for (int i = 0; i <= 100; ++i) gt.push_back({i * 0.1, make(i * 0.1, 0, 0)});
  for (int i = 0; i <= 10; ++i) est.push_back({i * 0.5, make(i * 0.5, 0, 0)});
  // est stamps 0, 0.5, ..., 5.0; delta 1 s: j = i + 2; dropped when j is the last index (10).
  const RpeResult r = compute_rpe(gt, est, 1.0, DeltaUnit::Seconds);
  EXPECT_EQ(r.pairs.size(), 8u);  // i = 0..7 give j = 2..9; i = 8 gives j = 10 (dropped); i = 9, 10 give 10
  EXPECT_NEAR(r.trans.max, 0.0, 1e-12);

  // Remove ground truth around t = 2.0 (beyond 2x the median interval): pairs touching 2.0 go.
  Trajectory gapped;
  for (const auto& p : gt)
    if (p.stamp < 1.65 || p.stamp > 2.35) gapped.push_back(p);
  const RpeResult g = compute_rpe(gapped, est, 1.0, DeltaUnit::Seconds);
  EXPECT_EQ(g.pairs.size(), 6u);  // (1.0, 2.0) and (2.0, 3.0) dropped
}

TEST(PairError, MatchesRpeComposition) {
  const Pose gt = make(1, 0, 0), est = make(1, 0, 0, M_PI / 2);
  const PairError e = pair_error(est, gt);
  EXPECT_NEAR(e.trans_cm, 100 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(e.rot_deg, 90.0, 1e-9);
  EXPECT_TRUE(pair_succeeded(pair_error(gt, gt), SuccessThresholds{}));
  EXPECT_FALSE(pair_succeeded(e, SuccessThresholds{}));
}
