#pragma once
// Reading an experiment file's sections: accepted keys and typed values, each error a ConfigError that
// names the file, the section and what was expected. Shared by the experiment parser and by the steps that
// parse their own sections (harness/runner/cell_step.hpp).
#include <algorithm>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "harness/core/error.hpp"

namespace rgbd::yaml_fields {

/// ConfigError unless `node` is a mapping whose keys are all in `allowed`.
inline void check_keys(const YAML::Node& node, const std::string& where, const std::vector<std::string>& allowed) {
  if (!node.IsMap()) throw ConfigError(where + ": expected a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw ConfigError(where + ": unknown key '" + key + "'; accepted: " + list);
  }
}

/// node[key] as T, `fallback` when absent; ConfigError when it has the wrong type.
template <class T>
T get(const YAML::Node& node, const std::string& key, const std::string& where, T fallback) {
  if (!node[key]) return fallback;
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where + ": '" + key + "' has the wrong type");
  }
}

}  // namespace rgbd::yaml_fields
