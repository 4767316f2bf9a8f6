#include "apps/analysis/realism_floors.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "apps/analysis/realism_agreement.hpp"
#include "harness/metrics/stats.hpp"
#include "harness/metrics/uncertainty.hpp"

namespace rgbd {
namespace {

std::vector<std::string> methods_of(const std::vector<FloorKind>& kinds) {
  std::vector<std::string> out;
  for (const auto& k : kinds)
    for (const auto& m : k.methods)
      if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  return out;
}

/// Each method's median rotation error on the datasets `names` matches, and each kind's floor.
nlohmann::json medians_and_floors(const std::string& runs_dir, const std::string& names,
                                  const std::vector<FloorKind>& kinds, std::vector<double>* floors) {
  const std::vector<std::string> methods = methods_of(kinds);
  const SequenceSample s = read_sequence_sample(runs_dir, names, methods, 1.0);
  nlohmann::json medians = nlohmann::json::object(), out_floors = nlohmann::json::object();
  std::vector<double> median_of(methods.size());
  for (size_t i = 0; i < methods.size(); ++i) {
    std::vector<double> rot;
    for (const auto& p : s.pairs[i]) rot.push_back(p.rot_deg);
    median_of[i] = median(rot);
    medians[methods[i]] = median_of[i];
  }
  for (const auto& k : kinds) {
    std::vector<double> v;
    for (const auto& m : k.methods)
      v.push_back(median_of[size_t(std::find(methods.begin(), methods.end(), m) - methods.begin())]);
    out_floors[k.name] = exact_mean(v);
    if (floors) floors->push_back(exact_mean(v));
  }
  return {{"medians", medians}, {"floors", out_floors}};
}

}  // namespace

nlohmann::json error_floors(const std::string& runs_dir, const std::vector<FloorSequence>& sequences,
                            const std::vector<FloorKind>& kinds) {
  nlohmann::json out = nlohmann::json::array();
  std::vector<std::vector<double>> spreads(kinds.size());
  for (const auto& seq : sequences) {
    nlohmann::json entry = medians_and_floors(runs_dir, seq.datasets, kinds, nullptr);
    entry["name"] = seq.name;
    entry["datasets"] = seq.datasets;
    // The sequence's datasets one by one, in name order: each offset's own floors and their spread.
    std::set<std::string> datasets;
    for (const auto& d : datasets_matching(runs_dir, seq.datasets)) datasets.insert(d);
    std::vector<std::vector<double>> by_kind(kinds.size());
    nlohmann::json offsets = nlohmann::json::array();
    for (const auto& d : datasets) {
      std::vector<double> floors;
      nlohmann::json o = medians_and_floors(runs_dir, d, kinds, &floors);
      o["dataset"] = d;
      offsets.push_back(o);
      for (size_t k = 0; k < kinds.size(); ++k) by_kind[k].push_back(floors[k]);
    }
    entry["offsets"] = offsets;
    for (size_t k = 0; k < kinds.size(); ++k) {
      const auto [lo, hi] = std::minmax_element(by_kind[k].begin(), by_kind[k].end());
      const double spread = by_kind[k].empty() ? NAN : *hi - *lo;
      entry["spread"][kinds[k].name] = spread;
      spreads[k].push_back(spread);
    }
    out.push_back(entry);
  }
  nlohmann::json result{{"sequences", out}};
  for (size_t k = 0; k < kinds.size(); ++k) {
    result["spread_median"][kinds[k].name] = median(spreads[k]);
    result["spread_max"][kinds[k].name] =
        spreads[k].empty() ? NAN : *std::max_element(spreads[k].begin(), spreads[k].end());
  }
  return result;
}

}  // namespace rgbd
