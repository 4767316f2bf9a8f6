#pragma once
// Peak resident memory of one experiment cell (Linux). Before a cell: malloc_trim hands the heap that
// glibc kept (our allocator settings keep up to 1 GiB) back to the kernel, then writing "5" to
// /proc/self/clear_refs resets VmHWM to the current RSS; after the cell VmHWM is its peak. Reported
// with the RSS at the start, since the peak includes the process's own baseline (libraries, the
// method objects).
#include <optional>

namespace rgbd {

struct MemoryProbe {
  double start_rss_mib = 0;
  bool peak_reset = false;  ///< false: VmHWM could not be reset, the peak is the process's since start

  /// Trims the heap, resets the high-water mark and records the RSS now.
  static MemoryProbe start();
  /// VmHWM in MiB; nullopt where /proc/self/status is unreadable.
  std::optional<double> peak_rss_mib() const;
};

}  // namespace rgbd
