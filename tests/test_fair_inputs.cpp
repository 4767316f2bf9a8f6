// Fair inputs: what a method is given carries no ground truth, and its legitimate channels work.
//   - At compile time: RgbdFrame, SequenceInfo, PairContext and SequenceContext have no member that could
//     hold a pose of the truth (the negative-compilation test tests/compile_fail/ is the other half).
//   - At run time: begin_sequence() is called once per cell, before the first frame, with the calibration
//     and the dataset's landmark library; a method's typed pair payload reaches its optimise() step.
#include <atomic>
#include <type_traits>

#include <gtest/gtest.h>

#include "harness/io/dataset.hpp"
#include "harness/method/method.hpp"
#include "harness/runner/runner.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

// Detection idiom: does T have a member named gt_pose / groundtruth / truth / rgb_path?
template <class T, class = void>
struct has_gt_pose : std::false_type {};
template <class T>
struct has_gt_pose<T, std::void_t<decltype(std::declval<T>().gt_pose)>> : std::true_type {};
template <class T, class = void>
struct has_groundtruth : std::false_type {};
template <class T>
struct has_groundtruth<T, std::void_t<decltype(std::declval<T>().groundtruth)>> : std::true_type {};
template <class T, class = void>
struct has_truth : std::false_type {};
template <class T>
struct has_truth<T, std::void_t<decltype(std::declval<T>().truth)>> : std::true_type {};
template <class T, class = void>
struct has_rgb_path : std::false_type {};
template <class T>
struct has_rgb_path<T, std::void_t<decltype(std::declval<T>().rgb_path)>> : std::true_type {};

template <class T>
constexpr bool truth_free = !has_gt_pose<T>::value && !has_groundtruth<T>::value && !has_truth<T>::value;

static_assert(truth_free<RgbdFrame>, "the method-facing frame must not carry ground truth");
static_assert(!has_rgb_path<RgbdFrame>::value,
              "file paths are no side channel into a method (landmarks: SequenceInfo)");
static_assert(truth_free<SequenceInfo>, "what begin_sequence() gets must not carry ground truth");
static_assert(truth_free<PairContext>, "a pair's context must not carry ground truth");
static_assert(truth_free<SequenceContext>, "the global step's context must not carry ground truth");
// The detector works: the runner's own frame record does carry the truth.
static_assert(has_gt_pose<FrameSource>::value, "FrameSource keeps the truth, out of the methods' reach");

struct Heading : PairPayload {
  double value = 0;
};

/// Records what the harness hands it; its pair payload is the source index, summed in optimise().
struct Recorder : RegistrationMethod {
  mutable std::atomic<int> prepared_before_begin{0};
  int begun = 0;
  SequenceInfo info;
  mutable double payload_sum = -1;
  void begin_sequence(const SequenceInfo& s) override {
    ++begun;
    info = s;
  }
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame&, const Intrinsics&, StageTimes&) const override {
    if (begun == 0) ++prepared_before_begin;
    return std::make_unique<PreparedFrame>();
  }
  PairResult register_pair(const PreparedFrame&, const PreparedFrame&, const PairContext& ctx) const override {
    PairResult r;
    r.ok = true;
    auto h = std::make_shared<Heading>();
    h->value = double(ctx.source_index);
    r.payload = h;
    return r;
  }
  std::optional<GlobalResult> optimise(const SequenceContext& sc) const override {
    payload_sum = 0;
    for (const PairResult* p : sc.pairs) payload_sum += static_cast<const Heading&>(*p->payload).value;
    return std::nullopt;
  }
};

}  // namespace

TEST(FairInputs, BeginSequenceComesFirstWithCalibrationAndLandmarksAndPayloadsReachTheGlobalStep) {
  synth::SequenceConfig c;
  c.scene = "room-4x5";
  c.frames = 6;
  c.seed = 3;
  const Sequence seq = open_dataset(test::synthetic_sequence(c, "fair_inputs"));
  Recorder m;
  RunOptions opt;
  opt.threads = 2;
  run_cell(m, seq, opt);
  EXPECT_EQ(m.begun, 1);
  EXPECT_EQ(m.prepared_before_begin.load(), 0);
  EXPECT_EQ(m.info.frames, 6u);
  EXPECT_DOUBLE_EQ(m.info.intrinsics.fx, seq.intrinsics.fx);
  EXPECT_EQ(m.info.root, seq.root);
  // The generator writes the landmark library (paper 001's posters) beside the frames.
  EXPECT_NE(m.info.landmark_library.find("landmarks.txt"), std::string::npos);
  EXPECT_DOUBLE_EQ(m.payload_sum, 1 + 2 + 3 + 4 + 5);  // sources 1..5, typed, in order
}
