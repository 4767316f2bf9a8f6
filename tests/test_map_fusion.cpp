// Fused maps (experiments with a `map:` section): a cell step the analysis layer registers
// (register_analysis_steps) and the runner runs after each cell; a program built without it refuses such an
// experiment by name before any cell runs, and the step itself refuses a bad section.
#include <filesystem>

#include <gtest/gtest.h>

#include "algorithms/methods.hpp"
#include "analysis_support.hpp"
#include "apps/analysis/map_fusion.hpp"
#include "harness/io/csv.hpp"
#include "harness/runner/run_experiment.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

Experiment map_experiment(const std::string& out, const std::string& map = "{min_translation: 0.02, voxel: 0.05}") {
  return parse_experiment(R"(
name: map_test
seed: 3
threads: [1]
map: )" + map + R"(
datasets:
  - name: tiny
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 6, seed: 2}
methods:
  - {method: sift_projection, label: sp_rigid, params: {estimator: rigid}}
)",
                          "map_test.yaml", resolve_data_root(), out + "/data");
}

/// Runs the experiment into a fresh folder, with or without the analysis layer's steps; failed runs.
size_t run_map_experiment(const std::string& out, bool with_steps, const Experiment& ex) {
  return test::run_with_analysis_steps(ex, out, with_steps);
}

}  // namespace

// The runner writing each run's map through the step is checked where the maps are then meshed
// (MeshReview.AResultsFolderGetsReferencesScoresErrorPlysAndAnIndex, tests/test_mesh_review.cpp): one run
// of the same tiny experiment serves both.

TEST(MapFusion, WithoutTheStepTheExperimentIsRefusedBeforeAnyCellRuns) {
  const std::string out = test::scratch_dir("no_step");
  try {
    run_map_experiment(out, false, map_experiment(out));
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no 'map' step"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(out) / "runs.csv"));
}

// The message names the experiment file and the key inside it (map_test.yaml.map...), so a reader finds the line.
TEST(MapFusion, TheStepRefusesABadSectionByKey) {
  const std::string out = test::scratch_dir("bad_map");
  for (const std::string& bad : {"{voxel: 0.05, colour: true}", "{voxel: -1}", "{mesh: marching_cubes}"}) {
    try {
      run_map_experiment(out, true, map_experiment(out, bad));
      ADD_FAILURE() << bad << ": expected a ConfigError";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("map_test.yaml.map"), std::string::npos) << e.what();
    }
  }
}
