// Paper 004's blocks and method: Harris corners, the locality / depth constrained matcher (eqs 7-9),
// the pose graph (information matrix, loop closure, pruning), and `harris_surf_constrained` end to end.
#include <iostream>
#include <random>

#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/features/harris.hpp"
#include "algorithms/blocks/mapping/pose_graph.hpp"
#include "algorithms/blocks/matching/constrained_matching.hpp"
#include "algorithms/blocks/robust/ransac.hpp"
#include "algorithms/methods.hpp"
#include "harness/io/dataset.hpp"
#include "harness/registry/registry.hpp"
#include "harness/runner/runner.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

Pose motion(double yaw, Eigen::Vector3d t) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.translation() = t;
  return p;
}

CellResult run_harris(const std::map<std::string, std::string>& params, int threads) {
  synth::SequenceConfig c;
  c.scene = "room-4x5";
  c.frames = 24;
  c.seed = 6;
  Registry reg;
  register_builtin_methods(reg);
  RunOptions opt;
  opt.threads = threads;
  return run_cell(*reg.create("harris_surf_constrained", params), open_dataset(test::synthetic_sequence(c, "hsc_24")),
                  opt);
}

}  // namespace

TEST(Harris, FindsCheckerboardCornersAndNothingOnAFlatImage) {
  cv::Mat board(200, 200, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < 200; y += 40)
    for (int x = (y / 40) % 2 * 40; x < 200; x += 80) cv::rectangle(board, {x, y, 40, 40}, cv::Scalar(255), cv::FILLED);
  const auto corners = blocks::HarrisDetector{}.detect(board);
  ASSERT_GE(corners.size(), 9u);  // the 4 x 4 inner corners, within a pixel or two
  for (const auto& k : corners) {
    EXPECT_NEAR(std::fmod(k.pt.x + 20, 40.f), 20.f, 3.f) << k.pt;
    EXPECT_EQ(k.size, 15.f);
  }
  EXPECT_TRUE(blocks::HarrisDetector{}.detect(cv::Mat(100, 100, CV_8UC1, cv::Scalar(128))).empty());
  EXPECT_TRUE(blocks::HarrisDetector{}.detect(cv::Mat()).empty());
}

TEST(ConstrainedMatcher, KeepsConsistentMatchesAndDropsNeighbourAndDepthViolations) {
  // 30 features on a jittered grid 25 px apart; frame k+1 sees them shifted by (6, -4) px. Matches: all
  // correct, except three pointing at far-away features and one whose depth jumps by 0.5 m.
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> jitter(-3, 3);
  std::vector<cv::KeyPoint> k, k1;
  std::vector<float> dk, dk1;
  for (int i = 0; i < 30; ++i) {
    const cv::Point2f p(100 + 25 * (i % 6) + jitter(rng), 100 + 25 * (i / 6) + jitter(rng));
    k.emplace_back(p, 15.f);
    k1.emplace_back(p + cv::Point2f(6, -4), 15.f);
    dk.push_back(2.0f + 0.01f * i);
    dk1.push_back(dk.back() + 0.02f);
  }
  std::vector<cv::DMatch> matches;
  for (int i = 0; i < 30; ++i) matches.emplace_back(i, i, 0.f);                  // query = k+1, train = k
  matches[3].trainIdx = 29, matches[17].trainIdx = 0, matches[25].trainIdx = 5;  // wrong: 70-140 px off
  dk1[10] = dk[10] + 0.5f;
  const auto r = blocks::ConstrainedMatcher{}.filter(matches, k1, k, dk1, dk);
  for (const auto& m : r.kept) {
    EXPECT_EQ(m.queryIdx, m.trainIdx) << "a wrong match survived";
    EXPECT_NE(m.queryIdx, 10) << "the depth violation survived";
  }
  // Wrong matches also fail eqs 7-8 for the correct features they neighbour (the paper requires all
  // three neighbours to agree): at most 26 (30 - 3 wrong - 1 depth) survive, 12 here.
  EXPECT_LE(r.kept.size(), 26u);
  EXPECT_GE(r.kept.size(), 10u);
  EXPECT_EQ(r.after_neighbour, r.kept.size() + 1) << "only the depth violation fails eq 9 alone";
  EXPECT_TRUE(blocks::ConstrainedMatcher{}.filter({matches[0], matches[1]}, k1, k, dk1, dk).kept.empty());
}

