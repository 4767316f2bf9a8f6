#pragma once
// The quantities the claims registry names (paper/claims/NNN.yaml `measure:`), each read from a results
// folder through its declared files (results/SCHEMA.md) and reduced to one value per independent unit
// (results/splits.hpp dataset_unit: a synthetic seed, or a recording). Failed pairs never enter a per-pair
// statistic as an estimate: each measure applies the claim's failure rule (claims_registry.hpp) and counts
// what it left out.
#include <string>
#include <vector>

#include "harness/report/claims_registry.hpp"

namespace rgbd {

/// One unit's value and what went into it.
struct UnitValue {
  std::string unit;
  double value = 0;
  size_t items = 0;                   ///< pairs, frames or places that entered the value
  size_t unmeasured = 0;              ///< items with no measurement, left out of the denominator
  size_t failed_a = 0, failed_b = 0;  ///< pairs each arm did not estimate
};

struct Measurement {
  std::vector<UnitValue> values;     ///< units with a value, in the order they were asked for
  std::vector<std::string> missing;  ///< units asked for without data in the folder
  /// BothEstimated: per unit, the share of pairs arm a failed minus arm b's (decided as its own claim).
  std::vector<UnitValue> failure_difference;
  std::string source;  ///< the file and columns the values come from
};

/// The measure kinds and the parameters each accepts (documented in docs/claims.md).
const std::vector<std::string>& measure_kinds();
/// Problems of a measure spec as sentences: an unknown kind, a missing or unknown parameter.
std::vector<std::string> measure_problems(const MeasureSpec& spec);

/// Measures `spec` on the results folder `folder`. `units` selects and orders the units (empty: every unit
/// of the folder, each dataset its own group, named "dataset (unit)": the protocol runs' findings).
/// InputError naming the file when the folder lacks what the measure reads.
Measurement measure(const MeasureSpec& spec, const std::string& folder, const std::vector<std::string>& units);

}  // namespace rgbd
