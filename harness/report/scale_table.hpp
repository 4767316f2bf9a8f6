#pragma once
// The table of scripts/scale.sh (issue 55): per method and sequence length, wall time per phase and peak heap
// from a results folder's runs.csv, a cell that ran out of time marked so, and per column the growth exponent
// b of y = a n^b (harness/metrics/stats.hpp) fitted over the lengths that finished.
#include <string>

#include "harness/io/csv.hpp"

namespace rgbd {

/// An exponent above this is printed in bold: cost that grows faster than the sequence (issue 55's bound).
inline constexpr double kScaleExponentLimit = 1.2;

/// scale.md's text from runs.csv. A dataset's length is the number after its name's last "_n" (desk_n300);
/// datasets without one are left out. InputError when runs.csv lacks a column the table reads.
std::string scale_table_markdown(const CsvTable& runs);

}  // namespace rgbd
