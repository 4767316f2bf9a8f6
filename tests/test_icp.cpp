// Point-to-point ICP (PCL) recovers a known small transform between two copies of one cloud.
#include <random>

#include <gtest/gtest.h>

#include "algorithms/blocks/refine/icp_point_to_point.hpp"

using namespace rgbd;

namespace {
/// Points on three orthogonal textured planes (a room corner) plus a box: fully constrained geometry.
std::vector<Eigen::Vector3f> corner_cloud() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.f, 2.f);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 3000; ++i) {
    pts.emplace_back(u(rng), u(rng), 0.f);
    pts.emplace_back(0.f, u(rng), u(rng));
    pts.emplace_back(u(rng), 0.f, u(rng));
  }
  return pts;
}
}  // namespace

TEST(IcpPointToPoint, RecoversAKnownTransform) {
  const auto target_pts = corner_cloud();
  Pose truth = Pose::Identity();  // target = truth * source
  truth.linear() = Eigen::AngleAxisd(0.03, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(0.03, -0.02, 0.015);
  std::vector<Eigen::Vector3f> source_pts;
  for (const auto& p : target_pts) source_pts.push_back((truth.inverse() * p.cast<double>()).cast<float>());
  const blocks::IcpCloud source(source_pts), target(target_pts);
  blocks::IcpPointToPoint icp;
  icp.setting.max_iterations = 50;
  const auto r = icp.align(source, target, Pose::Identity());
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.transform.translation() - truth.translation()).norm(), 1e-3);
  EXPECT_LT(rotation_angle(r.transform.inverse() * truth), 1e-3);
  EXPECT_LT(r.fitness, 1e-6);
}

TEST(IcpPointToPoint, EmptyCloudIsAnError) {
  const blocks::IcpCloud empty(std::vector<Eigen::Vector3f>{}), one(corner_cloud());
  EXPECT_THROW(blocks::IcpPointToPoint{}.align(empty, one, Pose::Identity()), std::invalid_argument);
}
