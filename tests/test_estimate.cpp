// Rigid (Umeyama), noise-weighted rigid and affine (paper 002 eq 12) least-squares estimates against known
// transforms, and the match-to-3D-pair helpers that feed them.
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "algorithms/blocks/estimate/noise_weighted_rigid.hpp"
#include "algorithms/blocks/estimate/rigid_transform.hpp"
#include "algorithms/blocks/matching/matched_points.hpp"
#include "harness/core/depth_noise.hpp"

using namespace rgbd;

namespace {
std::vector<Eigen::Vector3d> random_cloud(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  for (size_t i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), 2.0 + u(rng));
  return pts;
}
Pose known_pose() {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -0.25, 0.4);
  return T;
}
}  // namespace

TEST(RigidEstimate, RecoversKnownTransformExactly) {
  const auto src = random_cloud(50, 1);
  const Pose T = known_pose();
  std::vector<Eigen::Vector3d> dst;
  for (const auto& p : src) dst.push_back(T * p);
  const auto est = blocks::estimate_rigid(src, dst);
  ASSERT_TRUE(est);
  EXPECT_LT((est->matrix() - T.matrix()).norm(), 1e-10);
}

TEST(RigidEstimate, ThreePointsSufficeCollinearDoNot) {
  const Pose T = known_pose();
  std::vector<Eigen::Vector3d> src{{0, 0, 1}, {1, 0, 1}, {0, 1, 2}}, dst;
  for (const auto& p : src) dst.push_back(T * p);
  EXPECT_TRUE(blocks::estimate_rigid(src, dst));
  std::vector<Eigen::Vector3d> line{{0, 0, 1}, {1, 1, 1}, {2, 2, 1}}, line_dst;
  for (const auto& p : line) line_dst.push_back(T * p);
  std::string why;
  EXPECT_FALSE(blocks::estimate_rigid(line, line_dst, &why));
  EXPECT_NE(why.find("degenerate"), std::string::npos);
  EXPECT_FALSE(blocks::estimate_rigid({{0, 0, 1}, {1, 0, 1}}, {{0, 0, 1}, {1, 0, 1}}, &why));
}

TEST(AffineEstimate, RecoversAGeneralAffineMap) {
  const auto src = random_cloud(30, 2);
  Eigen::Matrix<double, 3, 4> M;
  M << 1.1, 0.05, -0.02, 0.3, 0.01, 0.95, 0.04, -0.1, -0.03, 0.02, 1.02, 0.2;
  std::vector<Eigen::Vector3d> dst;
  for (const auto& p : src) dst.push_back(M.leftCols<3>() * p + M.col(3));
  const auto est = blocks::estimate_affine(src, dst, 12);
  ASSERT_TRUE(est);
  EXPECT_LT((*est - M).norm(), 1e-10);
  for (double r : blocks::residuals(*est, src, dst)) EXPECT_LT(r, 1e-10);
}

TEST(AffineEstimate, ItsRigidPoseRefitsTheTranslationForTheRotation) {
  // The affine fit of a scene 3.5 m away shrunk by 1% about its centroid c (what errors in the source
  // points do to a least-squares linear part): dst = T (0.99 (src - c) + c). A = 0.99 R, and A's own
  // translation is T.t + 0.01 R c, 3.5 cm off. The rigid pose must be T exactly: the pairs' centroids
  // are related by T. (The old code kept A's translation.)
  auto src = random_cloud(40, 4);
  for (auto& p : src) p.z() += 1.5;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : src) c += p / double(src.size());
  const Pose T = known_pose();
  std::vector<Eigen::Vector3d> dst;
  for (const auto& p : src) dst.push_back(T * (0.99 * (p - c) + c));
  const auto M = blocks::estimate_affine(src, dst, 12);
  ASSERT_TRUE(M);
  EXPECT_GT((M->col(3) - T.translation()).norm(), 0.03);  // the affine translation is biased
  const Pose rigid = blocks::rigid_from_affine(*M, src, dst);
  EXPECT_LT((rigid.matrix() - T.matrix()).norm(), 1e-9);
}

