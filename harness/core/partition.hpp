#pragma once
// Splitting n items into contiguous chunks, one per worker: the runner's contiguous schedule
// (parallel_for) and the subprocess method's worker processes use the same split, so the thread that
// runs a frame is the one whose worker holds it.
#include <cstddef>
#include <utility>

namespace rgbd {

/// Items [begin, end) of part k of n items split into `parts` contiguous chunks whose sizes differ by at
/// most one (chunk k starts at floor(k n / parts)).
inline std::pair<size_t, size_t> contiguous_chunk(size_t n, size_t parts, size_t k) {
  if (parts == 0) return {0, n};
  return {k * n / parts, (k + 1) * n / parts};
}

}  // namespace rgbd