TEST(PoseGraph, InformationMatrixOfPointsAsOpen3d) {
  const std::vector<Eigen::Vector3d> pts{{1, 2, 3}, {-1, 0, 2}, {0.5, -2, 1}};
  const blocks::Information I = blocks::information_from_points(pts);
  EXPECT_TRUE(I.isApprox(I.transpose()));
  const Eigen::Matrix3d t_block = I.bottomRightCorner<3, 3>(), r_block = I.topLeftCorner<3, 3>();
  EXPECT_TRUE(t_block.isApprox(3 * Eigen::Matrix3d::Identity()));
  // Rotation block: sum of (|p|^2 I - p p^T), the inertia of the points.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) inertia += p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose();
  EXPECT_TRUE(r_block.isApprox(inertia)) << I;
}

TEST(PoseGraph, LoopClosureRemovesDriftAndAWrongClosureIsPruned) {
  // A square of 8 poses; odometry carries a 2 cm bias per step; one closure from the last to the first.
  std::vector<Pose> truth{Pose::Identity()};
  for (int i = 1; i < 8; ++i) truth.push_back(truth.back() * motion(M_PI / 4, {0.5, 0, 0}));
  std::vector<blocks::PoseGraphEdge> edges;
  std::vector<Pose> chained{Pose::Identity()};
  std::vector<Eigen::Vector3d> cloud;
  for (int i = 0; i < 40; ++i) cloud.emplace_back(std::sin(i) * 2, std::cos(3 * i), 2 + 0.05 * i);
  const auto info = blocks::information_from_points(cloud);
  for (int i = 1; i < 8; ++i) {
    Pose odo = truth[i - 1].inverse() * truth[i];
    odo.translation() += Eigen::Vector3d(0.02, 0, 0);
    edges.push_back({size_t(i), size_t(i - 1), odo, info, false});
    chained.push_back(chained.back() * odo);
  }
  auto error = [&](const std::vector<Pose>& p) { return (p[7].translation() - truth[7].translation()).norm(); };
  const blocks::PoseGraphOptimiser opt;
  auto good = edges;
  good.push_back({7, 0, truth[0].inverse() * truth[7], info, true});
  const auto fixed = opt.optimise(chained, good);
  EXPECT_LT(error(fixed.poses), 0.5 * error(chained)) << "closure halves the end-point drift at least";
  EXPECT_EQ(fixed.loop_closures_kept, 1u);
  auto bad = edges;
  bad.push_back({7, 0, motion(1.0, {2, 1, 0}), info, true});  // a wrong closure: 2 m, 57 deg off
  const auto pruned = opt.optimise(chained, bad);
  EXPECT_EQ(pruned.loop_closures_kept, 0u);
  EXPECT_LT(std::abs(error(pruned.poses) - error(chained)), 0.02) << "the pruned closure does not bend the chain";
  EXPECT_THROW(opt.optimise(chained, {{9, 0, Pose::Identity(), info, false}}), std::invalid_argument);
}

