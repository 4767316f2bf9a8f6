#pragma once
// TUM list files (rgb.txt, depth.txt, groundtruth.txt) and associate.py's timestamp association.
#include <string>
#include <utility>
#include <vector>

namespace rgbd {

struct ListEntry {
  double stamp = 0.0;
  std::vector<std::string> fields;  ///< the values after the stamp
  int line = 0;                     ///< 1-based line number, for messages
};

/// Reads a TUM list as associate.py's read_file_list: ',' and tab count as spaces, '#' lines and lines
/// with fewer than two values are ignored. Unlike the script, a stamp that is not a number is an
/// InputError naming file and line. Entries come back sorted by stamp; a repeated stamp keeps the
/// last line (the script's dict). `min_fields` values after the stamp are required on every line.
std::vector<ListEntry> read_tum_list(const std::string& path, size_t min_fields);

/// associate.py: every (a, b) with |a - (b + offset)| < max_difference is a candidate; candidates are
/// accepted greedily by ascending difference (ties by a, then b), each stamp at most once; the result
/// is sorted by a. Inputs must be sorted ascending. Returns index pairs (into first, into second).
std::vector<std::pair<size_t, size_t>> associate(const std::vector<double>& first, const std::vector<double>& second,
                                                 double offset, double max_difference);

}  // namespace rgbd
