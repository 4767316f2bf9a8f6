// Fair inputs, negative compilation: a method that would need ground truth to pass. Its registration
// step returns the true relative motion, which it could only have read from its frames; built with
// READ_TRUTH=1 (CTest fair_inputs.method_reading_truth_does_not_compile) it must not compile, because
// RgbdFrame carries sensor data only. Without READ_TRUTH it is the same method reading only the stamp
// and must compile (the control, fair_inputs.the_same_method_reading_sensor_data_compiles), so the test
// proves the missing member, not a broken file.
#include <memory>

#include "harness/method/method.hpp"

namespace {

struct Cheater : rgbd::RegistrationMethod {
  struct Frame : rgbd::PreparedFrame {
    rgbd::Pose pose = rgbd::Pose::Identity();
  };
  std::unique_ptr<rgbd::PreparedFrame> prepare(const rgbd::RgbdFrame& frame, const rgbd::Intrinsics&,
                                               rgbd::StageTimes&) const override {
    auto out = std::make_unique<Frame>();
#if READ_TRUTH
    out->pose = *frame.gt_pose;  // what a method must never be able to do
#else
    out->pose.translation().x() = frame.stamp;
#endif
    return out;
  }
  rgbd::PairResult register_pair(const rgbd::PreparedFrame& t, const rgbd::PreparedFrame& s,
                                 const rgbd::PairContext&) const override {
    rgbd::PairResult r;
    r.T_target_source = static_cast<const Frame&>(t).pose.inverse() * static_cast<const Frame&>(s).pose;
    r.ok = true;
    return r;
  }
};

}  // namespace

std::unique_ptr<rgbd::RegistrationMethod> make_cheater() { return std::make_unique<Cheater>(); }
