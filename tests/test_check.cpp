// The CI regression gate can fail: a deliberately corrupted method is caught, as are thread-dependent
// accuracy, a missing run, a run without expectations, a speedup below the minimum and a method that became
// slower against the time reference.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "algorithms/methods.hpp"
#include "harness/registry/registry.hpp"
#include "harness/report/check.hpp"
#include "harness/report/leaderboard.hpp"
#include "harness/results/results_summary.hpp"
#include "harness/runner/run_experiment.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

/// sift_projection (rigid), optionally with every estimated translation pushed 2 cm off.
class MaybeCorrupted final : public RegistrationMethod {
 public:
  static constexpr const char* kKey = "gated";
  static constexpr const char* kSummary = "sift_projection, optionally corrupted";
  static constexpr const char* kPaper = "test";
  struct Setting {
    bool corrupt = false;
    double slow = 0;  ///< a busy-wait worth this share of each frame's time so far (load and prepare)
  };
  static const ParamTable<Setting>& parameters() {
    static const auto t = ParamTable<Setting>(kKey)
                              .add("corrupt", RGBD_FIELD(corrupt), "add 2 cm", tuned::kDesign)
                              .add("slow", RGBD_FIELD(slow), "planted busy-wait per frame", tuned::kDesign);
    return t;
  }
  MaybeCorrupted() : MaybeCorrupted(Setting{}) {}
  explicit MaybeCorrupted(Setting s) : corrupt_(s.corrupt), slow_(s.slow) {
    Registry r;
    register_builtin_methods(r);
    inner_ = r.create("sift_projection", {{"estimator", "rigid"}});
  }
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& f, const Intrinsics& K, StageTimes& t) const override {
    auto p = inner_->prepare(f, K, t);
    if (slow_ > 0) {  // spins (no sleep: the thread stays busy, as slower code would keep it)
      const double wait_ms = slow_ * t.total();
      Stopwatch w;
      while (w.elapsed_ms() < wait_ms) {
      }
      t.add("planted_wait", w.elapsed_ms());
    }
    return p;
  }
  PairResult register_pair(const PreparedFrame& a, const PreparedFrame& b, const PairContext& c) const override {
    PairResult r = inner_->register_pair(a, b, c);
    if (corrupt_) r.T_target_source.translation() += Eigen::Vector3d(0.02, 0, 0);
    return r;
  }

 private:
  bool corrupt_;
  double slow_;
  std::unique_ptr<RegistrationMethod> inner_;
};

std::string run_tiny(const std::string& out, bool corrupt) {
  Registry reg;
  reg.add<MaybeCorrupted>();
  const Experiment ex = parse_experiment(std::string(R"(
name: gate_test
threads: [1, 2]
datasets:
  - name: tiny
    synthetic: {scene: room-4x5, frames: 8, seed: 31}
methods:
  - method: gated
    params: {corrupt: )") + (corrupt ? "true" : "false") +
                                             "}\n",
                                         "gate_test.yaml", "", out + "/data");
  ExperimentFlags flags;
  flags.progress = false;
  run_experiment(ex, reg, out, flags);
  return out;
}

/// The gated method as it is and slowed (label gated_slow) beside the time reference, 3 repeats on one thread, in one
/// run: each repeat runs the three cells back to back, so the two sides of the comparison share the machine's load.
/// Returns the folder with runs.csv's rows split into `out`/good (as it is) and `out`/slow (the slowed cell under
/// the label gated), what two runs before and after a slowdown would record.
void run_timed(const std::string& out) {
  Registry reg;
  register_builtin_methods(reg);
  reg.add<MaybeCorrupted>();
  const Experiment ex = parse_experiment(R"(
name: gate_time_test
repeats: 3
datasets:
  - name: tiny
    synthetic: {scene: room-4x5, frames: 8, seed: 31}
methods:
  - method: template_centroid_icp
  - method: gated
  - {method: gated, label: gated_slow, params: {slow: 0.3}}
)",
                                         "gate_time_test.yaml", "", out + "/data");
  ExperimentFlags flags;
  flags.progress = false;
  run_experiment(ex, reg, out + "/both", flags);
  const CsvTable runs = read_csv(out + "/both/runs.csv");
  const int method = runs.column("method");
  for (const std::string side : {"good", "slow"}) {
    CsvTable kept{runs.header, {}};
    for (auto row : runs.rows) {
      if (row[method] == (side == "good" ? "gated_slow" : "gated")) continue;
      if (row[method] == "gated_slow") row[method] = "gated";
      kept.rows.push_back(row);
    }
    std::filesystem::create_directories(out + "/" + side);
    std::ofstream(out + "/" + side + "/runs.csv") << to_csv(kept);
  }
}

