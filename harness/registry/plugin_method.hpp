#pragma once
// Methods that live outside this tree, as registry entries: `plugin:PATH.so` (a shared library speaking
// the C ABI of harness/method/plugin/rgbd_bench_plugin.h, loaded in this process) and `exec:COMMAND` (a
// child process speaking the line protocol of docs/external-methods.md; harness/registry/exec_method.hpp).
// Registry::find resolves both prefixes through these, so every command and experiment accepts them
// wherever it accepts a built-in key; their parameters are checked against the specs they describe
// (resolve_params) before the values cross to them as text.
#include <string>
#include <vector>

#include "harness/method/method_key.hpp"
#include "harness/registry/registry.hpp"

namespace rgbd {

/// ABI versions of rgbd_bench_plugin.h this host can load.
inline constexpr unsigned kSupportedPluginAbi[] = {1};

/// Loads the library at `path` (dlopen; never unloaded, so no object outlives its code) and checks its
/// ABI version; ConfigError with one line saying why when it cannot be used. The entry's key is
/// "plugin:" + path, its summary and paper the plug-in's, its name the plug-in's own key.
MethodInfo load_plugin_method(const std::string& path);

}  // namespace rgbd