TEST(HarrisSurfConstrained, SyntheticSequenceIsAccurateThreadIndependentAndTheGraphHelps) {
  const CellResult serial = run_harris({}, 1), parallel = run_harris({}, 2);
  ASSERT_TRUE(parallel.ate && parallel.ate_chained) << parallel.metrics_note;
  std::cout << "harris_surf_constrained synthetic 24 frames: ATE RMSE " << parallel.ate->error.rmse * 100
            << " cm (chain " << parallel.ate_chained->error.rmse * 100 << " cm)\n";
  EXPECT_LT(parallel.ate->error.rmse, 0.02);
  EXPECT_LE(parallel.ate->error.rmse, parallel.ate_chained->error.rmse + 0.002);
  size_t ok = 0;
  for (const auto& p : parallel.pairs) ok += p.gt_success;
  EXPECT_EQ(ok, parallel.pairs.size());
  ASSERT_EQ(serial.trajectory.size(), parallel.trajectory.size());
  for (size_t i = 0; i < serial.trajectory.size(); ++i)
    EXPECT_EQ(serial.trajectory[i].pose.matrix(), parallel.trajectory[i].pose.matrix()) << "frame " << i;
  // Both stages of the global step are timed (runs.csv ms_global.*): the pose graph's timer once ended after
  // the result had been moved out, and its time was lost.
  ASSERT_TRUE(parallel.global.has_value());
  std::set<std::string> stages;
  for (const auto& [name, ms] : parallel.global->times.ms) stages.insert(name);
  EXPECT_EQ(stages, (std::set<std::string>{"loop_closure", "pose_graph"}));
}

namespace {
/// A pair with injected outliers of known count (paper 004 sec. 7.1's comparison, by construction):
/// 100 features on a grid, seen again shifted by (6, -4) px; 6 of them matched to a wrong feature 150 px
/// away whose 3D point lies 2 cm from the right one (inside the robust threshold T = 3 cm, so no
/// estimator can reject them, and outliers at the 1 cm ground-truth test); 4 matched correctly in the
/// image but with a depth 0.5 m off (gross: every estimator rejects them, and so does eq 9).
struct InjectedPair {
  std::vector<cv::KeyPoint> source_kp, target_kp;
  std::vector<float> source_depth, target_depth;
  std::vector<Eigen::Vector3d> source_xyz, target_xyz;
  std::vector<cv::DMatch> matches;
  Pose truth;  ///< target <- source
  static constexpr int kNearMiss = 6, kGross = 4;
};
InjectedPair injected_pair() {
  InjectedPair p;
  p.truth = motion(0.02, {0.03, 0.01, 0.02});
  for (int i = 0; i < 100; ++i) {
    const cv::Point2f px(60 + 50 * (i % 10), 40 + 40 * (i / 10));
    const Eigen::Vector3d X(0.004 * (px.x - 320), 0.004 * (px.y - 240), 2.0 + 0.01 * (i % 7));
    p.target_kp.emplace_back(px, 15.f);
    p.source_kp.emplace_back(px + cv::Point2f(6, -4), 15.f);
    p.target_xyz.push_back(X);
    p.source_xyz.push_back(p.truth.inverse() * X);
    p.matches.emplace_back(i, i, 0.f);
  }
  for (int j = 0; j < InjectedPair::kNearMiss; ++j) {  // spread over the grid: 11, 28, 45, 62, 79, 96
    const int q = 11 + 17 * j;
    p.target_kp.emplace_back(p.target_kp[q].pt + cv::Point2f(150, 0), 15.f);
    p.target_xyz.push_back(p.target_xyz[q] + Eigen::Vector3d(0.02, 0, 0));
    p.matches[q].trainIdx = int(p.target_kp.size()) - 1;
  }
  for (int g : {4, 33, 57, 81}) p.source_xyz[g].z() += 0.5;
  for (const auto& x : p.source_xyz) p.source_depth.push_back(float(x.z()));
  for (const auto& x : p.target_xyz) p.target_depth.push_back(float(x.z()));
  return p;
}
/// Ground-truth outliers (1 cm) among the robust estimate's inliers.
int outliers_left(const InjectedPair& p, const std::vector<cv::DMatch>& matches, blocks::RansacRigid::Score score) {
  std::vector<Eigen::Vector3d> src, dst;
  for (const auto& m : matches) src.push_back(p.source_xyz[m.queryIdx]), dst.push_back(p.target_xyz[m.trainIdx]);
  blocks::RansacRigid est;
  est.setting.score = score;
  est.setting.inlier_threshold = 0.03;
  const auto r = est.estimate(src, dst, 5);
  EXPECT_TRUE(r.ok);
  int outliers = 0;
  for (int i : r.inliers) outliers += (p.truth * src[i] - dst[i]).norm() > 0.01;
  return outliers;
}
}  // namespace

