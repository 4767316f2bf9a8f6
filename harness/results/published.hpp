#pragma once
// Published figures printed beside ours: an experiment config's `published:` list names a
// method label, a dataset, a runs.csv metric column, the published value (in that column's unit) and
// where it comes from; the report shows each with our median over repeats.
#include <string>

#include "harness/io/csv.hpp"

namespace rgbd {

/// Markdown table from results_dir/config.yaml's `published:` list; empty if there is none.
std::string published_comparison(const std::string& results_dir, const CsvTable& runs);

}  // namespace rgbd
