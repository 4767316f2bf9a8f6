#pragma once
// Where a local (refine-from-a-guess) baseline starts: the benchmark's initial guess when it gives one
// (pairwise perturbation benchmark), else the method's prior: identity, or constant velocity (the
// previous pair's motion, available to sequential methods only; identity after a failed pair).
#include <string>
#include <utility>
#include <vector>

#include "harness/method/method.hpp"
#include "harness/method/params.hpp"

namespace rgbd::baselines {

enum class Prior { Identity, ConstantVelocity };

inline Pose starting_pose(const PairContext& ctx, Prior prior) {
  if (ctx.initial_guess) return *ctx.initial_guess;
  if (prior == Prior::ConstantVelocity && ctx.previous && ctx.previous->ok) return ctx.previous->T_target_source;
  return Pose::Identity();
}

/// The `prior` parameter every local baseline declares.
template <class Setting>
ParamTable<Setting>& add_prior(ParamTable<Setting>& table) {
  return table.choice("prior", RGBD_FIELD(prior),
                      {{"identity", Prior::Identity}, {"constant_velocity", Prior::ConstantVelocity}},
                      "start of the local search between consecutive frames: identity, or constant_velocity (the "
                      "previous pair's motion; makes the method sequential)",
                      tuned::kDesign);
}

}  // namespace rgbd::baselines
