// The PCL local registration blocks (point-to-point ICP, point-to-plane ICP, GICP) each recover a known
// small transform between two copies of one cloud, and report their inliers the same way.
#include <random>

#include <gtest/gtest.h>
#include <omp.h>
#include <pcl/registration/correspondence_estimation.h>

#include "algorithms/blocks/refine/gicp.hpp"
#include "algorithms/blocks/refine/icp_point_to_plane.hpp"
#include "algorithms/blocks/refine/icp_point_to_point.hpp"
#include "algorithms/blocks/refine/parallel_correspondences.hpp"

using namespace rgbd;

namespace {
/// Points on three orthogonal planes (a room corner), with their normals: fully constrained geometry.
struct Corner {
  std::vector<Eigen::Vector3f> points, normals;
};
Corner corner_cloud() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.f, 2.f);
  Corner c;
  for (int i = 0; i < 3000; ++i) {
    c.points.emplace_back(u(rng), u(rng), 0.f), c.normals.emplace_back(0.f, 0.f, 1.f);
    c.points.emplace_back(0.f, u(rng), u(rng)), c.normals.emplace_back(1.f, 0.f, 0.f);
    c.points.emplace_back(u(rng), 0.f, u(rng)), c.normals.emplace_back(0.f, 1.f, 0.f);
  }
  return c;
}

Pose known_transform() {  // target = truth * source
  Pose truth = Pose::Identity();
  truth.linear() = Eigen::AngleAxisd(0.03, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(0.03, -0.02, 0.015);
  return truth;
}

Corner moved(const Corner& c, const Pose& T) {
  Corner out;
  for (size_t i = 0; i < c.points.size(); ++i) {
    out.points.push_back((T * c.points[i].cast<double>()).cast<float>());
    out.normals.push_back((T.linear() * c.normals[i].cast<double>()).cast<float>());
  }
  return out;
}

void expect_recovered(const Pose& estimate, const Pose& truth, double tol) {
  EXPECT_LT((estimate.translation() - truth.translation()).norm(), tol);
  EXPECT_LT(rotation_angle(estimate.inverse() * truth), tol);
}
}  // namespace

TEST(IcpPointToPoint, RecoversAKnownTransform) {
  const Corner target_c = corner_cloud();
  const Pose truth = known_transform();
  const blocks::IcpCloud source(moved(target_c, truth.inverse()).points), target(target_c.points);
  blocks::IcpPointToPoint icp;
  icp.setting.max_iterations = 50;
  const auto r = icp.align(source, target, Pose::Identity());
  EXPECT_TRUE(r.converged);
  expect_recovered(r.transform, truth, 1e-3);
  EXPECT_LT(r.rmse, 1e-3);
  EXPECT_EQ(r.inliers, int(source.size()));
}

TEST(IcpPointToPoint, EmptyCloudIsAnError) {
  const blocks::IcpCloud empty(std::vector<Eigen::Vector3f>{}), one(corner_cloud().points);
  EXPECT_THROW(blocks::IcpPointToPoint{}.align(empty, one, Pose::Identity()), std::invalid_argument);
}

TEST(IcpPointToPlane, RecoversAKnownTransform) {
  const Corner target_c = corner_cloud(), source_c = moved(target_c, known_transform().inverse());
  const blocks::OrientedCloud source(source_c.points, source_c.normals), target(target_c.points, target_c.normals);
  const auto r = blocks::IcpPointToPlane{}.align(source, target, Pose::Identity());
  EXPECT_TRUE(r.converged);
  expect_recovered(r.transform, known_transform(), 1e-3);
  EXPECT_LT(r.rmse, 1e-3);
  EXPECT_EQ(r.inliers, int(source.size()));
}

TEST(IcpPointToPlane, NeedsANormalPerPointAndPoints) {
  const Corner c = corner_cloud();
  EXPECT_THROW(blocks::OrientedCloud(c.points, {}), std::invalid_argument);
  const blocks::OrientedCloud empty({}, {}), one(c.points, c.normals);
  EXPECT_THROW(blocks::IcpPointToPlane{}.align(empty, one, Pose::Identity()), std::invalid_argument);
}

TEST(Gicp, RecoversAKnownTransform) {
  const Corner target_c = corner_cloud();
  const blocks::IcpCloud source(moved(target_c, known_transform().inverse()).points), target(target_c.points);
  const auto r = blocks::Gicp{}.align(source, target, Pose::Identity());
  EXPECT_TRUE(r.converged);
  expect_recovered(r.transform, known_transform(), 1e-3);
  EXPECT_EQ(r.inliers, int(source.size()));
}

TEST(Gicp, EmptyCloudIsAnError) {
  const blocks::IcpCloud empty(std::vector<Eigen::Vector3f>{}), one(corner_cloud().points);
  EXPECT_THROW(blocks::Gicp{}.align(empty, one, Pose::Identity()), std::invalid_argument);
}

TEST(ParallelCorrespondences, ThePairsAndOrderOfPclsSearchOnAnyThreadCount) {
  // PCL's serial CorrespondenceEstimation is the reference: the same (source, target, distance) triples in
  // the same order, with the distance cut dropping some, on 1 and on 3 threads.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  pcl::PointCloud<pcl::PointXYZ>::Ptr source(new pcl::PointCloud<pcl::PointXYZ>),
      target(new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i < 4000; ++i) source->push_back(pcl::PointXYZ(u(rng), u(rng), u(rng)));
  for (int i = 0; i < 3000; ++i) target->push_back(pcl::PointXYZ(u(rng), u(rng), 0.5f * u(rng)));
  pcl::registration::CorrespondenceEstimation<pcl::PointXYZ, pcl::PointXYZ, float> serial;
  serial.setInputSource(source);
  serial.setInputTarget(target);
  pcl::Correspondences expected;
  serial.determineCorrespondences(expected, 0.05);
  ASSERT_GT(expected.size(), 500u);
  ASSERT_LT(expected.size(), source->size());  // the cut is exercised
  for (const int threads : {1, 3}) {
    omp_set_num_threads(threads);
    blocks::ParallelCorrespondenceEstimation<pcl::PointXYZ> parallel;
    parallel.setInputSource(source);
    parallel.setInputTarget(target);
    pcl::Correspondences got;
    parallel.determineCorrespondences(got, 0.05);
    ASSERT_EQ(got.size(), expected.size()) << threads << " threads";
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].index_query, expected[i].index_query);
      EXPECT_EQ(got[i].index_match, expected[i].index_match);
      EXPECT_EQ(got[i].distance, expected[i].distance);
    }
  }
  omp_set_num_threads(omp_get_num_procs());
}

TEST(IcpPointToPoint, TheSameResultToTheLastBitOnOneAndThreeThreads) {
  // Its nearest-neighbour queries run on the caller's OpenMP threads (a frame-to-map step); the answer may
  // not depend on how many.
  const Corner target_c = corner_cloud();
  const blocks::IcpCloud source(moved(target_c, known_transform().inverse()).points), target(target_c.points);
  blocks::IcpPointToPoint icp;
  omp_set_num_threads(1);
  const auto one = icp.align(source, target, Pose::Identity());
  omp_set_num_threads(3);
  const auto three = icp.align(source, target, Pose::Identity());
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one.transform.matrix(), three.transform.matrix());
  EXPECT_EQ(one.inliers, three.inliers);
  EXPECT_EQ(one.rmse, three.rmse);
  EXPECT_EQ(one.fitness_score, three.fitness_score);
}
