#pragma once
// The results folder of an experiment (DESIGN.md): runs.csv (one row per method x dataset x threads x
// repeat), pairs.csv, frames.csv, trajectories/*.txt (TUM format), meta.json, config.yaml, report.md.
// Every file is rewritten atomically after each finished cell, so an interrupted experiment leaves
// complete tables of the cells that finished. Each finished cell is also kept as cells/<cell>.json (its
// runs, pairs and frames rows, and the revision and build that produced it), from which a re-run of the same
// experiment restores it instead of running it again (resumable experiments).
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "harness/runner/runner.hpp"

namespace rgbd {

struct CellKey {
  std::string method;      ///< label
  std::string method_key;  ///< registry key
  std::string dataset;
  int threads = 1;
  int repeat = 0;
  std::string split;  ///< "tune" / "test" / "" (experiments/splits.yaml): runs.csv `split`, the report's dagger
  SweepPoint sweep;   ///< the swept parameter and value of the method entry, if any
  /// METHOD__DATASET__tT_rR: the one name of a cell, in cells/, trajectories/, maps/, `plan` and Slurm.
  std::string id() const;
};

/// What a results folder holds of a cell (ResultsFolder::record_state).
enum class CellState { Missing, Failed, Finished };
const char* cell_state_name(CellState s);  ///< "missing", "failed", "finished"

/// Columns every runs.csv starts with (later columns: per-stage times, sorted by name).
const std::vector<std::string>& run_columns();

class ResultsFolder {
 public:
  /// revision: identifies the code (git revision and build); only cells recorded by the same one are restored.
  /// write_tables false: cells/ records and trajectories only, no runs/pairs/frames.csv until write_tables()
  /// (`run-cell`, where many processes share the folder; `merge`, which writes the tables once at the end).
  explicit ResultsFolder(std::string dir, std::string revision = "", bool write_tables = true);

  /// Writes the cell's trajectory and adds its rows; rewrites the CSVs.
  void add_cell(const CellKey& key, const CellResult& cell, size_t dataset_frames);
  /// A run that failed (dataset unreadable, method error, timeout): a row with status failed and the
  /// reason; its cell record says so too, so that `merge` reports it and a re-run tries it again.
  void add_failed_run(const CellKey& key, const std::string& reason);

  /// A planned cell with no record (`merge`): a row with status missing and the reason; not a failure.
  void add_missing_run(const CellKey& key, const std::string& reason);

  /// Adds a cell finished by an earlier run of the same experiment (cells/<cell>.json, same revision,
  /// status ok, its trajectory and each of `outputs`, the steps' files (cell_step.hpp), on disk); false if
  /// there is none.
  /// include_failed: a failed cell's record is added too, as a failed run (`merge`).
  bool restore(const CellKey& key, const std::vector<std::string>& outputs = {}, bool include_failed = false);

  /// What restore() would find for the cell: Finished (a record of this revision, status ok, trajectory
  /// and outputs on disk), Failed (a record of a failed run) or Missing. `record`: the parsed record, if any.
  CellState record_state(const CellKey& key, const std::vector<std::string>& outputs = {},
                         nlohmann::json* record = nullptr) const;

  /// Writes runs/pairs/frames.csv now (atomically), whatever the constructor said.
  void write_tables() const;

  const std::string& dir() const { return dir_; }
  size_t failed_runs() const { return failed_runs_; }

  static std::string trajectory_name(const CellKey& key);
  static std::string map_name(const CellKey& key);
  static std::string cell_name(const CellKey& key);

 private:
  void flush() const;
  std::string dir_, revision_;
  bool write_tables_ = true;
  std::vector<std::map<std::string, std::string>> runs_, pairs_, frames_;
  size_t failed_runs_ = 0;
};

}  // namespace rgbd
