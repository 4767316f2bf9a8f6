#pragma once
// `exec:COMMAND`: a registration method in any language, run as child processes that speak the line
// protocol of docs/external-methods.md over their stdin / stdout (harness/registry/exec_protocol.hpp).
//
// One child per worker, started at begin_sequence: one for a sequential method (or one with a global
// step), else one per runner thread. Worker w holds the frames of its contiguous chunk of pairs plus the
// chunk's last frame (contiguous_chunk over the n - 1 pairs), so the frame shared by two chunks is
// prepared in both, and the runner's contiguous schedule (contiguous_chunks()) sends each thread's frames
// and pairs to its own worker. A pair whose frames its worker lacks (a failed frame in between, the
// pairwise benchmark's gaps) has them prepared there first ("exec.late_prepare").
//
// The harness times every request itself: the stages the child reports, plus "exec.protocol" (wall time
// not covered by them) and "exec.handover" (writing the frame). A child that dies, hangs past `exec.timeout_s`, or
// answers with garbage or a non-rigid matrix fails that request with the reason; it is killed and a fresh one takes
// over at the next request, so the other frames, pairs and cells go on.
#include <string>

#include "harness/registry/registry.hpp"

namespace rgbd {

/// Starts COMMAND once, asks it to describe itself, and returns its registry entry: its parameters
/// plus the harness's own, `exec.timeout_s` (per request). ConfigError naming the command on failure.
MethodInfo exec_method_info(const std::string& command);

}  // namespace rgbd
