#include "harness/io/tum_lists.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "harness/core/error.hpp"

namespace rgbd {

std::vector<ListEntry> read_tum_list(const std::string& path, size_t min_fields) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::map<double, ListEntry> by_stamp;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::replace(line.begin(), line.end(), '\t', ' ');
    std::istringstream words(line);
    std::vector<std::string> values;
    for (std::string w; words >> w;) values.push_back(w);
    if (values.size() < 2) continue;
    ListEntry e;
    e.line = number;
    size_t used = 0;
    try {
      e.stamp = std::stod(values[0], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != values[0].size() || !std::isfinite(e.stamp))
      throw InputError(path + ":" + std::to_string(number) + ": timestamp '" + values[0] + "' is not a number");
    if (values.size() - 1 < min_fields)
      throw InputError(path + ":" + std::to_string(number) + ": expected " + std::to_string(min_fields) +
                       " values after the timestamp, found " + std::to_string(values.size() - 1));
    e.fields.assign(values.begin() + 1, values.end());
    by_stamp[e.stamp] = std::move(e);
  }
  std::vector<ListEntry> out;
  out.reserve(by_stamp.size());
  for (auto& kv : by_stamp) out.push_back(std::move(kv.second));
  return out;
}

std::vector<std::pair<size_t, size_t>> associate(const std::vector<double>& first, const std::vector<double>& second,
                                                 double offset, double max_difference) {
  // Candidates: for each b only the a inside (b + offset) +- max_difference can qualify; the exact
  // test below is the script's, so the window only prunes.
  std::vector<std::tuple<double, size_t, size_t>> candidates;
  for (size_t j = 0; j < second.size(); ++j) {
    const double target = second[j] + offset;
    auto lo = std::lower_bound(first.begin(), first.end(), target - 2 * max_difference);
    for (auto it = lo; it != first.end() && *it <= target + 2 * max_difference; ++it) {
      const double diff = std::abs(*it - (second[j] + offset));
      if (diff < max_difference) candidates.emplace_back(diff, size_t(it - first.begin()), j);
    }
  }
  // Sorted arrays make index order equal to stamp order, so (diff, i, j) sorts as the script's
  // (diff, a, b) tuples.
  std::sort(candidates.begin(), candidates.end());
  std::vector<char> used_first(first.size(), 0), used_second(second.size(), 0);
  std::vector<std::pair<size_t, size_t>> matches;
  for (const auto& [diff, i, j] : candidates) {
    if (used_first[i] || used_second[j]) continue;
    used_first[i] = used_second[j] = 1;
    matches.emplace_back(i, j);
  }
  std::sort(matches.begin(), matches.end());
  return matches;
}

}  // namespace rgbd
