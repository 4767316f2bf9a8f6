// Paper 001: trilateration against hand-computed positions (eqs 3-5), the filter chain's
// outlier removal, landmark recognition and ranging on a synthetic robot sequence against its ground
// truth, and the whole `micp` method: it runs in landmark and landmark-free mode, says which, and its
// map building beats nothing worse than a bound on exact synthetic data.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/blocks/estimate/trilateration.hpp"
#include "algorithms/blocks/filters/outlier_removal.hpp"
#include "algorithms/methods.hpp"
#include "algorithms/micp/micp.hpp"
#include "apps/analysis/landmark_localisation.hpp"
#include "harness/registry/registry.hpp"
#include "harness/runner/runner.hpp"
#include "harness/synth/generator.hpp"
#include "test_support.hpp"

namespace rgbd {
namespace {

TEST(Trilateration, RecoversAPositionFromExactAndNoisyDistances) {
  // Paper 001 Table I, case 3's landmarks (cm -> m), robot at (4.5, 2.5).
  const std::vector<Eigen::Vector2d> L = {{6.0, 10.5}, {3.0, 9.0}, {4.5, 12.0}};
  const Eigen::Vector2d truth(4.5, 2.5);
  std::vector<double> d;
  for (const auto& p : L) d.push_back((p - truth).norm());
  const auto exact = blocks::Trilateration{}.solve(L, d);
  ASSERT_TRUE(exact);
  EXPECT_NEAR((exact->position - truth).norm(), 0.0, 1e-9);
  EXPECT_NEAR(exact->rms_residual, 0.0, 1e-9);
  // 1 cm on each distance moves the fix by centimetres, not metres.
  for (auto& v : d) v += 0.01;
  const auto noisy = blocks::Trilateration{}.solve(L, d);
  ASSERT_TRUE(noisy);
  EXPECT_LT((noisy->position - truth).norm(), 0.2);
}

TEST(Trilateration, CollinearLandmarksNeedAGuessForTheSide) {
  // Three posters on the wall y = 0; the robot at (1, 2) in the room (y > 0).
  const std::vector<Eigen::Vector2d> L = {{0.5, 0}, {1.5, 0}, {2.5, 0}};
  const Eigen::Vector2d truth(1.0, 2.0);
  std::vector<double> d;
  for (const auto& p : L) d.push_back((p - truth).norm());
  EXPECT_FALSE(blocks::Trilateration{}.solve(L, d));
  const auto fix = blocks::Trilateration{}.solve(L, d, Eigen::Vector2d(1.5, 1.0));
  ASSERT_TRUE(fix);
  EXPECT_NEAR((fix->position - truth).norm(), 0.0, 1e-6);
  EXPECT_FALSE(blocks::Trilateration{}.solve({{0, 0}, {1, 1}}, {1, 1}));  // fewer than 3
}

TEST(OutlierRemoval, DropsIsolatedPointsAndKeepsASurface) {
  blocks::ColorCloud::Ptr c(new blocks::ColorCloud);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      pcl::PointXYZRGB p;
      p.x = float(i) * 0.01f, p.y = float(j) * 0.01f, p.z = 1.0f;
      c->push_back(p);
    }
  for (int k = 0; k < 5; ++k) {
    pcl::PointXYZRGB p;
    p.x = 0.2f, p.y = 0.2f, p.z = 2.0f + float(k) * 0.3f;
    c->push_back(p);
  }
  const auto out = blocks::remove_statistical_outliers(c, 50, 1.0);
  for (const auto& p : *out) EXPECT_LT(p.z, 1.5f);
  EXPECT_GT(out->size(), 1400u);
}

/// micp through the registry on 2 threads, as the runner runs it.
CellResult run_micp(const Sequence& seq, const std::map<std::string, std::string>& params) {
  Registry reg;
  register_builtin_methods(reg);
  RunOptions opt;
  opt.threads = 2;
  return run_cell(*reg.create("micp", params), seq, opt);
}

std::map<std::string, double> global_counts(const CellResult& r) {
  return r.global ? std::map<std::string, double>(r.global->counts.begin(), r.global->counts.end())
                  : std::map<std::string, double>{};
}

synth::SequenceConfig robot_sequence() {
  synth::SequenceConfig c;  // paper 001's set-up: a robot 0.5 m high, landmarks low on the walls
  c.scene = "room-4.8x4.8";
  c.trajectory = "robot";
  c.frames = 30;
  c.seed = 1;
  c.landmarks = 24;
  c.landmark_height = 0.8;
  c.boxes = 4;
  c.free_boxes = 2;
  return c;
}

TEST(Micp, LandmarksAreRangedAndTheRobotLocalisedWithinFiveCentimetres) {
  const Sequence seq = open_dataset(test::synthetic_sequence(robot_sequence(), "micp_robot_30_l24"));
  Micp micp;
  const auto rows = localise_frames(micp, seq);
  size_t fixes = 0, ranged = 0;
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.landmarks.size(); ++i, ++ranged)
      EXPECT_NEAR(r.landmarks[i].distance, r.true_distances[i], 0.05);
    if (!r.calculated) continue;
    ++fixes;
    EXPECT_LT((*r.calculated - r.truth).norm(), 0.05) << "frame " << r.frame;
  }
  EXPECT_GT(ranged, 30u);
  EXPECT_GE(fixes, 3u);
}

