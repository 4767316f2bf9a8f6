#pragma once
// The results contract: one declared table of every column of runs.csv, pairs.csv and frames.csv (name,
// type, unit, definition, whether it repeats exactly for the same config on any machine, and which code
// fills it). The writer checks every row against it, `rgbd-bench schema` prints it (Markdown for
// results/SCHEMA.md, JSON for scripts), and a reader of an older folder is told in one line why it cannot
// read it.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "harness/results/experiment.hpp"

namespace rgbd {

/// Version 1: the first declared schema (runs.csv has `split`). Version 2: a sweep's rows carry
/// `sweep_of`, `sweep_parameter`, `sweep_value` (methods[].sweep). meta.json records it as
/// `results_schema_version`; folders without it are read as version 1 when runs.csv has `split`. A
/// version-1 folder reads as version 2 without sweeps: before version 2 an experiment could not declare
/// one, and a script that needs the sweep columns says so in one line.
inline constexpr int kResultsSchemaVersion = 2;

struct ColumnSpec {
  std::string name;    ///< exact name, or a family prefix ending in '.' (count.NAME: one column per name)
  std::string type;    ///< text, int, real, flag (0/1)
  std::string unit;    ///< "" when it has none
  bool deterministic;  ///< true: the same config gives the same value on any machine (accuracy, counts)
  std::string definition;
  std::string filled_by;  ///< the code that writes it
};

struct TableSchema {
  std::string file;  ///< runs.csv, pairs.csv, frames.csv
  std::vector<ColumnSpec> columns;
  std::vector<std::string> required;  ///< in every row, a failed run's included
};

const TableSchema& runs_schema();
const TableSchema& pairs_schema();
const TableSchema& frames_schema();
const std::vector<const TableSchema*>& results_schemas();

/// The declaration of `column` in `table` (exact name, else its family), or nullptr.
const ColumnSpec* find_column(const TableSchema& table, const std::string& column);

/// Throws std::logic_error naming the table and column when `row` has a column the schema does not
/// declare or lacks a required one: a programming error of the writer, never of the data.
void check_row(const TableSchema& table, const std::map<std::string, std::string>& row);

/// results/SCHEMA.md, generated (CI checks that the committed one is current).
std::string schema_markdown();
/// The same as JSON: {"version": N, "tables": [{"file", "required", "columns": [...]}]}.
nlohmann::json schema_json();

/// The columns that say which method entry ran on which data, in every per-row table (runs, pairs and
/// frames.csv, pairwise.csv): method (the label), method_key, dataset, split and, for an entry of a sweep
/// only, sweep_columns(entry.sweep). The one place these names are written.
std::map<std::string, std::string> entry_columns(const MethodSpec& entry, const std::string& dataset,
                                                 const std::string& split);
/// sweep_of, sweep_parameter, sweep_value of a swept entry; empty for any other, so folders without a sweep
/// keep their columns.
std::map<std::string, std::string> sweep_columns(const SweepPoint& sweep);

/// "" when the results folder `dir` is one this version reads; otherwise one line saying why not (a
/// newer schema; an older folder without the `split` column; a sweep written before version 2, whose
/// labels carry the swept value but whose runs.csv has no sweep columns).
std::string results_schema_problem(const std::string& dir);

}  // namespace rgbd
