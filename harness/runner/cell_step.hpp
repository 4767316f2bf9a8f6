#pragma once
// Steps an experiment adds after each cell's metrics, run by a layer above the runner: the fused map needs
// the point-cloud blocks (apps/analysis/map_fusion.hpp). The runner knows a step only through this
// interface and a registry, as it knows methods: an experiment selects one with a top-level section of the
// step's name (Experiment::step_sections), and the step parses that section itself.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "harness/io/dataset.hpp"
#include "harness/results/experiment.hpp"
#include "harness/runner/results.hpp"
#include "harness/runner/runner.hpp"

namespace rgbd {

class CellStep {
 public:
  virtual ~CellStep() = default;
  /// The file the step writes for a cell, relative to the results folder: a cell an earlier run finished
  /// is restored only when it is there.
  virtual std::string output(const CellKey& key) const = 0;
  /// Writes `path` (output(key) inside the results folder) from the cell's sequence and estimated
  /// trajectory, and records what it wrote in `cell`.
  virtual void run(const Sequence& seq, CellResult& cell, const std::string& path) const = 0;
};

/// Makes a step from its section's YAML text; `where` ("FILE.section") prefixes its ConfigErrors.
using CellStepFactory = std::function<std::unique_ptr<CellStep>(const std::string& yaml, const std::string& where)>;
using CellSteps = std::vector<std::unique_ptr<CellStep>>;

class CellStepRegistry {
 public:
  void add(const std::string& section, CellStepFactory factory);
  /// The experiment's steps, in the order of its sections. ConfigError for a section this program has no
  /// step for, or whose settings the step refuses: before any cell runs.
  CellSteps make(const Experiment& ex, const std::string& origin) const;

 private:
  std::map<std::string, CellStepFactory> factories_;
};

/// The experiment's steps from flags' registry (none registered: ConfigError if the experiment has a step
/// section).
CellSteps make_cell_steps(const Experiment& ex, const CellStepRegistry* registry);
/// What the steps write for one cell (relative to the results folder).
std::vector<std::string> step_outputs(const CellSteps& steps, const CellKey& key);

}  // namespace rgbd
