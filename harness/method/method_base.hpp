#pragma once
// What most methods share beyond the interface (harness/method/method.hpp):
//
//   MethodBase<Frame>               prepare() makes frames of type Frame, so the base casts the runner's
//                                   PreparedFrame once and register_frames() sees the method's own type.
//   ConfiguredMethod<Self, S, F>    a MethodBase<F> that runs with a plain Setting S: the default Setting, one
//                                   built in code (checked by Self::parameters()) or one built from a config's
//                                   text (ParamTable::build: each value parsed and checked once).
//
//   struct MyFrame : PreparedFrame { ... };
//   struct MySetting { double voxel = 0.02; };
//   class MyMethod final : public ConfiguredMethod<MyMethod, MySetting, MyFrame> {
//    public:
//     static constexpr const char* kKey = "my_method";  // and kSummary, kPaper
//     static const ParamTable<Setting>& parameters();
//     using ConfiguredMethod::ConfiguredMethod;
//     std::unique_ptr<PreparedFrame> prepare(const RgbdFrame&, const Intrinsics&, StageTimes&) const override;
//     PairResult register_frames(const Frame& target, const Frame& source, const PairContext&) const override;
//   };
#include <memory>
#include <utility>

#include "harness/method/method.hpp"
#include "harness/method/params.hpp"

namespace rgbd {

template <class FrameT>
class MethodBase : public RegistrationMethod {
 public:
  using Frame = FrameT;

  PairResult register_pair(const PreparedFrame& target, const PreparedFrame& source,
                           const PairContext& ctx) const final {
    return register_frames(frame_of(target), frame_of(source), ctx);
  }

  /// The per-pair step on this method's own frames (what its prepare() returned).
  virtual PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const = 0;

  /// One of this method's prepared frames, as its own type (optimise() sees them as PreparedFrame).
  static const Frame& frame_of(const PreparedFrame& frame) { return static_cast<const Frame&>(frame); }
};

template <class Self, class SettingT, class FrameT>
class ConfiguredMethod : public MethodBase<FrameT> {
 public:
  using Setting = SettingT;

  ConfiguredMethod() : ConfiguredMethod(Setting{}) {}
  /// A Setting built in code: its bounds and rules are checked (ConfigError names the parameter).
  explicit ConfiguredMethod(Setting setting) : setting_(Self::parameters().validated(std::move(setting))) {}
  /// A config's values by name: each parsed once into the Setting and checked once.
  explicit ConfiguredMethod(const RawParams& given) : setting_(Self::parameters().build(given)) {}

  const Setting& setting() const { return setting_; }

 protected:
  Setting setting_;
};

}  // namespace rgbd
