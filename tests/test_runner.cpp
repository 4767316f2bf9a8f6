// The runner: chaining convention (an oracle method gives ATE = 0), failures recorded per pair,
// identical results for any thread count, and a full experiment writing its results folder.
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "algorithms/methods.hpp"
#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/registry/registry.hpp"
#include "harness/report/report.hpp"
#include "harness/runner/results.hpp"
#include "harness/runner/run_experiment.hpp"
#include "harness/runner/runner.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

/// Returns the ground-truth relative pose: isolates the runner's chaining and metrics from any method.
/// Frames carry no truth (tests/test_fair_inputs.cpp), so the test hands the oracle the sequence's poses
/// by stamp itself: only a test can cheat this way, in the open.
struct OracleMethod : RegistrationMethod {
  explicit OracleMethod(const Sequence& seq) {
    for (const auto& f : seq.frames)
      if (f.gt_pose) truth.emplace(f.stamp, *f.gt_pose);
  }
  struct Frame : PreparedFrame {
    Pose gt;
  };
  std::map<double, Pose> truth;
  size_t fail_source = size_t(-1);  ///< this pair throws, to test failure handling
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& f, const Intrinsics&, StageTimes& times) const override {
    ScopedStage s(times, "oracle");
    const auto it = truth.find(f.stamp);
    if (it == truth.end()) throw InputError("oracle needs ground truth");
    auto out = std::make_unique<Frame>();
    out->gt = it->second;
    return out;
  }
  PairResult register_pair(const PreparedFrame& t, const PreparedFrame& s, const PairContext& ctx) const override {
    if (ctx.source_index == fail_source) throw InputError("deliberate failure");
    PairResult r;
    r.T_target_source = static_cast<const Frame&>(t).gt.inverse() * static_cast<const Frame&>(s).gt;
    r.ok = true;
    return r;
  }
};

/// Each test its own copy: CTest runs tests in parallel processes.
std::string synthetic(size_t frames, const std::string& name) {
  synth::SequenceConfig c;
  c.scene = "room-4x5";
  c.frames = frames;
  c.seed = 5;
  return test::synthetic_sequence(c, "runner_" + name);
}

}  // namespace

TEST(Runner, OracleMethodGivesZeroErrorThroughChaining) {
  const Sequence seq = open_dataset(synthetic(20, "oracle"));
  OracleMethod oracle(seq);
  RunOptions opt;
  opt.threads = 2;
  const CellResult r = run_cell(oracle, seq, opt);
  ASSERT_TRUE(r.ate) << r.metrics_note;
  EXPECT_EQ(r.trajectory.size(), 20u);
  EXPECT_LT(r.ate->error.rmse, 1e-6);  // file precision: 9 decimals
  ASSERT_TRUE(r.rpe_frame);
  EXPECT_LT(r.rpe_frame->trans.max, 1e-6);
  EXPECT_EQ(r.rpe_frame->pairs.size(), 18u);
  for (const auto& p : r.pairs) EXPECT_TRUE(p.gt_success);
}

TEST(Runner, AFailingPairIsRecordedAndTheRestRun) {
  const Sequence seq = open_dataset(synthetic(20, "failing"));
  OracleMethod oracle(seq);
  oracle.fail_source = 7;
  const CellResult r = run_cell(oracle, seq, RunOptions{});
  ASSERT_EQ(r.pairs.size(), 19u);
  size_t failed = 0;
  for (const auto& p : r.pairs)
    if (!p.result.ok) {
      ++failed;
      EXPECT_EQ(p.source, 7u);
      EXPECT_EQ(p.result.failure, "deliberate failure");
      EXPECT_FALSE(p.gt_success);
    }
  EXPECT_EQ(failed, 1u);
  EXPECT_EQ(r.trajectory.size(), 20u);
  EXPECT_GT(r.ate->error.rmse, 0.0);  // the missing motion shows up as error

  // In the tables a failed pair is no estimate of the identity: its row has no error and the run's median
  // pair error is that of the 18 pairs the method estimated (0 for the oracle), while the failure counts.
  const std::string dir = test::scratch_dir("failing");
  ResultsFolder folder(dir);
  folder.add_cell(CellKey{"oracle", "oracle", "synthetic", 1, 0, "", {}}, r, seq.frames.size());
  const CsvTable pairs = read_csv(dir + "/pairs.csv");
  const int source = pairs.column("source"), trans = pairs.column("trans_err_cm"), ok = pairs.column("method_ok");
  for (const auto& row : pairs.rows)
    if (row[size_t(source)] == "7") {
      EXPECT_EQ(row[size_t(ok)], "0");
      EXPECT_EQ(row[size_t(trans)], "");
    } else {
      EXPECT_EQ(parse_number(row[size_t(trans)]), 0.0);
    }
  const CsvTable runs = read_csv(dir + "/runs.csv");
  EXPECT_EQ(runs.rows.at(0)[size_t(runs.column("pair_trans_err_median_cm"))], "0.0000");
  EXPECT_EQ(runs.rows.at(0)[size_t(runs.column("pairs_method_ok"))], "18");
}

