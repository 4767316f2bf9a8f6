// Plots of a results folder: the per-frame errors behind the trajectory plots are the ATE's own
// (their RMS is the ATE, an estimate that is the truth moved rigidly lands on the truth after alignment),
// and a plotting failure is reported without touching the numeric results.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "harness/io/csv.hpp"
#include "harness/io/dataset.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/metrics/ate.hpp"
#include "harness/report/plots.hpp"
#include "harness/results/result_maps.hpp"
#include "test_support.hpp"

namespace rgbd {
namespace {
namespace fs = std::filesystem;

/// A results folder by hand: config.yaml with one synthetic dataset, a runs.csv row, and two trajectories:
/// `moved` (the truth under one rigid motion) and `noisy` (the truth with every third pose 3 cm off).
std::string results_folder(Trajectory& truth) {
  const std::string dir = test::scratch_dir("results");
  std::ofstream(dir + "/runs.csv") << "method,dataset,threads,repeat,status,frames,total_s,ate_rmse_m\n"
                                      "moved,tiny,1,0,ok,9,1.0,0\n";
  synth::SequenceConfig c;
  c.scene = "room-4x5";
  c.frames = 9;
  c.seed = 5;
  const std::string data = test::synthetic_sequence(c, "plots_9");
  const auto seq = open_dataset(data);
  std::ofstream(dir + "/config.yaml") << "name: plots_test\ndatasets:\n  - {name: tiny, data: " << data
                                      << "}\nmethods:\n  - method: moved\n  - method: noisy\n";
  truth.clear();
  for (const auto& f : seq.frames) truth.push_back({f.stamp, *f.gt_pose});
  Pose motion = Pose::Identity();
  motion.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  motion.translation() = Eigen::Vector3d(1, 2, 3);
  Trajectory moved = truth, noisy = truth;
  for (auto& p : moved) p.pose = motion * p.pose;
  for (size_t i = 0; i < noisy.size(); i += 3) noisy[i].pose.translation() += Eigen::Vector3d(0.03, 0, 0);
  fs::create_directories(dir + "/trajectories");
  std::ofstream(dir + "/trajectories/moved__tiny__t1_r0.txt") << format_tum_trajectory(moved);
  std::ofstream(dir + "/trajectories/noisy__tiny__t1_r0.txt") << format_tum_trajectory(noisy);
  return dir;
}

TEST(Plots, PerFrameErrorsAreTheAtesResiduals) {
  Trajectory truth;
  const std::string dir = results_folder(truth);
  EXPECT_EQ(write_trajectory_errors(dir, results_datasets(dir, "")), 2u);
  const CsvTable t = read_csv(dir + "/plots/trajectory_errors.csv");
  ASSERT_EQ(t.rows.size(), 18u);
  double sq = 0;
  size_t n = 0;
  for (const auto& r : t.rows) {
    const double err = std::stod(r[t.column("err_m")]);
    const Eigen::Vector3d gt(std::stod(r[t.column("gt_x")]), std::stod(r[t.column("gt_y")]),
                             std::stod(r[t.column("gt_z")]));
    const Eigen::Vector3d est(std::stod(r[t.column("est_x")]), std::stod(r[t.column("est_y")]),
                              std::stod(r[t.column("est_z")]));
    EXPECT_NEAR((gt - est).norm(), err, 2e-5);  // the plotted positions give the plotted error
    if (r[t.column("method")] == "moved") {
      EXPECT_LT(err, 1e-5);  // a rigid motion of the truth is undone by the alignment
    } else {
      sq += err * err, ++n;
    }
  }
  const AteResult ate = compute_ate(truth, read_tum_trajectory(dir + "/trajectories/noisy__tiny__t1_r0.txt"));
  EXPECT_GT(ate.error.rmse, 0.005);
  EXPECT_NEAR(std::sqrt(sq / n), ate.error.rmse, 1e-6);
  EXPECT_NEAR(std::stod(t.rows.back()[t.column("t_s")]), truth.back().stamp - truth.front().stamp, 1e-4);
  // The ATE the plots rank and label the runs by is the harness's, not recomputed from the rounded rows.
  const CsvTable ates = read_csv(dir + "/plots/trajectory_ate.csv");
  ASSERT_EQ(ates.rows.size(), 2u);
  for (const auto& r : ates.rows)
    if (r[ates.column("method")] == "noisy") EXPECT_EQ(std::stod(r[ates.column("ate_rmse_m")]), ate.error.rmse);
}

// The per-pair plots rank methods by the middle pair's error of the serial first repeat, a failed pair
// counting as infinite: written by the harness beside the plots, so the script only sorts and draws.
TEST(Plots, PairErrorMediansRankBySerialFirstRepeatsWithFailuresLast) {
  const std::string dir = test::scratch_dir("pair_medians");
  std::ofstream(dir + "/pairs.csv")
      << "method,dataset,threads,repeat,has_gt,method_ok,trans_err_cm\n"
         "a,d,1,0,1,1,3.0\na,d,1,0,1,1,1.0\na,d,1,0,1,0,0.5\na,d,1,0,1,1,2.0\n"  // failed 0.5 counts as inf
         "a,d,2,0,1,1,9.0\na,d,1,1,1,1,9.0\na,d,1,0,0,1,9.0\n"                   // other threads, repeat, no truth
         "b,d,1,0,1,1,4.5\n";
  write_pair_error_medians(dir);
  const CsvTable t = read_csv(dir + "/plots/pair_error_medians.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][t.column("method")], "a");
  EXPECT_EQ(t.rows[0][t.column("pairs")], "4");
  EXPECT_EQ(t.rows[0][t.column("median_trans_err_cm")], "3.0");  // sorted 1, 2, 3, inf: the upper middle one
  EXPECT_EQ(t.rows[1][t.column("median_trans_err_cm")], "4.5");
}

TEST(Plots, AFailingPlotterIsReportedAndLosesNothing) {
  Trajectory truth;
  const std::string dir = results_folder(truth);
  const std::string runs_before = test::read_text(dir + "/runs.csv");
  setenv("RGBD_BENCH_PLOT_SCRIPT", (dir + "/no_such_script.py").c_str(), 1);
  const PlotOutcome o = draw_plots(dir, results_datasets(dir, ""));
  unsetenv("RGBD_BENCH_PLOT_SCRIPT");
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.message.find("no_such_script.py"), std::string::npos) << o.message;
  EXPECT_NE(test::read_text(dir + "/plots/failed.txt").find("plotting script not found"), std::string::npos);
  EXPECT_NE(plots_report_section(dir).find("Plotting failed, the tables above are unaffected"), std::string::npos);
  EXPECT_EQ(test::read_text(dir + "/runs.csv"), runs_before);
  EXPECT_TRUE(fs::exists(dir + "/plots/trajectory_errors.csv"));
}

TEST(Plots, TheScriptDrawsTheTrajectoryAndErrorFigures) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") != 0) {
    if (test::running_in_ci()) FAIL() << "python3-matplotlib is missing (scripts/setup.sh installs it)";
    GTEST_SKIP() << "python3-matplotlib not installed: plots not tested";
  }
  Trajectory truth;
  const std::string dir = results_folder(truth);
  const PlotOutcome o = draw_plots(dir, results_datasets(dir, ""));
  ASSERT_TRUE(o.ok) << o.message;
  for (const char* f : {"trajectory_tiny", "ate_time_tiny"}) {
    EXPECT_TRUE(fs::exists(dir + "/plots/" + f + ".png")) << f;
    EXPECT_TRUE(fs::exists(dir + "/plots/" + f + ".svg")) << f;
  }
  EXPECT_FALSE(fs::exists(dir + "/plots/failed.txt"));
  EXPECT_NE(plots_report_section(dir).find("![trajectory_tiny](plots/trajectory_tiny.png)"), std::string::npos);
}

}  // namespace
}  // namespace rgbd
