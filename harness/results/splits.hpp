#pragma once
// The tune / test splits of experiments/splits.yaml (the tuning protocol, docs/adding-a-method.md): which
// split a dataset of an experiment belongs to, so that every number measured on data a default was tuned
// on is marked (runs.csv `split`, a dagger in report.md).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "harness/results/experiment.hpp"

namespace rgbd {

struct SplitEntry {
  std::string data;                                      ///< data-root-relative folder; "" for synthetic seeds
  size_t first = 0, last = static_cast<size_t>(-1);      ///< frame range [first, last)
  std::optional<std::pair<uint64_t, uint64_t>> seeds;    ///< synthetic seeds [from, to)
};

struct Splits {
  std::vector<SplitEntry> tune, test;
};

/// Parses a splits file; ConfigError naming the file and entry on a bad one.
Splits load_splits(const std::string& path);
/// experiments/splits.yaml of this source tree; empty splits (and a warning) if it is missing.
const Splits& project_splits();

/// "tune" if the dataset overlaps a tune entry (any shared frame or seed), else "test" if it lies in a
/// test entry, else "" (a dataset the splits do not list).
std::string dataset_split(const DatasetSpec& dataset, const Splits& splits = project_splits());

/// The line under a table with numbers measured on the tune split (they carry a dagger).
inline const char* tune_split_note() {
  return "† measured on the tune split (experiments/splits.yaml): defaults were chosen on these frames, so these "
         "numbers are fitted; the test split's are the ones that generalise.";
}

}  // namespace rgbd