TEST(Runner, SameResultsForOneAndTwoThreads) {
  Registry reg;
  register_builtin_methods(reg);
  const Sequence seq = open_dataset(synthetic(8, "threads"));
  const auto method = reg.create("sift_projection", {{"estimator", "rigid"}});
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const CellResult a = run_cell(*method, seq, one), b = run_cell(*method, seq, two);
  EXPECT_EQ(format_tum_trajectory(a.trajectory), format_tum_trajectory(b.trajectory));
  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  for (size_t k = 0; k < a.pairs.size(); ++k) EXPECT_EQ(a.pairs[k].result.matches, b.pairs[k].result.matches);
}

// A sweep's parameter and value are columns of every table, so no script parses them out of labels;
// rows of an entry that is not swept leave them empty.
TEST(Runner, ASweepPutsItsParameterAndValueInColumns) {
  const std::string out = test::scratch_dir("sweep");
  const Experiment ex = parse_experiment(R"(
name: sweep_test
seed: 3
threads: [2]
datasets:
  - name: tiny
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 4, seed: 2}
methods:
  - {method: sift_projection, label: sp, params: {estimator: rigid}}
  - {method: sift_projection, label: sp, params: {estimator: rigid}, sweep: {parameter: delta, values: [40, 80]}}
)",
                                         "sweep_test.yaml", resolve_data_root(), out + "/data");
  Registry reg;
  register_builtin_methods(reg);
  ExperimentFlags flags;
  flags.progress = false;
  flags.report = write_run_report;  // report.md, as the command line writes it after the tables
  EXPECT_EQ(run_experiment(ex, reg, out, flags), 0u);
  for (const char* file : {"runs.csv", "pairs.csv", "frames.csv"}) {
    test::expect_sweep_columns(read_csv(out + "/" + file), file, "sp", "delta", {"40", "80"});
  }
}

TEST(Runner, ExperimentWritesTheWholeResultsFolder) {
  const std::string out = test::scratch_dir("results");
  const Experiment ex = parse_experiment(R"(
name: runner_test
seed: 3
threads: [1, 2]
datasets:
  - name: tiny
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 6, seed: 2}
  - name: missing
    path: /nonexistent/dataset
methods:
  - method: sift_projection
    label: sp_rigid
    params: {estimator: rigid}
)",
                                         "runner_test.yaml", resolve_data_root(), out + "/data");
  Registry reg;
  register_builtin_methods(reg);
  ExperimentFlags flags;
  flags.progress = false;
  flags.report = write_run_report;  // report.md, as the command line writes it after the tables
  const size_t failed = run_experiment(ex, reg, out, flags);
  EXPECT_EQ(failed, 2u);  // the missing dataset, at 1 and 2 threads
  for (const char* f : {"runs.csv", "pairs.csv", "frames.csv", "meta.json", "config.yaml", "report.md",
                        "trajectories/sp_rigid__tiny__t1_r0.txt", "trajectories/sp_rigid__tiny__t2_r0.txt"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / f)) << f;
  const CsvTable runs = read_csv(out + "/runs.csv");
  ASSERT_EQ(runs.rows.size(), 4u);
  const int status = runs.column("status"), note = runs.column("note"), ate = runs.column("ate_rmse_m");
  EXPECT_EQ(runs.rows[0][status], "ok");
  EXPECT_FALSE(runs.rows[0][ate].empty());
  EXPECT_EQ(runs.rows[2][status], "failed");
  EXPECT_NE(runs.rows[2][note].find("/nonexistent/dataset: not found"), std::string::npos);
  std::ifstream report(out + "/report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| sp_rigid | tiny † | 1 |"), std::string::npos) << text;  // seed 2: the tune split
  EXPECT_NE(text.find("Parallel speedup"), std::string::npos);
  EXPECT_NE(
      text.find("run sp_rigid on missing (t1 r0) failed: dataset: dataset folder /nonexistent/dataset: not found"),
      std::string::npos)
      << text;
  // No temporary files are left behind by the atomic writes.
  for (const auto& e : std::filesystem::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  std::ifstream meta(out + "/meta.json");
  const std::string m((std::istreambuf_iterator<char>(meta)), std::istreambuf_iterator<char>());
  for (const char* key : {"\"revision\"", "\"compiler\"", "\"opencv\"", "\"model\"", "\"threads\"", "\"seed\"",
                          "\"config\"", "\"mmap_threshold\"", "\"omp_wait_policy\"", "\"simd\"", "\"embree_device\"",
                          "\"numeric_environment\"", "\"opencv_cpu_features\"", "\"blas\"", "\"glibc\""})
    EXPECT_NE(m.find(key), std::string::npos) << key;
}
