#pragma once
#include <string>

namespace rgbd {

/// The one setting that locates the shared real datasets: an explicit path (--data-root) if given,
/// else $RGBD_BENCH_DATA, else ../shared/datasets seen from the repository root.
std::string resolve_data_root(const std::string& explicit_root = "");

}  // namespace rgbd
