#pragma once
// The tune / test splits of experiments/splits.yaml (the tuning protocol, docs/adding-a-method.md): which
// split a dataset of an experiment belongs to, so that every number measured on data a default was tuned
// on is marked (runs.csv `split`, a dagger in report.md).
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "harness/results/experiment.hpp"

namespace rgbd {

struct SplitEntry {
  std::string data;                                    ///< data-root-relative folder; "" for synthetic seeds
  size_t first = 0, last = static_cast<size_t>(-1);    ///< frame range [first, last)
  std::optional<std::pair<uint64_t, uint64_t>> seeds;  ///< synthetic seeds [from, to)
  std::string recording;                               ///< the recording the folder is cut from ("": data)
};

struct Splits {
  std::vector<SplitEntry> tune, test;
};

/// Parses a splits file; ConfigError naming the file and entry on a bad one.
Splits load_splits(const std::string& path);
/// experiments/splits.yaml of this source tree; empty splits (and a warning) if it is missing.
const Splits& project_splits();

/// "tune" if the dataset overlaps a tune entry (any shared frame or seed) and no test entry, "mixed" if it
/// overlaps both (frames of both splits: paper 000's 40 frames from frame 0), else "test" if it lies in a
/// test entry, else "" (a dataset the splits do not list).
std::string dataset_split(const DatasetSpec& dataset, const Splits& splits = project_splits());

/// The independent unit a dataset belongs to: "synthetic:SEED" for a synthetic sequence, else
/// "recording:R" with R the split entry's recording (chunks of one recording are one unit), or the folder's
/// name where the splits do not list it.
std::string dataset_unit(const DatasetSpec& dataset, const Splits& splits = project_splits());

/// Whether a unit id (dataset_unit's form) has data on the test split.
bool unit_on_test_split(const std::string& unit, const Splits& splits = project_splits());

/// The mark a table puts after a dataset of this split ("†" tune, "‡" mixed, "" otherwise), and the line
/// under such a table.
const char* split_mark(const std::string& split);

/// A dataset's name as a table prints it: followed by split_mark(split) where that is not empty.
std::string marked_dataset(const std::string& name, const std::string& split);

/// The line under a table with numbers measured on the tune split (they carry a dagger).
inline const char* tune_split_note() {
  return "† measured on the tune split (experiments/splits.yaml): defaults were chosen on these frames, so these "
         "numbers are fitted; the test split's are the ones that generalise.";
}
inline const char* mixed_split_note() {
  return "‡ mixed: frames from both the tune and the test split (experiments/splits.yaml), so these numbers are "
         "partly fitted.";
}
/// The footnotes for the splits a table marks (each "\n<note>\n"; "" when it marks none).
std::string split_notes(const std::set<std::string>& splits);

}  // namespace rgbd
