#pragma once
// The methods rgbd-bench ships (algorithms/methods.cpp, one line each).
#include "harness/registry/registry.hpp"

namespace rgbd {

/// Registers every paper method, the template and the Open3D / PCL baselines.
void register_builtin_methods(Registry& registry);

}  // namespace rgbd
