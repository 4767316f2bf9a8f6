#pragma once
// ATE and RPE of one trajectory file against a ground-truth file, printed as the TUM scripts print
// them (%f, metres and degrees), for `rgbd-bench evaluate` and the cross-check in tests/reference/.
#include <string>

namespace rgbd {

/// Reads both files (TUM format) and returns lines "name value [unit]": ate.* (evaluate_ate.py),
/// rpe_frame.* and rpe_second.* (evaluate_rpe.py --fixed_delta --delta 1 --delta_unit f / s).
std::string evaluate_files(const std::string& groundtruth_path, const std::string& estimate_path);

}  // namespace rgbd
