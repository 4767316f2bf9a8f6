// Fused maps (experiments with a `map:` section): the runner writes them through the analysis layer's
// hook (ExperimentFlags::write_map), and a program built without it refuses such an experiment by name.
#include <filesystem>

#include <gtest/gtest.h>

#include "algorithms/methods.hpp"
#include "harness/analysis/map_fusion.hpp"
#include "harness/io/csv.hpp"
#include "harness/runner/run_experiment.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

Experiment map_experiment(const std::string& out) {
  return parse_experiment(R"(
name: map_test
seed: 3
threads: [1]
map: {min_translation: 0.02, voxel: 0.05}
datasets:
  - name: tiny
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 6, seed: 2}
methods:
  - {method: sift_projection, label: sp_rigid, params: {estimator: rigid}}
)", "map_test.yaml", resolve_data_root(), out + "/data");
}

/// Runs the experiment into a fresh folder, with or without the analysis layer's hook; failed runs.
size_t run_map_experiment(const std::string& out, bool with_hook) {
  Registry reg;
  register_builtin_methods(reg);
  ExperimentFlags flags;
  flags.progress = false;
  if (with_hook) flags.write_map = write_fused_map;
  return run_experiment(map_experiment(out), reg, out, flags);
}

}  // namespace

TEST(MapFusion, TheRunnerWritesEachRunsMapThroughTheHook) {
  const std::string out = test::scratch_dir("maps");
  EXPECT_EQ(run_map_experiment(out, true), 0u);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / "maps/sp_rigid__tiny__t1_r0.ply"));
  const CsvTable runs = read_csv(out + "/runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_GT(std::stoi(runs.rows[0][runs.column("map_points")]), 1000);
}

TEST(MapFusion, WithoutTheHookTheRunFailsWithTheReason) {
  const std::string out = test::scratch_dir("no_hook");
  EXPECT_EQ(run_map_experiment(out, false), 1u);
  const CsvTable runs = read_csv(out + "/runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_NE(runs.rows[0][runs.column("note")].find("built without map fusion"), std::string::npos);
}