// The CSV the claims are decided from: every frame, localised or not, the error as the distance of the
// calculated from the true floor position (3-4-5 triangle: 0.05 m).
TEST(Micp, LocalisationCsvHasEveryFrameAndTheErrorInMetres) {
  LocalisationRow fixed, missed;
  fixed.frame = 3;
  fixed.landmarks.resize(3);
  fixed.truth = Eigen::Vector2d(1.0, 2.0);
  fixed.calculated = Eigen::Vector2d(1.03, 2.04);
  missed.frame = 4;
  missed.truth = Eigen::Vector2d(1.5, 2.5);
  const std::string csv = localisation_csv({fixed, missed});
  EXPECT_EQ(csv,
            "frame,landmarks,localised,calculated_x_m,calculated_y_m,true_x_m,true_y_m,error_m\n"
            "3,3,1,1.030000,2.040000,1.000000,2.000000,0.050000\n"
            "4,0,0,,,1.500000,2.500000,\n");
}

// The summary the reproduction report reads: the mean over the localised frames only (here one, 0.05 m).
TEST(Micp, LocalisationSummaryIsTheMeanOverLocalisedFrames) {
  LocalisationRow fixed, missed;
  fixed.landmarks.resize(3);
  fixed.truth = Eigen::Vector2d(1.0, 2.0);
  fixed.calculated = Eigen::Vector2d(1.03, 2.04);
  const LocalisationSummary s = summarise_localisation({fixed, missed});
  EXPECT_EQ(s.frames, 2u);
  EXPECT_EQ(s.localised, 1u);
  EXPECT_NEAR(s.mean_error_m, 0.05, 1e-12);
  EXPECT_EQ(localisation_summary_csv(s), "frames,localised,mean_error_m\n2,1,0.050000\n");
  EXPECT_TRUE(std::isnan(summarise_localisation({missed}).mean_error_m));
  EXPECT_EQ(localisation_summary_csv(summarise_localisation({missed})), "frames,localised,mean_error_m\n1,0,\n");
}