class ConstrainedVsPlain : public ::testing::TestWithParam<blocks::RansacRigid::Score> {};

TEST_P(ConstrainedVsPlain, InjectedOutliersLeftAfterTheEstimatorAreKnown) {
  // Replaces an end-to-end comparison on synthetic pairs where both matchers left ~0 outliers and
  // "constrained <= plain" could not fail.
  const InjectedPair p = injected_pair();
  EXPECT_EQ(outliers_left(p, p.matches, GetParam()), InjectedPair::kNearMiss)
      << "plain: the estimator keeps the 2 cm ones";
  const auto constrained =
      blocks::ConstrainedMatcher{}.filter(p.matches, p.source_kp, p.target_kp, p.source_depth, p.target_depth);
  ASSERT_GE(constrained.kept.size(), 50u);
  EXPECT_EQ(outliers_left(p, constrained.kept, GetParam()), 0) << "eqs 7-9 drop every injected outlier";
  for (const auto& m : constrained.kept) EXPECT_EQ(m.queryIdx, m.trainIdx);
}

INSTANTIATE_TEST_SUITE_P(Estimators, ConstrainedVsPlain,
                         ::testing::Values(blocks::RansacRigid::Score::Ransac, blocks::RansacRigid::Score::Msac,
                                           blocks::RansacRigid::Score::Mlesac),
                         [](const ::testing::TestParamInfo<blocks::RansacRigid::Score>& i) {
                           return std::string(blocks::robust_score_name(i.param));
                         });

TEST(HarrisSurfConstrained, EveryPairReportsItsCorrespondencesForTheOutlierCount) {
  const CellResult constrained = run_harris({{"graph", "false"}}, 2);
  for (const auto& p : constrained.pairs) EXPECT_GE(p.gt_outliers, 0) << "every pair reports its correspondences";
}

TEST(Harris, SubpixelRefinementFindsCornersBetweenPixels) {
  // A checkerboard drawn at 8x and shrunk by area averaging: an edge at big-image column B lands at
  // B / 8 - 0.5 in the small image (pixel centres at integers). Offsets of 7 and 9 big pixels put the inner
  // corners at (40 i + 0.375, 40 j + 0.625), at least 0.53 px from every pixel centre.
  const int up = 8, bx = 7, by = 9;
  cv::Mat big(200 * up, 200 * up, CV_8UC1, cv::Scalar(40));
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x)
      if ((x + y) % 2 == 0)
        cv::rectangle(big, cv::Rect(x * 40 * up + bx, y * 40 * up + by, 40 * up, 40 * up), cv::Scalar(220), cv::FILLED);
  cv::Mat board;
  cv::resize(big, board, cv::Size(200, 200), 0, 0, cv::INTER_AREA);
  const double ox = bx / double(up) - 0.5, oy = by / double(up) - 0.5;
  auto worst_error = [&](int half_window) {
    blocks::HarrisDetector h;
    h.setting.subpixel_half_window = half_window;
    double worst = 0;
    int inner = 0;
    for (const auto& k : h.detect(board)) {
      const double ex = std::round((k.pt.x - ox) / 40) * 40 + ox, ey = std::round((k.pt.y - oy) / 40) * 40 + oy;
      if (ex < 20 || ey < 20 || ex > 180 || ey > 180) continue;  // the board's outer edge has no corners
      ++inner;
      worst = std::max(worst, std::hypot(k.pt.x - ex, k.pt.y - ey));
    }
    EXPECT_GE(inner, 16) << "half window " << half_window;
    return worst;
  };
  EXPECT_LT(worst_error(3), 0.1);  // refined
  EXPECT_GT(worst_error(0), 0.5);  // whole pixels: 0.53 px at best
}
