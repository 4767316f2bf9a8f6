#pragma once
// The error floors a realism tuning compares (`rgbd-bench floors`): how well the methods of a kind (say the
// depth-only ones) register a sequence, as the median per-pair rotation error. Per sequence, a list of
// dataset names as `rgbd-bench agreement` takes them (its stride offsets pooled): each method's median over
// the first repeat's pairs with ground truth, and each kind's floor, the mean of its methods' medians; the
// same for each of the sequence's datasets alone, and how far a kind's floor moves between them (its spread).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rgbd {

struct FloorSequence {
  std::string name;
  std::string datasets;  ///< dataset names: comma-separated, a name ending in '*' a prefix
};

struct FloorKind {
  std::string name;
  std::vector<std::string> methods;
};

/// {"sequences": [{name, datasets, medians: {method: deg}, floors: {kind: deg}, offsets: [{dataset, medians,
/// floors}], spread: {kind: max - min of the offsets' floors}}], "spread_median": {kind}, "spread_max": {kind}}
/// from RESULTS/pairs.csv (or pairs.csv.gz). InputError naming a method without pairs on a sequence.
nlohmann::json error_floors(const std::string& runs_dir, const std::vector<FloorSequence>& sequences,
                            const std::vector<FloorKind>& kinds);

}  // namespace rgbd
