#pragma once
// What the runner asks only of a method from outside this tree (harness/registry/plugin_method.hpp,
// exec_method.hpp), beyond the interface every method implements: how to schedule it, what its child
// processes used, and whether it has a global step (which an in-tree method says by overriding optimise()).
#include <cstddef>
#include <optional>

#include "harness/method/method.hpp"
#include "harness/registry/registry.hpp"

namespace rgbd {

class ExternalMethod : public RegistrationMethod {
 public:
  /// True if the runner should give each thread one contiguous run of frames and of pairs
  /// (contiguous_chunk) instead of handing out indices one at a time: for a method whose state is split
  /// by frame index, such as the subprocess method's worker processes. Changes scheduling, never results.
  virtual bool contiguous_chunks() const { return false; }

  /// Resources of the child processes the method ran for the current sequence (subprocess methods).
  struct ChildUsage {
    double peak_rss_mib = 0;  ///< per worker, the largest peak of its successive children; summed over workers
    double cpu_s = 0;         ///< user + system CPU time of every child, summed
    size_t processes = 0;     ///< children started (restarts included)
  };
  virtual std::optional<ChildUsage> child_usage() const { return std::nullopt; }

  /// What the plug-in or the child said when the method was created (the plug-in ABI's and the
  /// subprocess protocol's field).
  virtual bool has_global_step() const = 0;
};

/// Whether `method`, created from registry entry `info`, has a global step.
inline bool has_global_step(const MethodInfo& info, const RegistrationMethod& method) {
  const auto* external = dynamic_cast<const ExternalMethod*>(&method);
  return external ? external->has_global_step() : info.global_step;
}

}  // namespace rgbd
