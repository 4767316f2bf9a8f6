#pragma once
// Published figures printed beside ours: an experiment config's `published:` list names a
// method label, a dataset, a runs.csv metric column, the published value (in that column's unit) and
// where it comes from; the report shows each with our median over repeats.
#include <string>

#include <vector>

#include "harness/io/csv.hpp"
#include "harness/results/experiment.hpp"

namespace rgbd {

/// Markdown table of the experiment's `published:` list beside our medians; empty if there is none.
std::string published_comparison(const std::vector<PublishedFigure>& published, const CsvTable& runs);

}  // namespace rgbd
