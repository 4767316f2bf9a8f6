#pragma once
#include <optional>
#include <string>

#include "harness/runner/experiment.hpp"
#include "harness/runner/registry.hpp"

namespace rgbd {

struct ExperimentFlags {
  std::optional<int> threads;  ///< overrides the config's thread list (--threads)
  bool progress = true;
  std::string command_line;
  std::string data_root;
  std::optional<double> cell_timeout_s;  ///< overrides the config's cell_timeout_s (--cell-timeout)
  bool force = false;  ///< run every cell, discarding cells a previous run of out_dir finished (--force)
};

/// Runs every (dataset, method, threads, repeat) cell into out_dir and writes the report. A dataset
/// that cannot be opened or a method that fails marks its runs failed and the rest go on. Method
/// parameters are validated before anything runs (ConfigError). Cells that an interrupted earlier run
/// of the same config (and code revision) finished in out_dir are restored, not run again, unless
/// flags.force; out_dir holding cells of a different config is a ConfigError. Returns the number of
/// failed runs.
size_t run_experiment(const Experiment& ex, const Registry& registry, const std::string& out_dir,
                      const ExperimentFlags& flags);

}  // namespace rgbd
