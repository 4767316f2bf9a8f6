// The Open3D and PCL baselines, parameterised over method x library like small_gicp's suites:
// each registers a synthetic handheld sequence (exact ground truth) accurately, gives the same numbers
// for any thread count, and starts from the benchmark's initial guess when given one. Also the
// pairwise perturbation benchmark and the comparison summary built on them.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "algorithms/methods.hpp"
#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/dataset.hpp"
#include "harness/registry/registry.hpp"
#include "harness/report/comparison.hpp"
#include "harness/results/experiment.hpp"
#include "harness/runner/pairwise.hpp"
#include "harness/runner/runner.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

struct Baseline {
  std::string key;
  std::map<std::string, std::string> params;
  double max_ate_m;  ///< measured on all 8 frames (when the baselines were added) plus ~30%; the first 5 frames
                     ///< measure below every bound (0.08-6.9 cm here, e.g. fpfh_ransac_icp 1.64 cm, fgr 6.91 cm)
  double min_success = 1.0;  ///< fraction of pairs within 5 cm / 2 deg of ground truth
};

void PrintTo(const Baseline& b, std::ostream* os) { *os << b.key; }

std::string synthetic8() {
  synth::SequenceConfig c;
  c.scene = "room-4x5";
  c.frames = 8;
  c.seed = 9;
  return test::synthetic_sequence(c, "baselines_8");
}

// The sequence-level check runs on its first 5 frames (4 pairs, 2 per thread): enough for accuracy and thread
// independence, at 5/8 of the time of all 8 (the 11 baselines x 2 runs were ~210 s of CI's CTest time).
constexpr size_t kBaselineFrames = 5;

CellResult run(const Baseline& b, int threads) {
  Registry reg;
  register_builtin_methods(reg);
  const auto m = reg.create(b.key, b.params);
  RunOptions opt;
  opt.threads = threads;
  DatasetOptions first_frames;
  first_frames.last = kBaselineFrames;
  return run_cell(*m, open_dataset(synthetic8(), first_frames), opt);
}

class BaselineOnSynthetic : public ::testing::TestWithParam<Baseline> {};

}  // namespace

TEST_P(BaselineOnSynthetic, IsAccurateAndThreadIndependent) {
  const Baseline& b = GetParam();
  const CellResult serial = run(b, 1), parallel = run(b, 2);
  ASSERT_TRUE(parallel.ate) << parallel.metrics_note;
  ASSERT_EQ(parallel.trajectory.size(), kBaselineFrames);
  std::cout << b.key << " synthetic " << kBaselineFrames << " frames: ATE RMSE " << parallel.ate->error.rmse * 100
            << " cm\n";
  EXPECT_LT(parallel.ate->error.rmse, b.max_ate_m);
  size_t ok = 0;
  for (const auto& p : parallel.pairs) ok += p.gt_success;
  EXPECT_GE(double(ok), b.min_success * double(parallel.pairs.size()))
      << ok << " of " << parallel.pairs.size() << " pairs";
  ASSERT_EQ(serial.trajectory.size(), parallel.trajectory.size());
  for (size_t i = 0; i < serial.trajectory.size(); ++i)
    EXPECT_EQ(serial.trajectory[i].pose.matrix(), parallel.trajectory[i].pose.matrix()) << "frame " << i;
  EXPECT_TRUE(parallel.peak_rss_mib && *parallel.peak_rss_mib >= parallel.start_rss_mib * 0.5);
}

