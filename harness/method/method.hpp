#pragma once
// The one interface a registration method implements (DESIGN.md, "method interface").
//
// The runner calls prepare() once per frame (frames in parallel: filtering, keypoints, descriptors)
// and register_pair() once per consecutive pair (pairs in parallel: matching, robust estimation,
// refinement). Both are const and must be safe to call from several threads at once. A method that
// needs state across frames (frame-to-map, pose graph) says so with sequential() and gets its pairs in
// order on one thread; one that revises all poses at the end (pose graph) implements optimise().
//
// What a method sees is what a sensor and its driver give: the frames (stamp, colour, depth; RgbdFrame
// has no ground truth, tests/test_fair_inputs.cpp proves it at compile time), and once per sequence a
// SequenceInfo (calibration, the dataset's folder, its landmark library when it ships one). Ground truth
// stays in the runner's Sequence and the metrics.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "harness/core/frame.hpp"
#include "harness/core/intrinsics.hpp"
#include "harness/core/pose.hpp"
#include "harness/core/sequence_info.hpp"
#include "harness/core/timing.hpp"

namespace rgbd {

/// Whatever a method keeps of a frame after prepare(): keypoints, descriptors, clouds.
struct PreparedFrame {
  virtual ~PreparedFrame() = default;
  size_t keypoints = 0;                                ///< reported in the per-frame results
  std::vector<std::pair<std::string, double>> counts;  ///< method-specific per-frame diagnostics (frames.csv count.*)
};

struct PairResult;

/// A method's own record of a pair for its optimise() step (micp: the pair's heading change), typed by
/// the method instead of looked up by name among the diagnostic counts.
struct PairPayload {
  virtual ~PairPayload() = default;
};

struct PairContext {
  size_t target_index = 0;  ///< earlier frame
  size_t source_index = 0;  ///< later frame
  uint64_t seed = 0;        ///< derived from the experiment seed and the pair, never from the thread
  const Intrinsics* intrinsics = nullptr;
  /// Where a method that refines from a guess should start (T_target_source). Set by the pairwise
  /// perturbation benchmark (perturbed ground truth); absent in sequence runs, where each method starts
  /// from its own prior (identity, constant velocity, its feature guess). Global methods ignore it.
  std::optional<Pose> initial_guess;
  /// For sequential() methods only: the previous pair's result (a constant-velocity prior); null for
  /// the first pair and for parallel methods, whose pairs run in no fixed order.
  const PairResult* previous = nullptr;
};

struct PairResult {
  /// Maps points of the source (later) frame into the target (earlier) frame: paper 002's M_10.
  Pose T_target_source = Pose::Identity();
  bool ok = false;      ///< the method produced an estimate (judged against ground truth separately)
  std::string failure;  ///< why not, when !ok
  int matches = 0;      ///< correspondences entering estimation
  int inliers = 0;      ///< correspondences the final estimate explains
  double fitness = std::numeric_limits<double>::quiet_NaN();  ///< inlier RMSE in metres
  std::vector<std::pair<std::string, double>> counts;         ///< method-specific diagnostics, e.g. raw matches
  StageTimes times;
  /// Optional: the 3D correspondences the estimate kept (source point, target point), so the harness can
  /// count how many are outliers under the ground-truth motion (pairs.csv gt_outliers); cleared after.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> correspondences;
  /// What optimise() needs of this pair beyond the transform (method-owned; null by default).
  std::shared_ptr<const PairPayload> payload;
};

/// What an optional global step sees once every pair ran: the prepared frames and the pair results in
/// order (pair k joins frames k and k + 1 of this list) and the chained world poses.
struct SequenceContext {
  std::vector<const PreparedFrame*> frames;
  std::vector<const PairResult*> pairs;
  std::vector<Pose> chained;  ///< world poses from chaining the pairs (failed pairs: no motion)
  uint64_t seed = 0;
  const Intrinsics* intrinsics = nullptr;
};

/// Revised world poses (one per frame of the context, the first identity) and what the step did.
struct GlobalResult {
  std::vector<Pose> poses;
  std::vector<std::pair<std::string, double>> counts;
  StageTimes times;
};

class RegistrationMethod {
 public:
  virtual ~RegistrationMethod() = default;

  /// Called once before a sequence's first frame, on one thread: load what the sequence's own files give
  /// (a landmark library), size per-sequence state. The default keeps nothing.
  virtual void begin_sequence(const SequenceInfo&) {}

  /// Per-frame step. Adds its stage times to `times`. Throws InputError / returns a frame with no
  /// features as it sees fit; the runner records either.
  virtual std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K,
                                                 StageTimes& times) const = 0;

  /// Per-pair step between consecutive prepared frames.
  virtual PairResult register_pair(const PreparedFrame& target, const PreparedFrame& source,
                                   const PairContext& ctx) const = 0;

  /// True if register_pair must see pairs in order on one thread.
  virtual bool sequential() const { return false; }

  /// Optional global step after all pairs (pose-graph optimisation, loop closure): nullopt keeps the
  /// chained poses. The runner reports the ATE of both. A method has a global step exactly when it
  /// overrides this (implements_global_step below); nothing else declares it.
  virtual std::optional<GlobalResult> optimise(const SequenceContext&) const { return std::nullopt; }
};

/// Whether method type M overrides optimise(): what the registry records, and what the plug-in ABI and the
/// subprocess protocol report as a global step (a method run as a subprocess then gets one worker process,
/// since its global step needs the state of every pair).
template <class M>
constexpr bool implements_global_step() {
  return !std::is_same_v<decltype(&M::optimise), decltype(&RegistrationMethod::optimise)>;
}

}  // namespace rgbd
