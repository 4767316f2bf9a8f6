#pragma once
// Where a local (refine-from-a-guess) baseline starts: the benchmark's initial guess when it gives one
// (pairwise perturbation benchmark), else the method's prior: identity, or constant velocity (the
// previous pair's motion, available to sequential methods only; identity after a failed pair).
#include <string>

#include "harness/method/method.hpp"
#include "harness/method/params.hpp"

namespace rgbd::baselines {

inline Pose starting_pose(const PairContext& ctx, const std::string& prior) {
  if (ctx.initial_guess) return *ctx.initial_guess;
  if (prior == "constant_velocity" && ctx.previous && ctx.previous->ok) return ctx.previous->T_target_source;
  return Pose::Identity();
}

inline ParamSpec prior_spec() {
  return {"prior", ParamSpec::Type::String, "identity",
          "start of the local search between consecutive frames: identity, or constant_velocity (the previous "
          "pair's motion; makes the method sequential)", {"identity", "constant_velocity"}};
}

}  // namespace rgbd::baselines
