// The path docs/adding-a-method.md describes, walked end to end: a method defined only in this test
// binary is registered with one line, selected by name from an experiment config, run through the
// runner on synthetic frames, and appears in runs.csv, pairs.csv and report.md with its metrics.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "algorithms/methods.hpp"
#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/registry/registry.hpp"
#include "harness/report/report.hpp"
#include "harness/runner/run_experiment.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

/// A user's method: the constant-position model (every pair answers identity), failing pairs whose
/// frames have too little valid depth. Real enough to have a parameter, stage times and metrics.
class IdentityMotion final : public RegistrationMethod {
 public:
  static constexpr const char* kKey = "test_identity_motion";
  static constexpr const char* kSummary = "answers identity for every pair (constant position)";
  static constexpr const char* kPaper = "none (test of the add-a-method path)";
  struct Setting {
    double min_valid_depth = 0.5;
  };
  static const ParamTable<Setting>& parameters() {  // one line per parameter
    static const auto t =
        ParamTable<Setting>(kKey).add("min_valid_depth", RGBD_FIELD(min_valid_depth),
                                      "fraction of valid depth pixels required", tuned::kDesign, Range::in(0, 1));
    return t;
  }
  IdentityMotion() : IdentityMotion(Setting{}) {}
  explicit IdentityMotion(Setting s) : min_valid_(parameters().validated(s).min_valid_depth) {}

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics&, StageTimes& times) const override {
    ScopedStage stage(times, "count_depth");
    auto out = std::make_unique<Frame>();
    out->valid = cv::countNonZero(frame.depth) / double(frame.depth.total());
    return out;
  }
  PairResult register_pair(const PreparedFrame& t, const PreparedFrame& s, const PairContext&) const override {
    PairResult r;
    ScopedStage stage(r.times, "decide");
    r.ok = static_cast<const Frame&>(t).valid >= min_valid_ && static_cast<const Frame&>(s).valid >= min_valid_;
    if (!r.ok) r.failure = "too little valid depth";
    return r;
  }

 private:
  struct Frame : PreparedFrame {
    double valid = 0;
  };
  double min_valid_;
};

}  // namespace

TEST(AddingAMethod, ATestOnlyMethodRunsThroughConfigRunnerResultsAndReport) {
  Registry registry;
  register_builtin_methods(registry);
  registry.add<IdentityMotion>();  // the one registry line

  const std::string out = test::scratch_dir("results");
  const Experiment ex = parse_experiment(R"(
name: add_a_method
threads: [2]
datasets:
  - name: tiny_room
    synthetic: {scene: room-4x5, frames: 5, seed: 8}
methods:
  - method: test_identity_motion
    params: {min_valid_depth: 0.2}
  - method: template_centroid_icp
    params: {pixel_stride: 8}
)",
                                         "add_a_method.yaml", resolve_data_root(), out + "/data");
  ExperimentFlags flags;
  flags.progress = false;
  flags.report = write_run_report;  // report.md, as the command line writes it after the tables
  EXPECT_EQ(run_experiment(ex, registry, out, flags), 0u);

  const CsvTable runs = read_csv(out + "/runs.csv");
  ASSERT_EQ(runs.rows.size(), 2u);
  const auto& row = runs.rows[0];
  EXPECT_EQ(row[runs.column("method")], "test_identity_motion");
  EXPECT_EQ(row[runs.column("pairs_method_ok")], "4");
  EXPECT_GT(std::stod(row[runs.column("ate_rmse_m")]), 0.0);  // identity is not the true motion
  EXPECT_FALSE(row[runs.column("rpe_f_trans_mean_m")].empty());
  EXPECT_FALSE(row[runs.column("ms_per_frame.count_depth")].empty());
  EXPECT_FALSE(row[runs.column("ms_per_pair.decide")].empty());
  EXPECT_EQ(runs.rows[1][runs.column("method")], "template_centroid_icp");
  EXPECT_EQ(runs.rows[1][runs.column("status")], "ok");
  EXPECT_FALSE(runs.rows[1][runs.column("ate_rmse_m")].empty());

  const CsvTable pairs = read_csv(out + "/pairs.csv");
  EXPECT_EQ(pairs.rows.size(), 8u);  // 4 pairs per method
  std::ifstream report(out + "/report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  // Seed 8 is of the tune split (experiments/splits.yaml): runs.csv says so and the report marks the numbers.
  EXPECT_EQ(row[runs.column("split")], "tune");
  EXPECT_NE(text.find("| test_identity_motion | tiny_room † | 2 |"), std::string::npos) << text;
  EXPECT_NE(text.find("| template_centroid_icp | tiny_room † | 2 |"), std::string::npos) << text;
  EXPECT_NE(text.find("† measured on the tune split"), std::string::npos) << text;
}

TEST(AddingAMethod, ConfigParameterErrorsNameMethodParameterAndAcceptedOnes) {
  Registry registry;
  registry.add<IdentityMotion>();
  const std::string out = test::scratch_dir("results");
  auto run = [&](const std::string& params) -> std::string {
    const Experiment ex = parse_experiment(
        "datasets: [{path: /nonexistent}]\nmethods:\n  - method: test_identity_motion\n"
        "    params: " +
            params + "\n",
        "bad.yaml", "", out);
    try {
      run_experiment(ex, registry, out, ExperimentFlags{});
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(run("{min_depth: 0.3}"),
            "method 'test_identity_motion': unknown parameter 'min_depth'; accepted: min_valid_depth");
  EXPECT_EQ(run("{min_valid_depth: lots}"),
            "method 'test_identity_motion': parameter 'min_valid_depth' = 'lots' is not a valid double");
  // Nothing ran: configuration errors stop an experiment before its first cell.
  EXPECT_FALSE(std::filesystem::exists(out + "/runs.csv"));
}