TEST(AffineEstimate, NeedsTwelvePairsAndNonCoplanarPoints) {
  const Pose T = known_pose();
  auto src = random_cloud(11, 3);
  std::vector<Eigen::Vector3d> dst;
  for (const auto& p : src) dst.push_back(T * p);
  std::string why;
  EXPECT_FALSE(blocks::estimate_affine(src, dst, 12, &why));
  EXPECT_NE(why.find(">= 12"), std::string::npos) << why;
  // A wall: every point at z = 2. The 12 unknowns are not determined.
  std::vector<Eigen::Vector3d> wall, wall_dst;
  for (int i = 0; i < 20; ++i) wall.emplace_back(0.1 * i, 0.05 * (i % 7), 2.0);
  for (const auto& p : wall) wall_dst.push_back(T * p);
  EXPECT_FALSE(blocks::estimate_affine(wall, wall_dst, 12, &why));
  EXPECT_NE(why.find("coplanar"), std::string::npos) << why;
  EXPECT_NEAR(blocks::thinness(wall), 0.0, 1e-9);
  EXPECT_GT(blocks::thinness(random_cloud(200, 4)), 0.5);
}

// ---- Noise-weighted rigid fit (blocks/estimate/noise_weighted_rigid.hpp) ----

namespace {

/// Points 1-4 m deep across a 60-degree view, the depth range where the Kinect's noise varies ~50x.
std::vector<Eigen::Vector3d> deep_cloud(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> z(1.0, 4.0), a(-0.5, 0.5);
  std::vector<Eigen::Vector3d> pts;
  for (size_t i = 0; i < n; ++i) {
    const double d = z(rng);
    pts.emplace_back(a(rng) * d, a(rng) * d * 0.75, d);
  }
  return pts;
}

/// A sample of the model's noise at p: N(0, kinect_point_covariance(p)).
Eigen::Vector3d sensor_noise(const Eigen::Vector3d& p, double focal, double pixel_sigma, std::mt19937& rng) {
  std::normal_distribution<double> g;
  const Eigen::Matrix3d L = kinect_point_covariance(p, focal, pixel_sigma).llt().matrixL();
  return L * Eigen::Vector3d(g(rng), g(rng), g(rng));
}

}  // namespace

TEST(DepthNoise, CovarianceIsAxialAlongTheRayAndLateralAcrossIt) {
  const Eigen::Vector3d p(1.0, -0.5, 3.0);
  const Eigen::Matrix3d C = kinect_point_covariance(p, 525.0, 1.0);
  const Eigen::Vector3d ray = p.normalized();
  EXPECT_NEAR(ray.dot(C * ray), std::pow(0.0012 + 0.0019 * 2.6 * 2.6, 2), 1e-12);  // Nguyen et al. at 3 m
  const Eigen::Vector3d across = ray.cross(Eigen::Vector3d::UnitX()).normalized();
  EXPECT_NEAR(across.dot(C * across), std::pow(3.0 / 525.0, 2), 1e-12);  // 1 px at 3 m
}

TEST(NoiseWeightedRigid, ConvergesToAKnownTransformFromAnOffStart) {
  const auto src = deep_cloud(40, 3);
  const Pose T = known_pose();
  std::vector<Eigen::Vector3d> dst;
  for (const auto& p : src) dst.push_back(T * p);
  Pose start = T;
  start.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()).toRotationMatrix() * T.linear();
  start.translation() += Eigen::Vector3d(0.03, -0.02, 0.05);
  const Pose est = blocks::NoiseWeightedRigid{}.refine(src, dst, start);
  EXPECT_LT((est.matrix() - T.matrix()).norm(), 1e-9);
  // Under 3 pairs there is nothing to fit: the start comes back.
  const Pose same = blocks::NoiseWeightedRigid{}.refine({src[0], src[1]}, {dst[0], dst[1]}, start);
  EXPECT_LT((same.matrix() - start.matrix()).norm(), 1e-15);
}

