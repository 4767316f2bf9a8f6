#pragma once
// meta.json: everything needed to reproduce a results folder.
#include <string>

#include <nlohmann/json.hpp>

#include "harness/results/experiment.hpp"

namespace rgbd {

/// Applies the experiment's malloc settings (mallopt) and returns what is in force, for meta.json.
nlohmann::json apply_allocator_settings(const AllocatorSettings& settings);

/// Git revision (and whether the tree was dirty), compiler, library versions, CPU model and cores,
/// thread counts, seed, the full config, allocator settings, data root, command line, start time. The
/// renderer's settings are the runner's to add (it is the layer that generates synthetic data).
nlohmann::json build_metadata(const Experiment& ex, const nlohmann::json& allocator, const std::string& command_line,
                              const std::string& data_root);

}  // namespace rgbd
