// Cluster runs: the plan's order and ids are stable, one cell runs alone without tables, and
// merge builds from the cells present the tables a local run writes, naming what is missing. The real
// Slurm job array runs in tests/slurm_array.sh.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "algorithms/methods.hpp"
#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/registry/registry.hpp"
#include "harness/report/report.hpp"
#include "harness/runner/cluster.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

const char* kClusterConfig = R"(
name: cluster_test
seed: 3
threads: [1, 2]
repeats: 2
datasets:
  - name: tiny
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 5, seed: 2}
  - name: gone
    path: /nonexistent/sequence
methods:
  - method: sift_projection
    label: sp_rigid
    params: {estimator: rigid}
)";

Experiment experiment(const std::string& out) {
  return parse_experiment(kClusterConfig, "cluster_test.yaml", resolve_data_root(), out + "/data");
}

ExperimentFlags quiet() {
  ExperimentFlags f;
  f.progress = false;
  f.report = write_run_report;  // report.md, as the command line writes it after the tables
  return f;
}

}  // namespace

TEST(Cluster, ThePlanListsCellsInRunOrderWithStableIds) {
  const auto plan = plan_cells(experiment(test::scratch_dir("plan")), {1, 2});
  ASSERT_EQ(plan.size(), 8u);  // 2 datasets x 1 method x 2 repeats x 2 thread counts
  // Every cell's first repeat before any second one; the thread counts of one repeat side by side.
  const std::vector<std::string> first = {"sp_rigid__tiny__t1_r0", "sp_rigid__tiny__t2_r0", "sp_rigid__gone__t1_r0",
                                          "sp_rigid__gone__t2_r0", "sp_rigid__tiny__t1_r1"};
  for (size_t i = 0; i < plan.size(); ++i) EXPECT_EQ(plan[i].index, i);
  for (size_t i = 0; i < first.size(); ++i) EXPECT_EQ(plan[i].id(), first[i]);
  EXPECT_EQ(plan_cells(experiment(test::scratch_dir("plan")), {2}).size(), 4u);  // --threads 2
}

TEST(Cluster, CellsRunAloneAndMergeIntoTheTablesOfALocalRun) {
  Registry reg;
  register_builtin_methods(reg);
  const std::string local = test::scratch_dir("cluster_local"), cells = test::scratch_dir("cluster_cells");
  EXPECT_EQ(run_experiment(experiment(local), reg, local, quiet()), 4u);  // the 4 cells of "gone" fail
  const Experiment ex = experiment(cells);
  for (size_t k : {5u, 0u, 4u, 3u}) run_one_cell(ex, reg, cells, k, quiet());  // any order, one at a time
  EXPECT_FALSE(std::filesystem::exists(cells + "/runs.csv"));                  // tables are merge's job
  auto states = cell_states(ex, cells, quiet());
  EXPECT_EQ(states[0].state, CellState::Finished);
  EXPECT_EQ(states[1].state, CellState::Missing);
  EXPECT_EQ(states[3].state, CellState::Failed);  // its dataset does not exist
  EXPECT_THROW(run_one_cell(ex, reg, cells, 8, quiet()), ConfigError);
  // A record whose trajectory is gone is missing for plan and slurm, as for merge: it runs again.
  std::filesystem::remove(cells + "/trajectories/sp_rigid__tiny__t1_r1.txt");
  EXPECT_EQ(cell_states(ex, cells, quiet())[4].state, CellState::Missing);
  run_one_cell(ex, reg, cells, 4, quiet());
  EXPECT_EQ(cell_states(ex, cells, quiet())[4].state, CellState::Finished);

  MergeOutcome m = merge_cells(ex, cells, quiet());
  EXPECT_EQ(m.finished, 3u);
  EXPECT_EQ(m.failed, 1u);
  ASSERT_EQ(m.missing.size(), 4u);
  EXPECT_EQ(m.missing[0].id(), "sp_rigid__tiny__t2_r0");
  EXPECT_NE(test::read_text(cells + "/report.md").find("sp_rigid on tiny (t2 r0) missing: no record"),
            std::string::npos);

  for (size_t k : {1u, 2u, 6u, 7u}) run_one_cell(ex, reg, cells, k, quiet());
  m = merge_cells(ex, cells, quiet());
  EXPECT_EQ(m.finished, 4u);
  EXPECT_EQ(m.failed, 4u);
  EXPECT_TRUE(m.missing.empty());
  // Row for row the local run's table, except for what is measured (times, memory).
  const CsvTable a = read_csv(local + "/runs.csv"), b = read_csv(cells + "/runs.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (const std::string col :
       {"method", "dataset", "threads", "repeat", "status", "pairs_gt_ok", "ate_rmse_m", "note"})
    for (size_t r = 0; r < a.rows.size(); ++r)
      EXPECT_EQ(a.rows[r][a.column(col)], b.rows[r][b.column(col)]) << col << " " << r;
  const CsvTable pa = read_csv(local + "/pairs.csv"), pb = read_csv(cells + "/pairs.csv");
  ASSERT_EQ(pa.header, pb.header);
  ASSERT_EQ(pa.rows.size(), pb.rows.size());
  for (size_t c = 0; c < pa.header.size(); ++c)
    if (pa.header[c].rfind("ms.", 0) != 0)
      for (size_t r = 0; r < pa.rows.size(); ++r) EXPECT_EQ(pa.rows[r][c], pb.rows[r][c]) << pa.header[c] << " " << r;
}
