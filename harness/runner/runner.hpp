#pragma once
// Runs one method on one sequence (a "cell"): per-frame step for all frames in parallel, per-pair step
// for consecutive frames in parallel, chaining of relative transforms into global poses (paper 002,
// eqs 13-17: M_k0 = M_k,k-1 ... M_10), then ATE / RPE / per-pair errors against ground truth.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/io/dataset.hpp"
#include "harness/method/method.hpp"
#include "harness/metrics/ate.hpp"
#include "harness/metrics/pair_error.hpp"
#include "harness/metrics/rpe.hpp"
#include "harness/metrics/uncertainty.hpp"
#include "harness/registry/external_method.hpp"
#include "harness/runner/execution.hpp"  // pair_seed

namespace rgbd {

struct RunOptions {
  int threads = 1;  ///< 1 is the serial baseline
  uint64_t seed = 1;
  SuccessThresholds success;
  bool progress = false;  ///< progress bar on stderr
  std::string label;      ///< shown in the progress bar
  double timeout_s = 0;   ///< per-cell wall-time limit; 0 = none (experiment key cell_timeout_s)
  /// Frames prepared and paired per window, their prepared data released once paired, so that a cell's heap
  /// does not grow with the sequence; 0 = one window of every frame, kept to the end (what a global step,
  /// which reads every frame, needs). Changes memory and scheduling, never results.
  size_t frame_window = 0;
};

/// A cell that ran past RunOptions::timeout_s. The limit is checked before each frame and each pair, so
/// one frame or pair already running is finished first (no thread is killed mid-library-call).
struct CellTimeout : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FrameRecord {
  size_t index = 0;
  double stamp = 0;
  bool ok = false;
  std::string failure;
  size_t keypoints = 0;
  std::vector<std::pair<std::string, double>> counts;  ///< the prepared frame's own diagnostics
  StageTimes times;                                    ///< includes "load"
};

struct PairRecord {
  size_t target = 0, source = 0;  ///< frame indices (consecutive among frames that prepared)
  double target_stamp = 0, source_stamp = 0;
  PairResult result;
  bool has_gt = false;
  PairError error;          ///< vs ground truth, when has_gt and the method estimated the pair
  int gt_outliers = -1;     ///< of result.correspondences, those off by more than the outlier threshold under
                            ///< the ground-truth motion; -1 when unknown (no ground truth or none reported)
  bool gt_success = false;  ///< has_gt and error within the thresholds
};

struct CellResult {
  std::vector<FrameRecord> frames;
  std::vector<PairRecord> pairs;
  Trajectory trajectory;  ///< estimated poses of the frames that prepared, exactly as written to file
  std::optional<AteResult> ate;
  std::optional<AteResult> ate_chained;  ///< before the method's optimise() step, when it has one
  std::optional<GlobalResult> global;    ///< what optimise() returned (counts, stage times)
  double global_phase_s = 0;
  std::optional<RpeResult> rpe_frame, rpe_second;  ///< delta 1 frame, delta 1 s
  /// 95% moving-block bootstrap intervals (blocks of ~1 s, seeded from the run's seed) of the ATE RMSE
  /// and the RPEs' translational RMSE (harness/metrics/uncertainty.hpp).
  std::optional<Interval> ate_rmse_ci, rpe_f_trans_rmse_ci, rpe_s_trans_rmse_ci;
  std::string metrics_note;                                 ///< why a metric is missing
  double frame_phase_s = 0, pair_phase_s = 0, total_s = 0;  ///< wall clock
  double frame_cpu_s = 0, pair_cpu_s = 0;  ///< the process's CPU time during the frame and the pair phase
  double load_cached_fraction = 0;         ///< image loads answered by the sequence's frame cache, of all the cell made
  size_t map_points = 0, map_frames = 0;   ///< fused map, when the experiment asks for one
  size_t map_triangles = 0;                ///< its mesh, when the experiment asks for one
  double start_rss_mib = 0;                ///< resident memory when the cell started (after malloc_trim)
  std::optional<double> peak_rss_mib;      ///< high-water mark during the cell (see harness/core/memory.hpp)
  bool peak_is_cell_only = false;          ///< false: the mark could not be reset, it is the process's peak
  double heap_peak_mib = 0;                ///< peak live heap above its start (HeapPeakSampler)
  std::optional<ExternalMethod::ChildUsage> children;  ///< a subprocess method's child processes
};

/// Never throws for bad frames or pairs: they are recorded as failed with the reason, and the rest run.
/// Calls the method's begin_sequence() first (the method is not const for that reason).
CellResult run_cell(RegistrationMethod& method, const Sequence& seq, const RunOptions& options);

}  // namespace rgbd
