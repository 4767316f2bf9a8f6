// Resumable experiments and the per-cell timeout: finished cells are restored by a re-run of
// the same config and build, a different config in the same folder is refused, --force runs everything
// again, and a cell past its time limit is marked failed with the reason while the others run.
// The kill-midway case runs the real binary: tests/resume_after_kill.sh.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "algorithms/methods.hpp"
#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/registry/registry.hpp"
#include "harness/report/report.hpp"
#include "harness/runner/run_experiment.hpp"
#include "harness/runner/runner.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

const char* kConfig = R"(
name: resume_test
seed: 3
threads: [1, 2]
repeats: 2
datasets:
  - name: tiny
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 5, seed: 2}
methods:
  - method: sift_projection
    label: sp_rigid
    params: {estimator: rigid}
)";

size_t run(const std::string& yaml, const std::string& out, bool force = false) {
  const Experiment ex = parse_experiment(yaml, "resume_test.yaml", resolve_data_root(), out + "/data");
  Registry reg;
  register_builtin_methods(reg);
  ExperimentFlags flags;
  flags.progress = false;
  flags.report = write_run_report;  // report.md, as the command line writes it after the tables
  flags.force = force;
  return run_experiment(ex, reg, out, flags);
}

}  // namespace

TEST(Resume, ARerunRestoresFinishedCellsAndReproducesTheTables) {
  const std::string out = test::scratch_dir("resume");
  ASSERT_EQ(run(kConfig, out), 0u);
  const std::string runs = test::read_text(out + "/runs.csv"), pairs = test::read_text(out + "/pairs.csv");
  ASSERT_TRUE(std::filesystem::exists(out + "/cells/sp_rigid__tiny__t2_r1.json"));

  // Interrupted after three of the four cells: the fourth cell's record is gone.
  std::filesystem::remove(out + "/cells/sp_rigid__tiny__t2_r1.json");
  testing::internal::CaptureStderr();
  ASSERT_EQ(run(kConfig, out), 0u);
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("sp_rigid @ tiny t1 r0: finished by an earlier run, restored"), std::string::npos) << log;
  EXPECT_EQ(log.find("sp_rigid @ tiny t2 r0: ATE"), std::string::npos) << log;  // not run again
  EXPECT_NE(log.find("sp_rigid @ tiny t2: ATE"), std::string::npos) << log;     // the missing cell ran

  // Restored cells keep their rows exactly; the re-run cell reproduces its accuracy.
  const CsvTable a = read_csv(out + "/runs.csv");
  std::ofstream(out + "/first_runs.csv") << runs;
  const CsvTable b = read_csv(out + "/first_runs.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t r = 0; r < a.rows.size(); ++r)
    for (const char* col :
         {"method", "threads", "repeat", "status", "ate_rmse_m", "rpe_f_trans_mean_m", "success_rate"})
      EXPECT_EQ(a.rows[r][a.column(col)], b.rows[r][b.column(col)]) << "row " << r << " " << col;
  for (size_t r = 0; r + 1 < a.rows.size(); ++r) EXPECT_EQ(a.rows[r], b.rows[r]) << "restored row " << r;
  // pairs.csv: the same rows, every field but the stage times (ms.*) equal. Its size alone was compared
  // once, and a re-run pair time one digit shorter failed it under load.
  const CsvTable pa = read_csv(out + "/pairs.csv");
  std::ofstream(out + "/first_pairs.csv") << pairs;
  const CsvTable pb = read_csv(out + "/first_pairs.csv");
  ASSERT_EQ(pa.header, pb.header);
  ASSERT_EQ(pa.rows.size(), pb.rows.size());
  for (size_t r = 0; r < pa.rows.size(); ++r)
    for (size_t c = 0; c < pa.header.size(); ++c)
      if (pa.header[c].rfind("ms.", 0) != 0)
        EXPECT_EQ(pa.rows[r][c], pb.rows[r][c]) << "pair row " << r << " " << pa.header[c];
}

TEST(Resume, ADifferentConfigIsRefusedAndForceRunsEverything) {
  const std::string out = test::scratch_dir("resume_force");
  ASSERT_EQ(run(kConfig, out), 0u);
  std::string changed = kConfig;
  changed.replace(changed.find("seed: 3"), 7, "seed: 4");
  try {
    run(changed, out);
    FAIL() << "a different config resumed";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("different experiment config; rerun with --force"), std::string::npos)
        << e.what();
  }
  testing::internal::CaptureStderr();
  ASSERT_EQ(run(changed, out, /*force=*/true), 0u);
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(log.find("restored"), std::string::npos) << log;
  EXPECT_EQ(read_csv(out + "/runs.csv").rows.size(), 4u);
}

TEST(CellTimeout, ACellPastItsLimitFailsWithTheReasonAndTheOthersRun) {
  const std::string out = test::scratch_dir("timeout");
  std::string yaml = kConfig;
  yaml.replace(yaml.find("seed: 3"), 7, "seed: 3\ncell_timeout_s: 0.000001");
  const size_t failed = run(yaml, out);
  EXPECT_EQ(failed, 4u);  // every cell, each reported, none stopping the experiment
  const CsvTable runs = read_csv(out + "/runs.csv");
  ASSERT_EQ(runs.rows.size(), 4u);
  for (const auto& row : runs.rows) {
    EXPECT_EQ(row[runs.column("status")], "failed");
    const std::string note = row[runs.column("note")];
    EXPECT_NE(note.find("exceeded the per-cell timeout of 1e-06 s after "), std::string::npos) << note;
    EXPECT_NE(note.find(" of 5 frames"), std::string::npos) << note;
  }
  EXPECT_NE(test::read_text(out + "/report.md").find("per-cell timeout"), std::string::npos);
  yaml.replace(yaml.find("cell_timeout_s: 0.000001"), 24, "cell_timeout_s: -1");
  EXPECT_THROW(run(yaml, test::scratch_dir("timeout_bad")), ConfigError);
}
