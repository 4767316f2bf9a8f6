#pragma once
// The comparison summary of a results folder: per dataset, one table with the methods as
// rows and accuracy, success, per-item times, frames per second at 1 and 2 threads and peak memory as
// columns, the best value of each column in bold. A method that did not run on a dataset gets an
// explicit "n/a: reason" row, never a silent gap.
#include <string>

#include "harness/io/csv.hpp"

namespace rgbd {

/// Markdown; empty when the runs hold fewer than two methods. A dataset of the tune split is marked.
std::string comparison_summary(const CsvTable& runs);

/// The tuning protocol's generalisation table: per method with runs on both splits (runs.csv `split`),
/// ATE and success on the tune split beside the test split, and their ratio / difference. Empty when no
/// method ran on both.
std::string split_summary(const CsvTable& runs);

}  // namespace rgbd
