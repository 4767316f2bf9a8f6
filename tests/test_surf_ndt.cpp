// Method surf_ndt (paper 003) and its blocks: NDT, the homography filter and FLANN ratio matching
// against known answers; the method end to end on synthetic data and fr1/xyz; degenerate input.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "algorithms/blocks/matching/flann_matching.hpp"
#include "algorithms/blocks/refine/ndt.hpp"
#include "algorithms/blocks/robust/homography_filter.hpp"
#include "algorithms/methods.hpp"
#include "algorithms/surf_ndt/surf_ndt.hpp"
#include "harness/registry/registry.hpp"
#include "harness/runner/runner.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

/// Three walls of a room corner with bumps, sampled every 2 cm: NDT needs structure in every axis.
std::vector<Eigen::Vector3f> room_corner() {
  std::vector<Eigen::Vector3f> pts;
  for (float a = 0; a < 1.5f; a += 0.02f)
    for (float b = 0; b < 1.5f; b += 0.02f) {
      const float bump = 0.03f * std::sin(6 * a) * std::cos(5 * b);
      pts.emplace_back(a, b, bump);  // floor
      pts.emplace_back(a, bump, b);  // wall
      pts.emplace_back(bump, a, b);  // wall
    }
  return pts;
}

Pose small_motion() {
  Pose T = Pose::Identity();
  T.linear() = (Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.3, 1, 0.2).normalized())).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.03, -0.02, 0.015);
  return T;
}

CellResult run(const std::string& dir, const std::map<std::string, std::string>& params, int threads = 2,
               const DatasetOptions& o = {}) {
  Registry reg;
  register_builtin_methods(reg);
  const auto m = reg.create("surf_ndt", params);
  RunOptions opt;
  opt.threads = threads;
  return run_cell(*m, open_dataset(dir, o), opt);
}

std::string synthetic20() {
  synth::SequenceConfig c;
  c.scene = "room-4x5";
  c.frames = 20;
  c.seed = 4;
  return test::synthetic_sequence(c, "surf_ndt_20");
}

}  // namespace

TEST(Ndt, RecoversAKnownMotionFromIdentity) {
  const auto target = room_corner();
  const Pose T = small_motion();  // target = T * source
  std::vector<Eigen::Vector3f> source;
  for (const auto& p : target) source.push_back((T.inverse() * p.cast<double>()).cast<float>());
  blocks::NdtRefine::Setting s;
  s.resolution = 0.2;
  s.step_size = 0.02;
  s.transformation_epsilon = 1e-6;
  const auto r = blocks::NdtRefine{s}.align(source, target, Pose::Identity());
  const Pose err = T.inverse() * r.transform;
  EXPECT_LT(err.translation().norm(), 0.005);
  EXPECT_LT(Eigen::AngleAxisd(err.linear()).angle() * 180 / M_PI, 0.2);
  EXPECT_THROW(blocks::NdtRefine{}.align({}, target, Pose::Identity()), std::invalid_argument);
}

TEST(HomographyFilter, KeepsThePairsOfAKnownHomographyAndDropsOutliers) {
  const cv::Matx33d H(1.1, 0.05, 12, -0.03, 0.95, -7, 1e-4, -2e-4, 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 600);
  std::vector<cv::Point2f> from, to;
  for (int i = 0; i < 80; ++i) {
    from.emplace_back(u(rng), u(rng));
    const cv::Vec3d q = H * cv::Vec3d(from.back().x, from.back().y, 1);
    to.emplace_back(float(q[0] / q[2]), float(q[1] / q[2]));
  }
  for (int i = 0; i < 20; ++i) from.emplace_back(u(rng), u(rng)), to.emplace_back(u(rng), u(rng));  // outliers
  const auto kept = blocks::HomographyFilter{}.inliers(from, to);
  int true_kept = 0, false_kept = 0;
  for (int i : kept) (i < 80 ? true_kept : false_kept)++;
  EXPECT_EQ(true_kept, 80);
  EXPECT_LE(false_kept, 1) << "a random outlier lands within 3 px of the homography by chance, rarely";
  EXPECT_TRUE(blocks::HomographyFilter{}.inliers({from[0], from[1], from[2]}, {to[0], to[1], to[2]}).empty());
}

TEST(FlannRatioMatcher, MatchesIdenticalDescriptorsAndHonoursTheLaplacianSign) {
  cv::Mat d(40, 64, CV_32F);
  cv::randu(d, 0, 1);
  std::vector<cv::KeyPoint> k(40), k_flipped(40);
  for (int i = 0; i < 40; ++i) k[i].class_id = i % 2 ? 1 : -1, k_flipped[i].class_id = -k[i].class_id;
  const auto m = blocks::FlannRatioMatcher{}.match(d, k, d, k);
  ASSERT_EQ(m.size(), 40u);
  for (const auto& x : m) EXPECT_EQ(x.queryIdx, x.trainIdx);
  for (const auto& x : blocks::FlannRatioMatcher{}.match(d, k, d, k_flipped)) EXPECT_NE(x.queryIdx, x.trainIdx);
  EXPECT_TRUE(blocks::FlannRatioMatcher{}.match(cv::Mat(), k, d, k).empty());
}