INSTANTIATE_TEST_SUITE_P(
    Libraries, BaselineOnSynthetic,
    // The purely geometric ICPs drift on this noisy synthetic room (2-4.5 cm per pair, measured), far
    // more than on fr1/xyz; the photometric ones and GICP stay under 1 cm per pair.
    ::testing::Values(Baseline{"open3d_rgbd_odometry", {}, 0.02},
                      Baseline{"open3d_rgbd_odometry", {{"jacobian", "color"}}, 0.02},
                      Baseline{"open3d_icp_point_to_plane", {}, 0.075}, Baseline{"open3d_colored_icp", {}, 0.02},
                      Baseline{"open3d_fpfh_ransac_icp", {}, 0.02}, Baseline{"open3d_fgr", {}, 0.08, 0.5},
                      Baseline{"pcl_icp_point_to_point", {}, 0.045}, Baseline{"pcl_icp_point_to_plane", {}, 0.065},
                      Baseline{"pcl_gicp", {}, 0.02}, Baseline{"pcl_ndt", {}, 0.03},
                      Baseline{"pcl_ndt", {{"prior", "constant_velocity"}}, 0.03}),
    [](const ::testing::TestParamInfo<Baseline>& i) {
      std::string name = i.param.key;
      for (const auto& [k, v] : i.param.params) name += "_" + v;
      return name;
    });

TEST(Baselines, LocalMethodsStartFromTheGivenGuess) {
  // With a correspondence distance no pair can meet, ICP cannot move: the estimate is the start.
  Registry reg;
  register_builtin_methods(reg);
  const Sequence seq = open_dataset(synthetic8());
  Pose guess = Pose::Identity();
  guess.translation() = Eigen::Vector3d(0.3, -0.2, 0.1);
  guess.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (const char* key :
       {"pcl_icp_point_to_point", "pcl_icp_point_to_plane", "pcl_gicp", "open3d_icp_point_to_plane"}) {
    const auto m = reg.create(key, {{"max_correspondence_distance", "1e-6"}});
    StageTimes t;
    const auto a = m->prepare(load_frame(seq, 0), seq.intrinsics, t),
               b = m->prepare(load_frame(seq, 1), seq.intrinsics, t);
    PairContext ctx{0, 1, 1, &seq.intrinsics};
    ctx.initial_guess = guess;
    const PairResult r = m->register_pair(*a, *b, ctx);
    EXPECT_TRUE(r.T_target_source.isApprox(guess, 1e-5)) << key << "\n" << r.T_target_source.matrix();
    EXPECT_EQ(r.inliers, 0) << key;
  }
}

TEST(Baselines, ConstantVelocityPriorIsSequentialAndUsesThePreviousPair) {
  Registry reg;
  register_builtin_methods(reg);
  EXPECT_FALSE(reg.create("pcl_icp_point_to_point", {})->sequential());
  const auto m =
      reg.create("pcl_icp_point_to_point", {{"prior", "constant_velocity"}, {"max_correspondence_distance", "1e-6"}});
  EXPECT_TRUE(m->sequential());
  EXPECT_TRUE(reg.create("open3d_fgr", {})->sequential()) << "one process-wide generator: pairs in order";
  const Sequence seq = open_dataset(synthetic8());
  StageTimes t;
  const auto a = m->prepare(load_frame(seq, 0), seq.intrinsics, t),
             b = m->prepare(load_frame(seq, 1), seq.intrinsics, t);
  PairResult previous;
  previous.ok = true;
  previous.T_target_source.translation() = Eigen::Vector3d(0.01, 0.02, 0.03);
  PairContext ctx{0, 1, 1, &seq.intrinsics};
  ctx.previous = &previous;
  EXPECT_TRUE(m->register_pair(*a, *b, ctx).T_target_source.isApprox(previous.T_target_source, 1e-6));
  previous.ok = false;  // a failed pair gives no velocity: identity
  EXPECT_TRUE(m->register_pair(*a, *b, ctx).T_target_source.isApprox(Pose::Identity(), 1e-6));
}