/// Records expectations from `results` with the speedup requirement set to `min_speedup`.
std::string record(const std::string& results, const std::string& path, double min_speedup) {
  update_expectations(results, path);
  YAML::Node y = YAML::LoadFile(path);
  for (auto cell : y["cells"]) cell["min_speedup"] = min_speedup;
  std::ofstream(path) << y;
  return path;
}

}  // namespace

TEST(CiGate, PassesOnItselfAndCatchesACorruptedTransform) {
  const std::string dir = test::scratch_dir("gate");
  const std::string good = run_tiny(dir + "/good", false);
  // Under a parallel test run the speedup is not measurable; it is checked by scripts/test.sh alone.
  const std::string exp = record(good, dir + "/expect.yaml", 0.0);
  const CheckOutcome self = check_results(good, exp);
  EXPECT_EQ(self.failures, 0u) << self.table;
  EXPECT_NE(self.table.find("| gated | tiny | ate_rmse_m |"), std::string::npos) << self.table;

  const std::string bad = run_tiny(dir + "/bad", true);
  const CheckOutcome caught = check_results(bad, exp);
  EXPECT_GT(caught.failures, 0u);
  std::cout << caught.table;
  EXPECT_NE(caught.table.find("| gated | tiny | ate_rmse_m |"), std::string::npos);
  EXPECT_NE(caught.table.find("FAIL: regressed"), std::string::npos) << caught.table;
}

TEST(CiGate, ThreadDependenceMissingRunsUnrecordedRunsAndSlowParallelRunsFail) {
  const std::string dir = test::scratch_dir("fake");
  // A hand-made runs.csv: 'a' differs between 1 and 2 threads and has speedup 1.2; 'c' has no expectation.
  std::ofstream(dir + "/runs.csv") << "method,dataset,threads,repeat,status,ate_rmse_m,success_rate,total_s\n"
                                      "a,d,1,0,ok,0.010000,1.0,12.0\n"
                                      "a,d,2,0,ok,0.010100,1.0,10.0\n"
                                      "c,d,1,0,ok,0.5,0.5,1.0\n";
  std::ofstream(dir + "/expect.yaml")
      << "tolerance: {relative: 0.5, absolute: {ate_rmse_m: 0.1}}\n"
         "cells:\n"
         "  - {method: a, dataset: d, ate_rmse_m: 0.01, success_rate: 1.0, min_speedup: 1.6}\n"
         "  - {method: b, dataset: d, ate_rmse_m: 0.01}\n";
  const CheckOutcome o = check_results(dir, dir + "/expect.yaml");
  EXPECT_NE(o.table.find("| a | d | ate_rmse_m @ 2 threads |"), std::string::npos) << o.table;
  EXPECT_NE(o.table.find("FAIL: differs from the serial run"), std::string::npos);
  EXPECT_NE(o.table.find("| b | d | run |"), std::string::npos);
  EXPECT_NE(o.table.find("FAIL: no successful serial run"), std::string::npos);
  EXPECT_NE(o.table.find("| c | d | run |"), std::string::npos);
  EXPECT_NE(o.table.find("FAIL: no expectation recorded"), std::string::npos);
  if (std::thread::hardware_concurrency() >= 2)
    EXPECT_NE(o.table.find("| 1.200000 |"), std::string::npos) << o.table;  // 12 / 10
  EXPECT_EQ(o.failures, 3u + (std::thread::hardware_concurrency() >= 2 ? 1u : 0u)) << o.table;
}

