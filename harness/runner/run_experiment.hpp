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
};

/// Runs every (dataset, method, threads, repeat) cell into out_dir and writes the report. A dataset
/// that cannot be opened or a method that fails marks its runs failed and the rest go on. Method
/// parameters are validated before anything runs (ConfigError). Returns the number of failed runs.
size_t run_experiment(const Experiment& ex, const Registry& registry, const std::string& out_dir,
                      const ExperimentFlags& flags);

}  // namespace rgbd
