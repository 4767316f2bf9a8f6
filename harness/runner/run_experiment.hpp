#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/registry/registry.hpp"
#include "harness/results/experiment.hpp"
#include "harness/runner/cell_step.hpp"
#include "harness/runner/results.hpp"
#include "harness/runner/runner.hpp"

namespace rgbd {

struct ExperimentFlags {
  std::optional<int> threads;  ///< overrides the config's thread list (--threads)
  bool progress = true;
  std::string command_line;
  std::string data_root;
  std::optional<double> cell_timeout_s;  ///< overrides the config's cell_timeout_s (--cell-timeout)
  bool force = false;  ///< run every cell, discarding cells a previous run of out_dir finished (--force)
  /// The steps an experiment may add after each cell (harness/runner/cell_step.hpp), registered by the layer
  /// that runs them (the CLI passes apps/analysis's). Unset: an experiment with a step section is a
  /// ConfigError.
  const CellStepRegistry* steps = nullptr;
  /// Writes a results folder's report once its tables and summary.json are written (after each dataset and
  /// at the end). The runner writes results only; the command line passes report.md's writer. Unset: none.
  std::function<void(const std::string& results_dir, const Experiment& experiment)> report;
  /// The cache folder (harness/io/frame_cache.hpp): synthetic sequences are rendered once into its synthetic/
  /// and linked from the results folder; "" renders them into the results folder.
  std::string cache_folder;
  /// Decoded frames (the cache folder's frames/), for the experiments whose config keeps `frame_cache` on;
  /// null decodes every frame inside its cell.
  std::shared_ptr<FrameCache> frame_cache;
};

/// One cell of an experiment's grid: one method on one dataset at one thread count, one repeat.
struct PlannedCell {
  size_t index = 0;  ///< position in the plan (`rgbd-bench plan`, `run-cell --cell K`, the Slurm array task id)
  CellKey key;
  size_t dataset = 0, method = 0;  ///< indices into Experiment::datasets / methods
  std::string id() const;          ///< method__dataset__tT_rR, as in cells/ and trajectories/
};

/// The cells in the order `run` executes them: repeats (outermost, so that one slow phase of a shared machine
/// reaches few repeats of a cell), datasets, methods, thread counts (innermost, so that serial and parallel
/// runs of one repeat are neighbours). The same config gives the same plan.
std::vector<PlannedCell> plan_cells(const Experiment& ex, const std::vector<int>& threads);
/// The thread counts the cells use: --threads, else the config's.
std::vector<int> effective_threads(const Experiment& ex, const ExperimentFlags& flags);

/// meta.json of a results folder: build_metadata (harness/results/metadata.hpp) and the ray caster's
/// settings of the synthetic data.
nlohmann::json run_metadata(const Experiment& effective, const nlohmann::json& allocator, const ExperimentFlags& flags);
/// Sets the allocator, checks that out_dir holds no cells of another config (ConfigError; --force clears
/// them), writes config.yaml (if write_meta or absent) and meta.json (if write_meta), and returns the revision that
/// cell records carry (git revision and a hash of this binary).
std::string prepare_results_folder(const Experiment& ex, const std::string& out_dir, const ExperimentFlags& flags,
                                   bool write_meta);
/// summary.json of out_dir's tables, then flags.report.
void write_summary_and_report(const std::string& out_dir, const Experiment& ex, const ExperimentFlags& flags);
/// Generates a synthetic dataset if needed (once into flags.cache_folder when set) and opens it, with the
/// flags' frame cache where the experiment keeps it on; "" or why it cannot be opened.
std::string open_experiment_dataset(const Experiment& ex, const DatasetSpec& ds, const ExperimentFlags& flags,
                                    Sequence& seq);
/// Runs one cell and then the experiment's steps into `results` (a failed dataset, method or step records a
/// failed run); true if it finished.
bool run_planned_cell(const Experiment& ex, const PlannedCell& cell, RegistrationMethod& method, const Sequence& seq,
                      const std::string& dataset_failure, const ExperimentFlags& flags, const CellSteps& steps,
                      ResultsFolder& results, size_t frame_window);
/// Frames per window of a streamed cell (RunOptions::frame_window): at most this many prepared frames live.
inline constexpr size_t kStreamedFrameWindow = 64;
/// kStreamedFrameWindow for an in-tree method without a global step; 0 (every frame kept) for one with a global
/// step, and for a method from outside the tree, whose worker processes split the frames by index.
size_t frame_window(const Registry& registry, const std::string& key, const RegistrationMethod& method);

/// Runs every (dataset, method, threads, repeat) cell into out_dir, its tables and summary.json, and calls
/// flags.report. A dataset
/// that cannot be opened or a method that fails marks its runs failed and the rest go on. Method
/// parameters are validated before anything runs (ConfigError). Cells that an interrupted earlier run
/// of the same config (and code revision) finished in out_dir are restored, not run again, unless
/// flags.force; out_dir holding cells of a different config is a ConfigError. Returns the number of
/// failed runs.
size_t run_experiment(const Experiment& ex, const Registry& registry, const std::string& out_dir,
                      const ExperimentFlags& flags);

}  // namespace rgbd