TEST(NoiseWeightedRigid, BeatsUmeyamaUnderDepthDependentNoiseAndItsInformationIsTheCovariance) {
  // Monte Carlo over 300 noisy copies of one 60-pair scene drawn from the very noise model the fit
  // assumes: the weighted fit must be more accurate than the unweighted one, and as a maximum-likelihood
  // estimate its spread must match the inverse of its information matrix.
  const blocks::NoiseWeightedRigid fit;
  const auto src = deep_cloud(60, 4);
  const Pose T = known_pose();
  std::mt19937 rng(5);
  const int trials = 300;
  double err_weighted = 0, err_umeyama = 0;
  Eigen::Matrix<double, 6, 6> scatter = Eigen::Matrix<double, 6, 6>::Zero();
  std::vector<Eigen::Vector3d> dst_exact;
  for (const auto& p : src) dst_exact.push_back(T * p);
  for (int t = 0; t < trials; ++t) {
    std::vector<Eigen::Vector3d> s, d;
    for (size_t i = 0; i < src.size(); ++i) {
      s.push_back(src[i] + sensor_noise(src[i], fit.setting.focal_px, fit.setting.pixel_sigma, rng));
      d.push_back(dst_exact[i] + sensor_noise(dst_exact[i], fit.setting.focal_px, fit.setting.pixel_sigma, rng));
    }
    const auto u = blocks::estimate_rigid(s, d);
    ASSERT_TRUE(u);
    const Pose w = fit.refine(s, d, *u);
    err_weighted += (w.translation() - T.translation()).norm();
    err_umeyama += (u->translation() - T.translation()).norm();
    // The error as a left increment: w = exp(delta) T.
    const Pose D = w * T.inverse();
    Eigen::Matrix<double, 6, 1> delta;
    const Eigen::AngleAxisd aa(D.linear());
    delta << aa.angle() * aa.axis(), D.translation();
    scatter += delta * delta.transpose();
  }
  EXPECT_LT(err_weighted, 0.7 * err_umeyama)
      << "weighted " << err_weighted / trials << " m, Umeyama " << err_umeyama / trials << " m";
  const Eigen::Matrix<double, 6, 6> predicted = fit.information(src, dst_exact, T).inverse();
  const Eigen::Matrix<double, 6, 6> measured = scatter / trials;
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(std::sqrt(measured(k, k)), std::sqrt(predicted(k, k)), 0.15 * std::sqrt(predicted(k, k)))
        << "axis " << k;
}

// ---- Matches to 3D pairs (blocks/matching/matched_points.hpp) ----

TEST(MatchedPoints, KeepsMatchesWithDepthAtBothEndsInMatchOrderAndSelectsByIndex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector3d> source{{0, 0, 1}, {nan, nan, nan}, {2, 0, 1}};
  const std::vector<Eigen::Vector3d> target{{nan, nan, nan}, {1, 1, 1}, {2, 2, 1}};
  // query = source index, train = target index
  const std::vector<cv::DMatch> matches{{2, 2, 0.f}, {1, 1, 0.f}, {0, 0, 0.f}, {0, 1, 0.f}};
  std::vector<Eigen::Vector3d> src, dst;
  blocks::matched_points(matches, source, target, src, dst);
  ASSERT_EQ(src.size(), 2u);  // (1, 1): no source depth; (0, 0): no target depth
  EXPECT_EQ(src[0], source[2]);
  EXPECT_EQ(dst[0], target[2]);
  EXPECT_EQ(src[1], source[0]);
  EXPECT_EQ(dst[1], target[1]);
  blocks::select_pairs({1}, src, dst);
  ASSERT_EQ(src.size(), 1u);
  EXPECT_EQ(dst[0], target[1]);
}
