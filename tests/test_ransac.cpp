// RANSAC, MSAC and MLESAC (rigid, 3-point samples; Torr & Zisserman 2000) on synthetic correspondences
// with known outlier ratios: each recovers the transform, MLESAC also the inlier ratio.
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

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

TEST(Msac, CostIsBoundedByTheTruncatedQuadratic) {
  // T&Z eq. 9: every pair adds min(e^2, T^2), so with all 50 pairs inliers (5 mm noise, T = 3 cm) the
  // best hypothesis costs more than 0 (noise) and less than 50 T^2 (no pair truncated).
  const Problem p = make_problem(50, 0.0, 5);
  blocks::RansacRigid msac;
  msac.setting.score = Score::Msac;
  const auto r = msac.estimate(p.src, p.dst, 3);
  ASSERT_TRUE(r.ok);
  EXPECT_GT(r.cost, 0.0);
  EXPECT_LT(r.cost, 50 * 0.03 * 0.03);
  EXPECT_EQ(r.inliers.size(), 50u);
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
