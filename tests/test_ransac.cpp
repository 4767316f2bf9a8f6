// RANSAC, MSAC and MLESAC (rigid, 3-point samples; Torr & Zisserman 2000) on synthetic correspondences
// with known outlier ratios: each recovers the transform, MLESAC also the inlier ratio.
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include <iostream>

#include "algorithms/blocks/estimate/rigid_transform.hpp"
#include "harness/core/depth_noise.hpp"

#include "algorithms/blocks/robust/ransac.hpp"

using namespace rgbd;

namespace {
struct Problem {
  std::vector<Eigen::Vector3d> src, dst;
  Pose truth;
  size_t inliers = 0;
};

Problem make_problem(size_t n, double outlier_ratio, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::normal_distribution<double> noise(0.0, 0.005);
  Problem p;
  p.truth = Pose::Identity();
  p.truth.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  p.truth.translation() = Eigen::Vector3d(0.3, 0.1, -0.2);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d s(u(rng), u(rng), 2.5 + u(rng));
    p.src.push_back(s);
    if (i < size_t(n * (1 - outlier_ratio))) {
      p.dst.push_back(p.truth * s + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
      ++p.inliers;
    } else {
      p.dst.emplace_back(u(rng), u(rng), 2.5 + u(rng));  // a wrong match anywhere in the scene
    }
  }
  return p;
}
}  // namespace

using Score = blocks::RansacRigid::Score;
class RansacOutliers : public ::testing::TestWithParam<std::tuple<Score, double>> {};

TEST_P(RansacOutliers, RecoversTheTransform) {
  const auto [score, outlier_ratio] = GetParam();
  const Problem p = make_problem(400, outlier_ratio, 7);
  blocks::RansacRigid ransac;
  ransac.setting.inlier_threshold = 0.03;
  ransac.setting.max_iterations = 10000;  // 90% outliers: N = log(0.001) / log(1 - 0.1^3) = 6904
  ransac.setting.score = score;
  const auto r = ransac.estimate(p.src, p.dst, 1234);
  ASSERT_TRUE(r.ok);
  EXPECT_LT((r.transform.translation() - p.truth.translation()).norm(), 0.01);
  EXPECT_LT(rotation_angle(r.transform.inverse() * p.truth), 0.01);
  // Nearly every true inlier is found, and few of the random matches pass by chance.
  EXPECT_GE(r.inliers.size(), size_t(0.95 * p.inliers));
  EXPECT_LE(r.inliers.size(), p.inliers + size_t(0.02 * (p.src.size() - p.inliers)) + 2);
  const double true_ratio = double(p.inliers) / double(p.src.size());
  if (score == Score::Mlesac)  // the EM estimate of the mixing weight (T&Z sec. 4.1)
    EXPECT_NEAR(r.inlier_ratio, true_ratio, 0.05);
  else
    EXPECT_NEAR(r.inlier_ratio, double(r.inliers.size()) / double(p.src.size()), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(ScoresAndOutlierRatios, RansacOutliers,
                         ::testing::Combine(::testing::Values(Score::Ransac, Score::Msac, Score::Mlesac),
                                            ::testing::Values(0.1, 0.3, 0.5, 0.7, 0.9)),
                         [](const ::testing::TestParamInfo<std::tuple<Score, double>>& i) {
                           return std::string(blocks::robust_score_name(std::get<0>(i.param))) + "_" +
                                  std::to_string(int(std::get<1>(i.param) * 100)) + "pct";
                         });

TEST(Ransac, ScoresAreNamedAndUnknownNamesRejected) {
  for (Score s : {Score::Ransac, Score::Msac, Score::Mlesac})
    EXPECT_EQ(blocks::robust_score_from_name(blocks::robust_score_name(s)), s);
  EXPECT_THROW(blocks::robust_score_from_name("lmeds"), std::invalid_argument);
}

TEST(Msac, CostIsTheTruncatedQuadraticOfAKnownOutlierSet) {
  // T&Z eq. 9 on a hand-computed case: 40 exact inliers and 8 outliers each displaced 0.5 m (> T) from
  // where the true transform puts them. A sample of three inliers gives the true transform exactly, and
  // its cost is 40 x 0 + 8 x T^2; no hypothesis costs less (any other leaves an inlier's residual > 0).
  Problem p = make_problem(40, 0.0, 5);
  for (auto& d : p.dst) d = p.truth * p.src[&d - &p.dst[0]];  // noise-free inliers
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s(0.1 * i, -0.2, 2.0 + 0.05 * i);
    p.src.push_back(s);
    p.dst.push_back(p.truth * s + Eigen::Vector3d(0.3, 0.4, 0.0));  // |displacement| = 0.5 m
  }
  blocks::RansacRigid msac;
  msac.setting.score = Score::Msac;
  msac.setting.inlier_threshold = 0.03;
  const auto r = msac.estimate(p.src, p.dst, 3);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.cost, 8 * 0.03 * 0.03, 1e-12);
  ASSERT_EQ(r.inliers.size(), 40u);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(r.inliers[i], i);
}

