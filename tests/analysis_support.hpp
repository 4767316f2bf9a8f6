#pragma once
// For the tests of rgbd_tests_analysis: an experiment run with the analysis layer's cell steps (`map:`).
#include <string>

#include "algorithms/methods.hpp"
#include "apps/analysis/map_fusion.hpp"
#include "harness/runner/run_experiment.hpp"

namespace rgbd::test {

/// Runs `ex` into `out` with the built-in methods and, when `with_steps`, the analysis layer's cell steps
/// (without them an experiment with a `map:` section is refused); the count of failed runs.
inline size_t run_with_analysis_steps(const Experiment& ex, const std::string& out, bool with_steps = true) {
  Registry reg;
  register_builtin_methods(reg);
  CellStepRegistry steps;
  register_analysis_steps(steps);
  ExperimentFlags flags;
  flags.progress = false;
  if (with_steps) flags.steps = &steps;
  return run_experiment(ex, reg, out, flags);
}

}  // namespace rgbd::test