TEST(CiGate, TheSpeedupIsTheMedianOfEachRepeatsOwnRatioSoOneBurstOfLoadDoesNotDecideIt) {
  const std::string dir = test::scratch_dir("paired");
  // CI's times for one cell: a burst of load hit repeat 1's 2-thread run and repeat 2's serial run. By the
  // medians 9.49 / 6.69 = 1.42x (below 1.6); the repeats' own ratios are 1.91, 1.34 and 1.99 (median 1.91).
  std::ofstream(dir + "/runs.csv")
      << "method,dataset,threads,repeat,status,ate_rmse_m,pairs_gt_ok,pairs_with_gt,frames_per_s,total_s\n"
         "a,d,1,0,ok,0.01,9,9,1.2,8.30118\n"
         "a,d,2,0,ok,0.01,9,9,2.3,4.35146\n"
         "a,d,1,1,ok,0.01,9,9,1.1,9.48869\n"
         "a,d,2,1,ok,0.01,9,9,1.4,7.07864\n"
         "a,d,1,2,ok,0.01,9,9,0.8,13.311\n"
         "a,d,2,2,ok,0.01,9,9,1.5,6.6949\n"
         "b,d,1,0,ok,0.01,9,9,1.0,10.0\n"
         "b,d,2,0,ok,0.01,9,9,1.1,9.0\n"
         "b,d,1,1,ok,0.01,9,9,1.0,10.0\n"
         "b,d,2,1,ok,0.01,9,9,2.5,4.0\n"
         "b,d,1,2,ok,0.01,9,9,1.0,10.0\n"
         "b,d,2,2,ok,0.01,9,9,1.1,9.5\n";
  std::ofstream(dir + "/expect.yaml") << "cells:\n"
                                         "  - {method: a, dataset: d, ate_rmse_m: 0.01, min_speedup: 1.6}\n"
                                         "  - {method: b, dataset: d, ate_rmse_m: 0.01, min_speedup: 1.6}\n";
  const CheckOutcome o = check_results(dir, dir + "/expect.yaml");
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one core: the speedup check is skipped";
  EXPECT_NE(o.table.find("| a | d | speedup (2 threads) | 1.600000 | 1.907677 |"), std::string::npos) << o.table;
  // A lost parallel loop still fails: one lucky 2-thread run (2.5x) does not carry two at about 1.1x.
  EXPECT_NE(o.table.find("| b | d | speedup (2 threads) | 1.600000 | 1.111111 |"), std::string::npos) << o.table;
  EXPECT_EQ(o.failures, 1u) << o.table;
  // One speedup, one number: the leaderboard and summary.json give each cell the gate's speedup (all three
  // call paired_speedup; this pins that none of them derives its own).
  const CsvTable runs = read_csv(dir + "/runs.csv");
  const std::vector<LeaderboardRow> board = leaderboard(runs);
  const nlohmann::json summary = results_summary(runs);
  ASSERT_EQ(board.size(), 2u);
  ASSERT_EQ(summary["speedups"].size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const double from_summary = summary["speedups"][i]["speedup"].get<double>();
    const std::string& method = summary["speedups"][i]["method"].get_ref<const std::string&>();
    const auto row =
        std::find_if(board.begin(), board.end(), [&](const LeaderboardRow& r) { return r.method == method; });
    ASSERT_NE(row, board.end()) << method;
    EXPECT_EQ(row->speedup, from_summary) << method;
    EXPECT_NE(
        o.table.find("| " + method + " | d | speedup (2 threads) | 1.600000 | " + format_fixed(from_summary, 6) + " |"),
        std::string::npos)
        << method << "\n"
        << o.table;
  }
}

// The gate's time check, at the tolerance results/baseline/ci.yaml states: a busy-wait worth 30% of the method's
// per-frame time fails it, measured against the time reference in the same run.
TEST(CiGate, APlantedSlowdownOfThirtyPercentPerFrameFails) {
  const YAML::Node ci = YAML::LoadFile(std::string(RGBD_BENCH_SOURCE_DIR) + "/results/baseline/ci.yaml");
  ASSERT_TRUE(ci["time"]) << "results/baseline/ci.yaml names no time reference";
  const std::string dir = test::scratch_dir("time"), expect = dir + "/expect.yaml";
  run_timed(dir);
  const std::string good = dir + "/good", slow = dir + "/slow";
  {  // the CI gate's time section (its tolerance) with this test's reference, then the ratios recorded under it
    std::ofstream(expect) << "time:\n  reference: template_centroid_icp\n  tolerance: "
                          << ci["time"]["tolerance"].as<double>() << "\ncells: []\n";
  }
  update_expectations(good, expect);
  YAML::Node y = YAML::LoadFile(expect);
  EXPECT_EQ(y["time"]["tolerance"].as<double>(), ci["time"]["tolerance"].as<double>())
      << "re-recording lost the tolerance";
  for (auto cell : y["cells"]) cell["min_speedup"] = YAML::Node();  // one thread count: no speedup to check
  std::ofstream(expect) << y;
  const CheckOutcome self = check_results(good, expect);
  EXPECT_EQ(self.failures, 0u) << self.table;
  EXPECT_NE(self.table.find("| gated | tiny | frame_time_ratio |"), std::string::npos) << self.table;

  const CheckOutcome caught = check_results(slow, expect);
  std::cout << caught.table;
  const size_t frame_row = caught.table.find("| gated | tiny | frame_time_ratio |");
  ASSERT_NE(frame_row, std::string::npos) << caught.table;
  const std::string row = caught.table.substr(frame_row, caught.table.find('\n', frame_row) - frame_row);
  EXPECT_NE(row.find("FAIL: slower against template_centroid_icp"), std::string::npos) << caught.table;
}
