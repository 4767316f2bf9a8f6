#pragma once
// An experiment's cells on a cluster: list them, run one, merge whatever has finished, and
// hand the grid to Slurm as a job array. Slurm does the scheduling; the cells are the unit of work the
// results folder already keeps (cells/<cell>.json, written atomically, restored by the same build).
//
//   rgbd-bench plan  EXP --output DIR           K, cell id and state (finished / failed / missing)
//   rgbd-bench run-cell EXP --output DIR --cell K
//   rgbd-bench merge EXP --output DIR           tables and report from the cells present; names the missing
//   rgbd-bench slurm EXP --output DIR [--submit] job array of the missing cells + a dependent merge job
#include <string>
#include <vector>

#include "harness/runner/run_experiment.hpp"

namespace rgbd {

struct CellStatus {
  PlannedCell cell;
  CellState state = CellState::Missing;
};

/// The plan with each cell's state in out_dir (a record of this build counts; one of another build is missing).
std::vector<CellStatus> cell_states(const Experiment& ex, const std::string& out_dir, const ExperimentFlags& flags);

/// Runs plan cell `index` alone into out_dir: its cells/ record, trajectory and map, no tables (other
/// cells may be running beside it). Index outside the plan: ConfigError. Returns true if the cell finished.
bool run_one_cell(const Experiment& ex, const Registry& registry, const std::string& out_dir, size_t index,
                  const ExperimentFlags& flags);

struct MergeOutcome {
  size_t finished = 0, failed = 0;
  std::vector<PlannedCell> missing;
};

/// Builds runs/pairs/frames.csv, meta.json and report.md from the cells recorded in out_dir, in plan
/// order; the missing cells are listed in the report and returned.
MergeOutcome merge_cells(const Experiment& ex, const std::string& out_dir, const ExperimentFlags& flags);

struct SlurmOptions {
  std::string experiment_path;  ///< the YAML the tasks load
  std::string partition;        ///< "" = the cluster's default
  std::string time_limit;       ///< sbatch --time; "" = from cell_timeout_s, else the partition's default
  bool submit = false;          ///< run sbatch (the array, then the merge job depending on it)
  std::string profile;          ///< the experiment's profile the tasks and the merge apply ("" = none)
};

struct SlurmJob {
  std::string array_script, merge_script;  ///< paths under out_dir/slurm/
  std::vector<size_t> tasks;               ///< plan indices in the array (the cells still missing)
  std::string array_job_id, merge_job_id;  ///< set by --submit
};

/// Writes out_dir/slurm/cells.sbatch (one array task per missing cell, CPUs per task = the config's largest
/// thread count, --exclusive when the config measures speedup) and merge.sbatch; generates synthetic
/// datasets first, so that tasks never race to write them. With submit, calls sbatch (InputError if that
/// fails, with its output).
SlurmJob write_slurm_job(const Experiment& ex, const std::string& out_dir, const SlurmOptions& options,
                         const ExperimentFlags& flags);

}  // namespace rgbd
