#pragma once
// The one execution policy of every benchmark loop: sequence runs (runner.cpp) and the pairwise
// perturbation benchmark (pairwise.cpp) call a method only through these functions, so both time and
// guard it the same way:
//   - parallelism is the harness's alone: OpenCV's thread pool is off and nested OpenMP regions inside
//     libraries (Open3D, PCL's OMP classes) get one thread, so `threads = 1` is a true serial baseline;
//   - the global step runs once, its blocks' parallel loops on the cell's threads (run_with_threads);
//   - begin_sequence() runs once, on one thread, before a sequence's first frame;
//   - a frame's load + prepare and a pair's registration never throw: the reason is recorded and the
//     other frames and pairs go on;
//   - a pair's context (indices, seed, calibration) is built in one place.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "harness/io/dataset.hpp"
#include "harness/method/method.hpp"

namespace rgbd {

/// Seed of pair k: a hash of the experiment seed and the pair, the same for any thread count.
uint64_t pair_seed(uint64_t experiment_seed, size_t source_index);

/// body(i) for i in [0, n) on `threads` threads (dynamic schedule, one index at a time; or, with
/// `contiguous`, thread t runs contiguous_chunk(n, threads, t) in order); library calls inside body are
/// serial. body must not throw.
void parallel_for(size_t n, int threads, const std::function<void(size_t)>& body, bool contiguous = false);

/// body() on the calling thread, with the OpenMP regions inside it (a block's parallel loop) on `threads`
/// threads, the previous count restored after: the global step (optimise) is one call, so the blocks'
/// own loops (frame-to-map ICP's nearest-neighbour queries) are the only parallelism it has, and a
/// serial cell stays serial. Those loops give the same result for any thread count.
void run_with_threads(int threads, const std::function<void()>& body);

/// Switches OpenCV's own pool off and tells the method about the sequence (SequenceInfo: no truth) and
/// the threads it will be called from.
void begin_sequence(RegistrationMethod& method, const Sequence& seq, int threads);

struct PreparedOrFailure {
  std::unique_ptr<PreparedFrame> frame;  ///< null when the frame failed
  std::string failure;                   ///< why, when frame is null
};
/// Loads frame i (its "load" time added to `times`) and prepares it; never throws.
PreparedOrFailure prepare_frame(const RegistrationMethod& method, const Sequence& seq, size_t i, StageTimes& times);

/// The context of the pair (target, source): indices, the pair's seed, the calibration.
PairContext pair_context(const Sequence& seq, size_t target, size_t source, uint64_t seed);

/// register_pair; never throws: an exception or an unexplained failure becomes result.failure.
PairResult register_pair(const RegistrationMethod& method, const PreparedFrame& target, const PreparedFrame& source,
                         const PairContext& ctx);

/// Of the correspondences a result kept, those more than outlier_cm off under the true motion
/// T_target_source; -1 when the method reported none.
int count_gt_outliers(const PairResult& result, const Pose& truth, double outlier_cm);

}  // namespace rgbd