TEST(Baselines, TooFewPointsFailThePairWithAReason) {
  Registry reg;
  register_builtin_methods(reg);
  RgbdFrame empty;
  empty.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  empty.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.f));
  const Intrinsics K;
  for (const char* key : {"pcl_icp_point_to_point", "pcl_ndt", "open3d_icp_point_to_plane", "open3d_fpfh_ransac_icp"}) {
    const auto m = reg.create(key, {});
    StageTimes t;
    const auto a = m->prepare(empty, K, t), b = m->prepare(empty, K, t);
    PairContext ctx{0, 1, 1, &K};
    const PairResult r = m->register_pair(*a, *b, ctx);
    EXPECT_FALSE(r.ok) << key;
    EXPECT_NE(r.failure.find("few"), std::string::npos) << key << ": " << r.failure;
  }
}

TEST(Pairwise, PerturbationHasTheRequestedMagnitudeAndFollowsTheSeed) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const Pose d = perturbation(0.1, 5, seed);
    EXPECT_NEAR(d.translation().norm(), 0.1, 1e-12);
    EXPECT_NEAR(rotation_angle(d) * 180 / M_PI, 5.0, 1e-9);
    EXPECT_EQ(d.matrix(), perturbation(0.1, 5, seed).matrix());
  }
  EXPECT_NE(perturbation(0.1, 5, 1).matrix(), perturbation(0.1, 5, 2).matrix());
  EXPECT_TRUE(perturbation(0, 0, 4).isApprox(Pose::Identity()));
}

TEST(Pairwise, BenchmarkRowsQuantilesAndThreadIndependence) {
  const std::string yaml =
      "name: pw\nseed: 3\npairwise: {pairs: 2, gap: 2, draws: 2, magnitudes: "
      "[{trans_m: 0, rot_deg: 0}, {trans_m: 0.02, rot_deg: 1}]}\n"
      "datasets:\n  - {name: syn, path: \"" +
      synthetic8() +
      "\"}\n"
      "methods:\n  - method: pcl_gicp\n  - method: open3d_fgr\n";
  const Experiment ex = parse_experiment(yaml, "test", "", "");
  Registry reg;
  register_builtin_methods(reg);
  std::map<int, CsvTable> tables;
  for (int threads : {1, 2}) {
    const std::string out = test::scratch_dir("t" + std::to_string(threads));
    ExperimentFlags flags;
    flags.threads = threads;
    EXPECT_EQ(run_pairwise(ex, reg, out, flags), 0u);
    tables[threads] = read_csv(out + "/pairwise.csv");
    EXPECT_TRUE(std::filesystem::exists(out + "/pairwise.md"));
    const CsvTable summary = read_csv(out + "/pairwise_summary.csv");
    EXPECT_EQ(summary.rows.size(), 4u);  // 2 methods x 2 magnitudes
  }
  const CsvTable& a = tables[1];
  ASSERT_EQ(a.rows.size(), 2u * 2 * 2 * 2);  // methods x pairs x magnitudes x draws
  const int start = a.column("start_trans_cm"), err = a.column("trans_err_cm"), rot = a.column("rot_err_deg"),
            method = a.column("method");
  for (size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i][err], tables[2].rows[i][err]) << "row " << i;
    EXPECT_EQ(a.rows[i][rot], tables[2].rows[i][rot]) << "row " << i;
    const double s = parse_number(a.rows[i][start]);
    EXPECT_TRUE(std::abs(s) < 1e-9 || std::abs(s - 2.0) < 1e-6) << s;
    if (a.rows[i][method] == "pcl_gicp")  // a local method: back to ground truth from 2 cm / 1 deg away
      EXPECT_LT(parse_number(a.rows[i][err]), 5.0) << "row " << i << " (the success threshold)";
  }
  const Experiment none =
      parse_experiment("name: x\ndatasets: [{path: /x}]\nmethods: [{method: pcl_gicp}]\n", "t", "", "");
  EXPECT_THROW(run_pairwise(none, reg, test::scratch_dir("none"), {}), ConfigError);
  // A cell step's section (a fused map) is refused with one line, not ignored.
  const Experiment mapped = parse_experiment(yaml + "map: {voxel: 0.01}\n", "test", "", "");
  try {
    run_pairwise(mapped, reg, test::scratch_dir("mapped"), {});
    ADD_FAILURE() << "pairwise ran an experiment with a map section";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("test.map: `rgbd-bench pairwise` runs no cell step"), std::string::npos)
        << e.what();
  }
}

