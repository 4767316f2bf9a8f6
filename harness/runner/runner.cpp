#include "harness/runner/runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <sstream>
#include <vector>

#include "harness/core/error.hpp"
#include "harness/core/memory.hpp"
#include "harness/core/seed.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/runner/execution.hpp"
#include "harness/runner/progress.hpp"

namespace rgbd {

namespace {

/// The intervals of the ATE and RPE: moving blocks of about 1 s, one seed per metric.
void compute_intervals(uint64_t seed, CellResult& r) {
  if (r.ate && r.ate->errors.size() >= 2) {
    std::vector<double> stamps;
    for (const auto& m : r.ate->matches) stamps.push_back(m.second);
    r.ate_rmse_ci = block_bootstrap_rmse(r.ate->errors, block_for(stamps), mix_seed(seed, 0xA7E));
  }
  auto rpe = [&](const std::optional<RpeResult>& res, uint64_t salt) -> std::optional<Interval> {
    if (!res || res->pairs.size() < 2) return std::nullopt;
    std::vector<double> errors, stamps;
    for (const auto& p : res->pairs) errors.push_back(p.trans_error), stamps.push_back(p.est_stamp_i);
    return block_bootstrap_rmse(errors, block_for(stamps), mix_seed(seed, salt));
  };
  r.rpe_f_trans_rmse_ci = rpe(r.rpe_frame, 0x4BF);
  r.rpe_s_trans_rmse_ci = rpe(r.rpe_second, 0x4B5);
}

void compute_metrics(const Sequence& seq, CellResult& r) {
  if (seq.groundtruth.empty()) {
    r.metrics_note = "no ground truth";
    return;
  }
  auto attempt = [&](const char* what, auto&& fn) {
    try {
      fn();
    } catch (const std::exception& e) {
      r.metrics_note += std::string(r.metrics_note.empty() ? "" : "; ") + what + ": " + e.what();
    }
  };
  attempt("ATE", [&] { r.ate = compute_ate(seq.groundtruth, r.trajectory); });
  attempt("RPE 1 frame", [&] { r.rpe_frame = compute_rpe(seq.groundtruth, r.trajectory, 1.0, DeltaUnit::Frames); });
  attempt("RPE 1 s", [&] { r.rpe_second = compute_rpe(seq.groundtruth, r.trajectory, 1.0, DeltaUnit::Seconds); });
}

/// Paper 002 eqs 13-17: M_k0 = M_k,k-1 ... M_10 over the pairs, the first frame that prepared at the
/// origin. A failed pair contributes no motion (identity) and stays marked failed.
Trajectory chain(const Sequence& seq, const std::vector<size_t>& valid, const CellResult& r) {
  Trajectory traj;
  if (valid.empty()) return traj;
  Pose pose = Pose::Identity();
  traj.push_back({seq.frames[valid[0]].stamp, pose});
  for (const PairRecord& p : r.pairs) {
    if (p.result.ok) pose = pose * p.result.T_target_source;
    traj.push_back({p.source_stamp, pose});
  }
  return traj;
}

/// The method's optional global step (pose graph, frame-to-map): replaces r.trajectory by its poses and
/// keeps the chained trajectory's ATE (ate_chained); a failure or a wrong pose count is noted, not fatal.
void global_step(const RegistrationMethod& method, const Sequence& seq, const RunOptions& opt,
                 const std::vector<const PreparedFrame*>& frames, const Trajectory& chained, CellResult& r) {
  auto note = [&](const std::string& what) { r.metrics_note += (r.metrics_note.empty() ? "" : "; ") + what; };
  SequenceContext sc;
  sc.frames = frames;
  for (const auto& p : r.pairs) sc.pairs.push_back(&p.result);
  for (const auto& e : chained) sc.chained.push_back(e.pose);
  sc.seed = opt.seed;
  sc.intrinsics = &seq.intrinsics;
  Stopwatch global_watch;
  try {
    run_with_threads(opt.threads, [&] { r.global = method.optimise(sc); });
  } catch (const std::exception& e) {
    note(std::string("global step failed: ") + e.what());
  }
  r.global_phase_s = global_watch.elapsed_ms() / 1000.0;
  if (r.global && r.global->poses.size() == chained.size()) {
    if (!seq.groundtruth.empty()) {
      try {
        r.ate_chained = compute_ate(seq.groundtruth, r.trajectory);
      } catch (const std::exception&) {
      }
    }
    Trajectory revised = chained;
    for (size_t i = 0; i < revised.size(); ++i) revised[i].pose = r.global->poses[i];
    r.trajectory = as_written(revised);
  } else if (r.global) {
    note("global step returned the wrong number of poses");
    r.global.reset();
  }
}

/// Frame i's per-frame step, recorded in `rec` (stamp, stage times, failure, keypoints, counts).
std::unique_ptr<PreparedFrame> prepare_and_record(const RegistrationMethod& method, const Sequence& seq, size_t i,
                                                  FrameRecord& rec) {
  rec.index = i;
  rec.stamp = seq.frames[i].stamp;
  auto p = prepare_frame(method, seq, i, rec.times);
  rec.failure = std::move(p.failure);
  rec.ok = p.frame != nullptr;
  if (rec.ok) {
    rec.keypoints = p.frame->keypoints;
    rec.counts = p.frame->counts;
  }
  return std::move(p.frame);
}

/// Judged against ground truth here, after the method returned: the method never saw it. A pair the method
/// did not estimate has no error (it is no estimate of the identity) and is not a success; the chained
/// trajectory still carries it as no motion (chain), by the ATE's definition.
void judge_against_truth(const Sequence& seq, const SuccessThresholds& success, PairRecord& p) {
  const auto& gt_t = seq.frames[p.target].gt_pose;
  const auto& gt_s = seq.frames[p.source].gt_pose;
  if (!gt_t || !gt_s) return;
  const Pose truth = gt_t->inverse() * *gt_s;
  p.has_gt = true;
  if (p.result.ok) p.error = pair_error(p.result.T_target_source, truth);
  p.gt_success = p.result.ok && pair_succeeded(p.error, success);
  p.gt_outliers = count_gt_outliers(p.result, truth, success.outlier_cm);
}

CellTimeout timeout(const RunOptions& opt, const std::string& phase, size_t done, size_t of) {
  std::ostringstream limit;
  limit << opt.timeout_s;
  return CellTimeout("exceeded the per-cell timeout of " + limit.str() + " s after " + std::to_string(done) + " of " +
                     std::to_string(of) + " " + phase);
}

/// A cell's per-frame and per-pair steps, window by window (RunOptions::frame_window): each window's frames
/// are prepared in parallel, then the pairs they complete are registered. A streamed window's prepared frames
/// are released once their pairs are registered, all but the last that prepared, which the next window's
/// first pair needs; one window of every frame keeps them all for the global step.
class FramesAndPairs {
 public:
  FramesAndPairs(const RegistrationMethod& method, const Sequence& seq, const RunOptions& opt, CellResult& r)
      : method_(method), seq_(seq), opt_(opt), r_(r), n_(seq.frames.size()), prepared_(n_) {
    const auto* external = dynamic_cast<const ExternalMethod*>(&method);
    contiguous_ = external && external->contiguous_chunks();
    window_ = opt.frame_window > 0 ? opt.frame_window : std::max<size_t>(n_, 1);
    streamed = window_ < n_;
    r.frames.resize(n_);
  }

