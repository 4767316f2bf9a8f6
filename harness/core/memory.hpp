#pragma once
// Peak resident memory of one experiment cell (Linux). Before a cell: malloc_trim hands the heap that
// glibc kept (our allocator settings keep up to 1 GiB) back to the kernel, then writing "5" to
// /proc/self/clear_refs resets VmHWM to the current RSS; after the cell VmHWM is its peak. Reported
// with the RSS at the start, since the peak includes the process's own baseline (libraries, the
// method objects).
#include <atomic>
#include <optional>
#include <thread>
#include <vector>

namespace rgbd {

struct MemoryProbe {
  double start_rss_mib = 0;
  bool peak_reset = false;  ///< false: VmHWM could not be reset, the peak is the process's since start

  /// Trims the heap, resets the high-water mark and records the RSS now.
  static MemoryProbe start();
  /// VmHWM in MiB; nullopt where /proc/self/status is unreadable.
  std::optional<double> peak_rss_mib() const;
};

/// Frees a vector's buffer. `v = {}` and `v.clear()` do not: the first is the initializer-list assignment, and both
/// keep the capacity, so a record kept per pair would go on holding what its vectors once held.
template <class T>
void release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

/// The peak of live heap bytes (glibc mallinfo2: in-use arena bytes + mmapped chunks) above their level
/// at construction, sampled every 5 ms on a thread of its own until stop(): what a cell's method held
/// (its prepared frames and working memory) plus the runner's frames in flight (one per thread). Unlike
/// VmHWM it excludes libraries, code and what the allocator keeps unused.
class HeapPeakSampler {
 public:
  HeapPeakSampler();
  ~HeapPeakSampler();
  HeapPeakSampler(const HeapPeakSampler&) = delete;
  HeapPeakSampler& operator=(const HeapPeakSampler&) = delete;
  /// Stops sampling (idempotent) and returns the peak in MiB.
  double stop();

 private:
  double start_bytes_ = 0;
  std::atomic<double> peak_bytes_{0};
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace rgbd