TEST(SurfNdt, SyntheticSequenceIsAccurateAndThreadIndependent) {
  const std::string dir = synthetic20();
  const CellResult serial = run(dir, {}, 1), parallel = run(dir, {}, 2);
  ASSERT_TRUE(parallel.ate) << parallel.metrics_note;
  std::cout << "surf_ndt synthetic 20 frames: ATE RMSE " << parallel.ate->error.rmse * 100 << " cm\n";
  EXPECT_LT(parallel.ate->error.rmse, 0.01);
  for (const auto& p : parallel.pairs) EXPECT_TRUE(p.gt_success) << p.result.failure << " " << p.error.trans_cm;
  ASSERT_EQ(serial.trajectory.size(), parallel.trajectory.size());
  for (size_t i = 0; i < serial.trajectory.size(); ++i)
    EXPECT_EQ(serial.trajectory[i].pose.matrix(), parallel.trajectory[i].pose.matrix()) << "frame " << i;
}

TEST(SurfNdt, IdentityStartIsWorseThanTheFeatureGuessOnWideBaselines) {
  // Paper 003, Figs. 6 vs 7, on every 4th synthetic frame.
  DatasetOptions o;
  o.stride = 4;
  const CellResult guess = run(synthetic20(), {}, 2, o),
                   identity = run(synthetic20(), {{"initial_guess", "identity"}}, 2, o);
  ASSERT_TRUE(guess.ate && identity.ate);
  EXPECT_LT(guess.ate->error.rmse, identity.ate->error.rmse);
}

TEST(SurfNdt, ReportsTheFilteredPairsSoTheHarnessCountsTheWrongOnes) {
  // Figs 9-11 (homography_removes_bad_matches): the 3D pairs the match filter kept reach the harness,
  // which counts those off under the true motion; with no filter every FLANN match is kept.
  DatasetOptions o;
  o.stride = 4;
  const CellResult filtered = run(synthetic20(), {}, 2, o);
  const CellResult all = run(synthetic20(), {{"match_filter", "none"}, {"ndt_iterations", "0"}}, 2, o);
  ASSERT_EQ(filtered.pairs.size(), all.pairs.size());
  for (size_t k = 0; k < filtered.pairs.size(); ++k) {
    const auto &f = filtered.pairs[k], &a = all.pairs[k];
    ASSERT_TRUE(f.result.ok && a.result.ok) << f.result.failure << a.result.failure;
    EXPECT_GE(f.gt_outliers, 0) << "pair " << k << ": no correspondences reported";
    EXPECT_LE(f.gt_outliers, f.result.matches);
    EXPECT_LE(f.result.matches, a.result.matches) << "the filter only removes pairs";
    EXPECT_GE(a.gt_outliers, 0);
  }
}

TEST(SurfNdt, TumFr1XyzEveryFifthFrameUnderFiveCentimetres) {
  REQUIRE_SHARED_DATASET(dir, "tum_fr1_xyz");
  DatasetOptions o;
  o.stride = 5;
  const CellResult r = run(dir, {}, 2, o);
  ASSERT_TRUE(r.ate) << r.metrics_note;
  std::cout << "surf_ndt fr1/xyz every 5th frame: ATE RMSE " << r.ate->error.rmse * 100 << " cm\n";
  EXPECT_LT(r.ate->error.rmse, 0.05);
}

TEST(SurfNdt, FeaturelessOrDepthlessFramesFailThePairWithAReason) {
  const SurfNdt method{SurfNdt::Setting{}};
  const Intrinsics K = synth::synthetic_intrinsics();
  RgbdFrame flat;
  flat.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(120, 120, 120));
  flat.depth = cv::Mat(480, 640, CV_32F, cv::Scalar(2.0f));
  StageTimes t;
  const auto a = method.prepare(flat, K, t), b = method.prepare(flat, K, t);
  EXPECT_EQ(a->keypoints, 0u);
  PairContext ctx;
  const PairResult r = method.register_pair(*a, *b, ctx);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure.find("3D pairs"), std::string::npos) << r.failure;
  // NDT alone on frames without depth: refused with a reason, not a made-up pose.
  SurfNdt::Setting s;
  s.initial_guess = SurfNdt::Setting::InitialGuess::Identity;
  RgbdFrame no_depth = flat;
  no_depth.depth = cv::Mat(480, 640, CV_32F, cv::Scalar(0.0f));
  const SurfNdt identity{s};
  const auto c = identity.prepare(no_depth, K, t), d = identity.prepare(no_depth, K, t);
  const PairResult q = identity.register_pair(*c, *d, ctx);
  EXPECT_FALSE(q.ok);
  EXPECT_NE(q.failure.find("no valid depth"), std::string::npos) << q.failure;
}