TEST(Pairwise, ASweepPutsItsParameterAndValueInBothTables) {
  const std::string yaml =
      "name: pw_sweep\nseed: 3\npairwise: {pairs: 2, gap: 2, draws: 1, magnitudes: "
      "[{trans_m: 0.02, rot_deg: 1}]}\n"
      "datasets:\n  - {name: syn, path: \"" +
      synthetic8() +
      "\"}\n"
      "methods:\n  - {method: template_centroid_icp, label: t}\n"
      "  - {method: template_centroid_icp, label: t, sweep: {parameter: max_iterations, values: [5, 10]}}\n";
  const Experiment ex = parse_experiment(yaml, "test", "", "");
  Registry reg;
  register_builtin_methods(reg);
  const std::string out = test::scratch_dir("pw_sweep");
  ExperimentFlags flags;
  flags.progress = false;
  EXPECT_EQ(run_pairwise(ex, reg, out, flags), 0u);
  for (const char* file : {"pairwise.csv", "pairwise_summary.csv"}) {
    test::expect_sweep_columns(read_csv(out + "/" + file), file, "t", "max_iterations", {"5", "10"});
  }
}

TEST(ComparisonSummary, MarksTheBestValueAndNamesWhyAMethodDidNotRun) {
  CsvTable runs;
  runs.header = {"method", "dataset", "threads", "status", "ate_rmse_m", "success_rate", "frames_per_s", "note"};
  runs.rows = {{"a", "d", "1", "ok", "0.02", "0.9", "10", ""},
               {"b", "d", "1", "ok", "0.01", "0.8", "5", ""},
               {"c", "d", "1", "failed", "", "", "", "needs colour"}};
  const std::string md = comparison_summary(runs);
  EXPECT_NE(md.find("| b | **1.00** |"), std::string::npos) << md;  // lowest ATE
  EXPECT_NE(md.find("**90.0**"), std::string::npos) << md;          // highest success
  EXPECT_NE(md.find("**10.00**"), std::string::npos) << md;         // highest frame rate
  EXPECT_NE(md.find("| c | n/a: needs colour |"), std::string::npos) << md;
  runs.rows.resize(1);
  EXPECT_TRUE(comparison_summary(runs).empty()) << "one method: nothing to compare";
}

TEST(ComparisonSummary, BoldsABestOnlyWhenItsIntervalClearsTheRunnerUp) {
  // The ATE intervals of a and b overlap (a tie: both marked, neither bold); c is clear of both.
  CsvTable runs;
  runs.header = {"method", "dataset", "threads", "status", "ate_rmse_m", "ate_rmse_lo_m", "ate_rmse_hi_m", "note"};
  runs.rows = {{"a", "d", "1", "ok", "0.020", "0.015", "0.026", ""},
               {"b", "d", "1", "ok", "0.022", "0.018", "0.030", ""},
               {"c", "d", "1", "ok", "0.050", "0.045", "0.060", ""}};
  std::string md = comparison_summary(runs);
  EXPECT_NE(md.find("| a | ≈ 2.00 [1.50, 2.60] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | ≈ 2.20 [1.80, 3.00] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| c | 5.00 [4.50, 6.00] |"), std::string::npos) << md;
  runs.rows[1] = {"b", "d", "1", "ok", "0.040", "0.035", "0.044", ""};  // now clear of a's interval
  md = comparison_summary(runs);
  EXPECT_NE(md.find("| a | **2.00 [1.50, 2.60]** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 4.00 [3.50, 4.40] |"), std::string::npos) << md;
}
