// rgbd-bench pairwise: the pairwise perturbation benchmark of an experiment's `pairwise:` section.
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/results/experiment.hpp"
#include "harness/runner/pairwise.hpp"

namespace rgbd::cli {

Command add_pairwise(CLI::App& app, Context& ctx) {
  struct Options {
    std::string experiment, out, profile;
    int threads = 0;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("pairwise", "pairwise perturbation benchmark: an experiment with a 'pairwise' section");
  c->add_option("experiment", o->experiment, "experiment YAML (experiments/pairwise_*.yaml)")->required();
  c->add_option("--output", o->out, "results folder (default: results/<experiment name>)");
  c->add_option("--threads", o->threads, "threads (default: the config's largest)");
  c->add_option("--profile", o->profile, "apply this entry of the experiment's profiles: section");
  c->add_flag_callback(
      "--quick", [o] { o->profile = "quick"; }, "the same as --profile quick");
  return {c, [o, &ctx] {
            std::string out = o->out;
            auto ex = load_experiment_for(o->experiment, out, ctx.data_root());
            if (!o->profile.empty()) apply_profile(ex, o->profile);
            ExperimentFlags flags = ctx.experiment_flags();
            if (o->threads > 0) flags.threads = o->threads;
            const size_t failed = run_pairwise(ex, ctx.registry, out, flags);
            std::cout << "results: " << out << " (pairwise.md, pairwise.csv, pairwise_summary.csv); " << failed
                      << " estimate(s) failed\n";
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