TEST(Micp, LocalisingADatasetWithoutLandmarksIsAnInputError) {
  const std::string copy = test::scratch_dir("no_landmarks");
  std::filesystem::copy(test::synthetic_sequence(robot_sequence(), "micp_robot_30_l24"), copy,
                        std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(std::filesystem::path(copy) / "landmarks.txt");
  const Sequence seq = open_dataset(copy);
  Micp micp;
  EXPECT_NE(test::input_error_message([&] { localise_frames(micp, seq); }).find("no landmarks.txt"), std::string::npos);
}

// `rgbd-bench localise` builds micp through the registry with a results folder's (or --param) values.
TEST(Micp, LocalisationThroughTheRegistryHonoursItsParameters) {
  const Sequence seq = open_dataset(test::synthetic_sequence(robot_sequence(), "micp_robot_30_l24"));
  Registry reg;
  register_builtin_methods(reg);
  size_t ranged_default = 0, ranged_strict = 0;
  for (const auto& r : localise_frames(*make_localiser(reg, "micp", {}), seq)) ranged_default += r.landmarks.size();
  // A recognition threshold no poster reaches: nothing is ranged, so the parameter reached the method.
  for (const auto& r : localise_frames(*make_localiser(reg, "micp", {{"min_landmark_inliers", "100000"}}), seq))
    ranged_strict += r.landmarks.size();
  EXPECT_GT(ranged_default, 30u);
  EXPECT_EQ(ranged_strict, 0u);
  EXPECT_THROW(make_localiser(reg, "micp", {{"voxel", "-1"}}), ConfigError);
  // A method without the capability is refused by name.
  EXPECT_THROW(make_localiser(reg, "template_centroid_icp", {}), ConfigError);
}

TEST(Micp, AFirstFrameWithoutDepthDoesNotStopTheMap) {
  const std::string copy = test::scratch_dir("no_depth_first");
  std::filesystem::copy(test::synthetic_sequence(robot_sequence(), "micp_robot_30_l24"), copy,
                        std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  const Sequence seq = open_dataset(copy, DatasetOptions{1, 0, 8});
  cv::imwrite(seq.frames[0].depth_path, cv::Mat(480, 640, CV_16UC1, cv::Scalar(0)));
  Registry reg;
  register_builtin_methods(reg);
  const CellResult r = run_cell(*reg.create("micp", {}), seq, RunOptions{});
  ASSERT_TRUE(r.global.has_value()) << r.metrics_note;
  EXPECT_EQ(r.global->poses.size(), 8u);
  std::map<std::string, double> g(r.global->counts.begin(), r.global->counts.end());
  EXPECT_EQ(g["clouds_accepted"], 7);  // frame 1 starts the map, 2-7 register against it
  EXPECT_GT(g["map_points"], 1000);
  // Both stages of the global step are timed (runs.csv ms_global.*); the step's one timer once ended after the
  // result had been moved out, and its time was lost.
  std::set<std::string> stages;
  for (const auto& [name, ms] : r.global->times.ms) stages.insert(name);
  EXPECT_EQ(stages, (std::set<std::string>{"map_align", "map_update"}));
}

TEST(Micp, TheFitnessGateRejectsRetriesAndForcesCorruptedClouds) {
  // A case where clouds must be rejected. Frames 5-8 of 12 have their depth scaled
  // by 1.3 (a wrong depth scale: the cloud cannot align with the map, PCL fitness >> 0.01 m^2). Expected
  // (sec. II.C.3, three consecutive failures, then the next cloud goes in anyway): 5, 6, 7 retried and
  // rejected; 8 retried and forced; 1-4 and 9-11 accepted at the first pass. Without the gate every cloud
  // is accepted.
  const std::string copy = test::scratch_dir("micp_gate_corrupt");
  std::filesystem::copy(test::synthetic_sequence(robot_sequence(), "micp_robot_30_l24"), copy,
                        std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  const Sequence seq = open_dataset(copy, DatasetOptions{1, 0, 12});
  for (int k = 5; k <= 8; ++k) {
    cv::Mat d = cv::imread(seq.frames[k].depth_path, cv::IMREAD_UNCHANGED);
    d.convertTo(d, CV_16UC1, 1.3);
    cv::imwrite(seq.frames[k].depth_path, d);
  }
  for (const std::string mode : {"auto", "off"}) {
    const CellResult r = run_micp(seq, {{"landmarks", mode}});
    ASSERT_TRUE(r.global.has_value()) << r.metrics_note;
    auto g = global_counts(r);
    EXPECT_EQ(g["clouds_rejected"], 3) << mode;
    EXPECT_EQ(g["clouds_forced"], 1) << mode;
    EXPECT_EQ(g["clouds_retried"], 4) << mode;
    EXPECT_EQ(g["clouds_accepted"], 7) << mode;
    auto u = global_counts(run_micp(seq, {{"landmarks", mode}, {"fitness_gate", "false"}}));
    EXPECT_EQ(u["clouds_accepted"], 11) << mode;
    EXPECT_EQ(u["clouds_rejected"] + u["clouds_retried"] + u["clouds_forced"], 0) << mode;
  }
}

// Both modes on the robot sequence; and a landmark library that no frame recognises 3 of (here: a
// recognition threshold no poster reaches; on the `scan` sequences, a hand-held camera that never faces
// them) gives no landmark map frame: micp runs landmark-free, exactly as with `landmarks: off`. It used to
// predict every frame as a level robot-mounted Kinect (eqs 2 and 11) while frame 0 stayed at the identity:
// 0.7 m and 120 deg off, ATE 19 cm on scan_seed1 against 1.7 cm now. One test, so that the landmark-free
// run serves both checks.
TEST(Micp, RunsInLandmarkAndLandmarkFreeModeAndSaysWhich) {
  const Sequence seq = open_dataset(test::synthetic_sequence(robot_sequence(), "micp_robot_30_l24"));
  std::map<std::string, CellResult> runs;
  for (const std::string mode : {"auto", "off"}) {
    const CellResult& r = runs[mode] = run_micp(seq, {{"landmarks", mode}});
    ASSERT_TRUE(r.ate.has_value()) << mode;
    ASSERT_TRUE(r.ate_chained.has_value()) << mode;
    auto g = global_counts(r);
    if (mode == "off")
      EXPECT_EQ(g["frames_by_landmarks"], 0) << "landmark-free mode must not localise";
    else
      EXPECT_GT(g["frames_by_landmarks"], 0) << "landmark mode must use the landmarks";
    EXPECT_EQ(g["clouds_accepted"] + g["clouds_forced"] + g["clouds_rejected"], 29);
    std::cout << "micp landmarks=" << mode << ": ATE " << r.ate->error.rmse * 100 << " cm, chain "
              << r.ate_chained->error.rmse * 100 << " cm\n";
    // Measured: 1.56 cm (landmarks) and 2.52 cm (landmark-free) against 0.19 cm for the pairs' chain
    // alone: ICP of the 5 cm voxel clouds against the map costs accuracy on this clean sequence (stated in
    // the review that set this bound). The bound catches a pipeline that breaks (the old bound, 15 cm, did not).
    EXPECT_LT(r.ate->error.rmse, 0.04) << mode;
    EXPECT_LT(r.ate_chained->error.rmse, 0.01) << mode;
  }
  const CellResult unseen = run_micp(seq, {{"landmarks", "auto"}, {"min_landmark_inliers", "100000"}});
  const CellResult& off = runs["off"];
  ASSERT_TRUE(unseen.ate.has_value()) << unseen.metrics_note;
  EXPECT_EQ(global_counts(unseen)["frames_by_landmarks"], 0);
  // The same map building, step for step: before, every cloud here failed its first ICP pass from that
  // prediction and was retried (29 of 29) from the chain; on `scan` the retries failed too, and the
  // forced inserts went in at the prediction.
  EXPECT_EQ(global_counts(unseen), global_counts(off));
  EXPECT_NEAR(unseen.ate->error.rmse, off.ate->error.rmse, 1e-9);
}

}  // namespace
}  // namespace rgbd
