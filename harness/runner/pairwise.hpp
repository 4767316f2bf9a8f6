#pragma once
// The pairwise perturbation benchmark, in the style of libpointmatcher's evaluation
// (Pomerleau, Colas, Siegwart & Magnenat, Autonomous Robots 2013): fixed frame pairs drawn with the
// experiment seed, each method started from the ground-truth relative pose perturbed by a rotation of
// rot_deg about a random axis and a translation of trans_m in a random direction, `draws` times per pair
// and magnitude. Every method sees the same perturbed starts. Methods that do not refine from a guess
// (the feature-based ones, FPFH + RANSAC, FGR) ignore the start, which is the point of the comparison.
//
// Output in out_dir: pairwise.csv (one row per method x pair x magnitude x draw), pairwise_summary.csv
// and pairwise.md (per method and magnitude: success rate, 50/75/95% quantiles of the translation and
// rotation errors, median time). A failed estimate counts as an infinite error, so it moves the
// quantiles instead of vanishing from them.
#include <string>

#include "harness/registry/registry.hpp"
#include "harness/results/experiment.hpp"
#include "harness/runner/run_experiment.hpp"

namespace rgbd {

/// The perturbation applied to the ground truth: guess = Delta * T_gt, so that the start's error in the
/// harness's composition (E = estimate * truth^-1, docs/metrics.md) is Delta itself: a rotation of exactly
/// rot_deg and a translation of exactly trans_m, directions from `seed`.
Pose perturbation(double trans_m, double rot_deg, uint64_t seed);

/// Runs ex.pairwise (ConfigError if the experiment has none). Returns the number of failed estimates.
size_t run_pairwise(const Experiment& ex, const Registry& registry, const std::string& out_dir,
                    const ExperimentFlags& flags);

}  // namespace rgbd
