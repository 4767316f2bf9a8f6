#pragma once
// How a registry key names a method from outside this tree: `plugin:PATH.so` (a shared library speaking the
// C ABI of harness/method/plugin/rgbd_bench_plugin.h) and `exec:COMMAND` (a child process speaking the line
// protocol of docs/external-methods.md), and the label results give such a method. Only the spelling: the
// registry (harness/registry/plugin_method.hpp) loads and runs them; the experiment file and the command
// line spell their keys here, so that neither needs the loader.
#include <string>
#include <vector>

namespace rgbd {

inline constexpr const char* kPluginPrefix = "plugin:";
inline constexpr const char* kExecPrefix = "exec:";

/// The results label a method gets when its config names none: a built-in's key; for `plugin:` the
/// library's file stem without "lib"; for `exec:` the stem of the command's script (a word ending in .py,
/// .sh, ...), else of its program. Labels name files, so no path separator survives.
std::string default_method_label(const std::string& key);

/// The registry key of the plug-in at `path`, as written (relative to the working directory, so results
/// name no machine's folders), normalised; a bare file name gets "./" so that dlopen reads that file
/// rather than searching the system's library path.
std::string plugin_key(const std::string& path);

/// The key that runs plug-in `path` isolated in a child process: `exec:RGBD-BENCH serve plugin:PATH`,
/// where RGBD-BENCH is $RGBD_BENCH_EXE or else this executable when it is rgbd-bench. A crash in the
/// plug-in then fails its pairs only (the child is restarted), at the protocol's cost per call.
std::string isolated_plugin_key(const std::string& path);

/// Shell-like splitting of an `exec:` command (spaces separate, '...' and "..." quote, \ escapes);
/// ConfigError on an unterminated quote or an empty command.
std::vector<std::string> split_command(const std::string& command);
/// The inverse: words joined by spaces, quoted where needed.
std::string join_command(const std::vector<std::string>& words);

}  // namespace rgbd
