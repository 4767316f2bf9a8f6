#pragma once
// `rgbd-bench serve METHOD`: any registry method (built-in, or `plugin:PATH.so`) served over the
// subprocess protocol on stdin / stdout, for three uses: `exec:"rgbd-bench serve plugin:X.so"` is
// `--isolate` (a plug-in's crash ends only its child), a built-in served this way checks that the protocol
// adds nothing to the numbers (tests/test_external_methods.cpp), and it is the reference implementation of
// the child side of docs/external-methods.md.
#include <string>

#include "harness/registry/registry.hpp"

namespace rgbd {

/// Serves `key` until stdin closes; returns the exit code. Replies go to the original stdout; anything a
/// library prints to stdout is moved to stderr first, so it cannot corrupt the protocol.
int serve_method(const Registry& registry, const std::string& key);

}  // namespace rgbd