  /// Every window; CellTimeout once past opt.timeout_s (measured from `total`'s start).
  void run(const Stopwatch& total) {
    past_deadline_ = [&] { return opt_.timeout_s > 0 && total.elapsed_ms() > opt_.timeout_s * 1000.0; };
    ProgressBar bar(opt_.label + " frames and pairs", n_, opt_.progress && streamed);
    for (size_t begin = 0; begin < n_; begin += window_) {
      const size_t end = std::min(n_, begin + window_);
      prepare(begin, end);
      for (size_t i = begin; i < end; ++i)
        if (prepared_[i]) valid.push_back(i);
      const size_t first = r_.pairs.size();
      register_pairs();
      if (streamed)
        for (size_t k = first; k < r_.pairs.size(); ++k) prepared_[valid[k]].reset();
      for (size_t i = begin; i < end; ++i) bar.tick();
    }
  }

  /// The frames that prepared, in order (pairs join consecutive ones), and theirs for the global step.
  std::vector<size_t> valid;
  std::vector<const PreparedFrame*> valid_frames() const {
    std::vector<const PreparedFrame*> out;
    for (size_t i : valid) out.push_back(prepared_[i].get());
    return out;
  }
  bool streamed = false;

 private:
  void prepare(size_t begin, size_t end) {
    Stopwatch watch;
    const double cpu = process_cpu_s();
    {
      ProgressBar bar(opt_.label + " frames", n_, opt_.progress && !streamed);
      parallel_for(
          end - begin, std::max(1, opt_.threads),
          [&](size_t j) {
            if (past_deadline_()) return;  // the rest of the loop drains without work; reported below
            prepared_[begin + j] = prepare_and_record(method_, seq_, begin + j, r_.frames[begin + j]);
            ++frames_done_;
            bar.tick();
          },
          contiguous_);
    }
    r_.frame_phase_s += watch.elapsed_ms() / 1000.0;
    r_.frame_cpu_s += process_cpu_s() - cpu;
    if (frames_done_ < end) throw timeout(opt_, "frames", frames_done_, n_);
  }

