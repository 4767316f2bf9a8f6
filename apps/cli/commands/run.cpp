// rgbd-bench run: an experiment config, or one method on one dataset (an ad-hoc experiment).
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/core/error.hpp"
#include "harness/method/method_key.hpp"
#include "harness/results/experiment.hpp"

namespace rgbd::cli {

Command add_run(CLI::App& app, Context& ctx) {
  struct Options {
    std::string experiment, out, method, dataset, frames, profile;
    std::vector<std::string> params;
    int threads = 0;
    size_t stride = 1;
    uint64_t seed = 1;
    bool quiet = false, force = false, isolate = false;
    double cell_timeout = -1;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("run", "run an experiment config, or one method on one dataset");
  c->add_option("experiment", o->experiment, "experiment YAML (experiments/*.yaml)");
  c->add_option("--output", o->out, "results folder (default: results/<experiment name>)");
  c->add_option("--threads", o->threads, "override the config's thread counts with this one");
  c->add_option("--method", o->method, "registry key (instead of an experiment)");
  c->add_option("--param", o->params, "NAME=VALUE method parameter (repeatable)");
  c->add_option("--dataset", o->dataset, "dataset folder (TUM, Redwood or 7-Scenes layout)");
  c->add_option("--stride", o->stride, "use every K-th frame")->capture_default_str();
  c->add_option("--frames", o->frames, "frame range A:B");
  c->add_option("--seed", o->seed, "seed (with --method)")->capture_default_str();
  c->add_flag("--quiet", o->quiet, "no progress bar");
  c->add_option("--profile", o->profile,
                "apply this entry of the experiment's profiles: section (fewer datasets, frames, repeats)");
  c->add_flag_callback(
      "--quick", [o] { o->profile = "quick"; }, "the same as --profile quick");
  c->add_option("--cell-timeout", o->cell_timeout,
                "wall-time limit per cell in seconds (0: none; default: the config's cell_timeout_s)");
  c->add_flag("--isolate", o->isolate,
              "run every plug-in method (plugin:PATH.so) in a child process through the subprocess protocol, so "
              "that a crash fails only its pairs");
  c->add_flag("--force", o->force, "run every cell again, discarding those an interrupted earlier run finished");
  return {c, [o, &ctx] {
            if (o->experiment.empty() == o->method.empty())
              throw ConfigError("run: give an experiment YAML, or --method with --dataset");
            if (o->method.rfind(kPluginPrefix, 0) == 0)  // one spelling of a library in keys and results
              o->method = plugin_key(o->method.substr(std::string(kPluginPrefix).size()));
            if (!o->method.empty() && o->dataset.empty()) throw ConfigError("run --method: --dataset is required");
            std::string out = o->out;
            auto ex = o->method.empty()
                          ? load_experiment_for(o->experiment, out, ctx.data_root())
                          : single_run_experiment({o->method, o->dataset, o->frames, o->params, o->stride, o->seed});
            if (out.empty()) out = (std::filesystem::path("results") / ex.name).string();
            if (!o->profile.empty()) apply_profile(ex, o->profile);
            if (o->isolate)
              for (auto& m : ex.methods)
                if (m.key.rfind(kPluginPrefix, 0) == 0)
                  m.key = isolated_plugin_key(m.key.substr(std::string(kPluginPrefix).size()));
            ExperimentFlags flags = ctx.experiment_flags();
            if (o->threads > 0) flags.threads = o->threads;
            flags.progress = !o->quiet;
            flags.force = o->force;
            if (o->cell_timeout >= 0) flags.cell_timeout_s = o->cell_timeout;
            const size_t failed = run_experiment(ex, ctx.registry, out, flags);
            std::cout << "results: " << out << " (report.md, runs.csv, pairs.csv, trajectories/)";
            if (failed) std::cout << "; " << failed << " run(s) failed, see report.md";
            std::cout << "\n";
            return int(failed ? kSomeFailed : kOk);
          }};
}

}  // namespace rgbd::cli
