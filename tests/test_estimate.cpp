// Rigid (Umeyama) and affine (paper 002 eq 12) least-squares estimates against known transforms.
#include <random>

#include <gtest/gtest.h>

#include "algorithms/blocks/estimate/rigid_transform.hpp"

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
