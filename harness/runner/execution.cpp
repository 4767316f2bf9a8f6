#include "harness/runner/execution.hpp"

#include <algorithm>
#include <exception>

#include <omp.h>
#include <opencv2/core.hpp>

#include "harness/core/eigen_kernels.hpp"
#include "harness/core/error.hpp"
#include "harness/core/partition.hpp"
#include "harness/core/seed.hpp"

namespace rgbd {

uint64_t pair_seed(uint64_t experiment_seed, size_t source_index) { return mix_seed(experiment_seed, source_index); }

void parallel_for(size_t n, int threads, const std::function<void(size_t)>& body, bool contiguous) {
  if (contiguous) {
#pragma omp parallel num_threads(std::max(1, threads))
    {
      omp_set_num_threads(1);
      const auto [begin, end] = contiguous_chunk(n, size_t(omp_get_num_threads()), size_t(omp_get_thread_num()));
      for (size_t i = begin; i < end; ++i) body(i);
    }
    return;
  }
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, threads))
  for (long i = 0; i < long(n); ++i) {
    omp_set_num_threads(1);  // nested regions in libraries: one thread, ours are the only parallelism
    body(size_t(i));
  }
}

void run_with_threads(int threads, const std::function<void()>& body) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(std::max(1, threads));
  try {
    body();
  } catch (...) {
    omp_set_num_threads(before);
    throw;
  }
  omp_set_num_threads(before);
}

void begin_sequence(RegistrationMethod& method, const Sequence& seq, int threads) {
  cv::setNumThreads(1);
  pin_eigen_cache_sizes();  // Eigen's product blocking by fixed cache sizes, not the CPU's (eigen_kernels.hpp)
  SequenceInfo info = sequence_info(seq);
  info.threads = method.sequential() ? 1 : std::max(1, threads);
  method.begin_sequence(info);
}

PreparedOrFailure prepare_frame(const RegistrationMethod& method, const Sequence& seq, size_t i, StageTimes& times) {
  PreparedOrFailure out;
  try {
    Stopwatch load;
    const RgbdFrame frame = load_frame(seq, i);
    times.add("load", load.elapsed_ms());
    out.frame = method.prepare(frame, seq.intrinsics, times);
    if (!out.frame) throw InputError("method returned no prepared frame");
  } catch (const std::exception& e) {
    out.failure = plain_message(e.what());
    out.frame.reset();
  }
  return out;
}

PairContext pair_context(const Sequence& seq, size_t target, size_t source, uint64_t seed) {
  PairContext ctx;
  ctx.target_index = target;
  ctx.source_index = source;
  ctx.seed = seed;
  ctx.intrinsics = &seq.intrinsics;
  return ctx;
}

PairResult register_pair(const RegistrationMethod& method, const PreparedFrame& target, const PreparedFrame& source,
                         const PairContext& ctx) {
  PairResult r;
  try {
    r = method.register_pair(target, source, ctx);
    if (!r.ok && r.failure.empty()) r.failure = "method reported failure";
  } catch (const std::exception& e) {
    r = PairResult{};
    r.failure = plain_message(e.what());
  }
  return r;
}

int count_gt_outliers(const PairResult& result, const Pose& truth, double outlier_cm) {
  if (result.correspondences.empty()) return -1;
  int outliers = 0;
  for (const auto& [src, dst] : result.correspondences) outliers += (truth * src - dst).norm() > outlier_cm / 100.0;
  return outliers;
}

}  // namespace rgbd