  /// The pairs between the valid frames not yet paired: a missing or corrupt frame is skipped, not fatal.
  void register_pairs() {
    const size_t first = r_.pairs.size(), last = valid.size() > 1 ? valid.size() - 1 : 0;
    r_.pairs.resize(last);
    Stopwatch watch;
    const double cpu = process_cpu_s();
    ProgressBar bar(opt_.label + " pairs", last - first, opt_.progress && !streamed);
    const int threads = method_.sequential() ? 1 : std::max(1, opt_.threads);
    parallel_for(
        last - first, threads,
        [&](size_t j) {
          if (past_deadline_()) return;
          const size_t k = first + j;
          PairRecord& p = r_.pairs[k];
          p.target = valid[k];
          p.source = valid[k + 1];
          p.target_stamp = seq_.frames[p.target].stamp;
          p.source_stamp = seq_.frames[p.source].stamp;
          PairContext ctx = pair_context(seq_, p.target, p.source, pair_seed(opt_.seed, p.source));
          if (method_.sequential() && k > 0) ctx.previous = &r_.pairs[k - 1].result;
          p.result = register_pair(method_, *prepared_[p.target], *prepared_[p.source], ctx);
          judge_against_truth(seq_, opt_.success, p);
          if (streamed) release(p.result.correspondences);  // counted; no global step reads them
          ++pairs_done_;
          bar.tick();
        },
        contiguous_);
    r_.pair_phase_s += watch.elapsed_ms() / 1000.0;
    r_.pair_cpu_s += process_cpu_s() - cpu;
    if (pairs_done_ < last) throw timeout(opt_, "pairs", pairs_done_, last);
  }

  const RegistrationMethod& method_;
  const Sequence& seq_;
  const RunOptions& opt_;
  CellResult& r_;
  size_t n_, window_ = 1;
  bool contiguous_ = false;
  std::vector<std::unique_ptr<PreparedFrame>> prepared_;
  std::function<bool()> past_deadline_;
  std::atomic<size_t> frames_done_{0}, pairs_done_{0};
};

}  // namespace

CellResult run_cell(RegistrationMethod& method, const Sequence& seq, const RunOptions& opt) {
  // The execution policy (harness/runner/execution.hpp): `threads` is the only parallelism.
  begin_sequence(method, seq, std::max(1, opt.threads));
  const MemoryProbe memory = MemoryProbe::start();
  HeapPeakSampler heap;
  CellResult r;
  r.start_rss_mib = memory.start_rss_mib;
  r.peak_is_cell_only = memory.peak_reset;
  const size_t n = seq.frames.size();
  const size_t cache_hits = seq.frame_cache ? seq.frame_cache->hits() : 0;
  Stopwatch total;
  FramesAndPairs steps(method, seq, opt, r);
  steps.run(total);
  if (seq.frame_cache && n > 0) r.load_cached_fraction = double(seq.frame_cache->hits() - cache_hits) / double(2 * n);

  const Trajectory chained = chain(seq, steps.valid, r);
  r.trajectory = as_written(chained);
  // A streamed cell's method has no global step (RunOptions::frame_window), and its frames are gone.
  if (!steps.valid.empty() && !steps.streamed) global_step(method, seq, opt, steps.valid_frames(), chained, r);
  for (auto& p : r.pairs) release(p.result.correspondences);  // counted above, used by optimise(); not kept
  r.total_s = total.elapsed_ms() / 1000.0;
  r.peak_rss_mib = memory.peak_rss_mib();
  r.heap_peak_mib = heap.stop();
  if (const auto* external = dynamic_cast<const ExternalMethod*>(&method)) r.children = external->child_usage();
  compute_metrics(seq, r);
  compute_intervals(opt.seed, r);
  return r;
}

}  // namespace rgbd