namespace {
/// Correspondences whose only error is Kinect depth noise along each point's ray (Nguyen et al. 2012):
/// walls 2.5-5 m away, as a hand-held camera sees it.
Problem kinect_noise_problem(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), depth(2.5, 5.0);
  std::normal_distribution<double> g(0.0, 1.0);
  Problem p;
  p.truth = Pose::Identity();
  p.truth.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  p.truth.translation() = Eigen::Vector3d(0.04, -0.01, 0.03);
  auto noisy = [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(x * (1 + g(rng) * kinect_axial_sigma(x.z()) / x.z()));
  };
  for (size_t i = 0; i < n; ++i) {
    const double z = depth(rng);
    const Eigen::Vector3d x(0.5 * z * u(rng), 0.4 * z * u(rng), z);  // in the source camera's view
    p.src.push_back(noisy(x));
    p.dst.push_back(noisy(p.truth * x));
  }
  p.inliers = n;
  return p;
}
double pose_error(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm() + rotation_angle(a.inverse() * b);  // m + rad
}
}  // namespace

TEST(Ransac, WithOnlySensorNoiseKeepsTheTrueMatchesAndMatchesAPlainFit) {
  // On data whose only error is sensor noise, a fixed 3 cm threshold rejects true
  // matches on walls 2.5-5 m away (a pair's residual has sigma 2-6 cm there), so RANSAC fits a subset
  // chosen by range. With the threshold grown with the depth noise (k = 3 sigma) it keeps nearly every
  // pair, and its refit is the plain fit of all pairs. (The fixed threshold's subset happens to be the
  // low-noise one, and in this model its error is lower still; that is a noise weighting by accident,
  // which the noise-weighted fit of blocks/estimate does on purpose. It is printed, not asserted.)
  double ransac_err = 0, plain_err = 0, fixed_err = 0;
  size_t kept = 0, kept_fixed = 0, total = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const Problem p = kinect_noise_problem(150, seed);
    blocks::RansacRigid ransac;
    ransac.setting.inlier_threshold = 0.03;
    ransac.setting.noise_sigmas = 3;
    const auto r = ransac.estimate(p.src, p.dst, seed);
    ASSERT_TRUE(r.ok);
    ransac_err += pose_error(r.transform, p.truth);
    kept += r.inliers.size(), total += p.src.size();
    plain_err += pose_error(*blocks::estimate_rigid(p.src, p.dst), p.truth);
    ransac.setting.noise_sigmas = 0;
    const auto f = ransac.estimate(p.src, p.dst, seed);
    fixed_err += pose_error(f.transform, p.truth);
    kept_fixed += f.inliers.size();
  }
  std::cout << "mean pose error (m + rad) over 30 problems: RANSAC k=3 " << ransac_err / 30 << " keeping " << kept
            << " / " << total << ", fixed 3 cm " << fixed_err / 30 << " keeping " << kept_fixed << ", Umeyama on all "
            << plain_err / 30 << "\n";
  EXPECT_GT(double(kept) / double(total), 0.98);       // 3 sigma keeps ~99.7% of true matches
  EXPECT_LT(double(kept_fixed) / double(total), 0.8);  // what the fixed threshold throws away
  EXPECT_LT(ransac_err, 1.1 * plain_err);
}

TEST(Ransac, DepthNoiseThresholdGrowsWithDepthAndNeverFallsBelowT) {
  blocks::RansacRigid::Setting s;
  s.inlier_threshold = 0.03;
  s.noise_sigmas = 3;
  const auto t2 = blocks::squared_thresholds(s, {{0, 0, 1.0}, {0, 0, 4.0}}, {{0, 0, 1.0}, {0, 0, 4.0}});
  EXPECT_DOUBLE_EQ(t2[0], 0.03 * 0.03);  // 1 m: 3 sqrt(2) x 1.9 mm = 8 mm < T
  const double s4 = kinect_axial_sigma(4.0);
  EXPECT_NEAR(std::sqrt(t2[1]), 3 * std::sqrt(2.0) * s4, 1e-12);  // 4 m: 11 cm
  s.noise_sigmas = 0;
  EXPECT_DOUBLE_EQ(blocks::squared_thresholds(s, {{0, 0, 4.0}}, {{0, 0, 4.0}})[0], 0.03 * 0.03);
}

TEST(Ransac, SameSeedSameResultAndTooFewPairsFail) {
  const Problem p = make_problem(100, 0.5, 3);
  blocks::RansacRigid ransac;
  const auto a = ransac.estimate(p.src, p.dst, 99), b = ransac.estimate(p.src, p.dst, 99);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.transform.matrix(), b.transform.matrix());
  EXPECT_FALSE(ransac.estimate({p.src[0], p.src[1]}, {p.dst[0], p.dst[1]}, 1).ok);
}
