#pragma once
// The rgbd-bench subcommands: one file each under apps/cli/commands/. Each add_* registers its
// subcommand and options on the app and returns the action main() runs when that subcommand is parsed.
// Actions return the exit code (README, "Exit codes") and may throw: main() turns any exception into
// one line and a code.
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "harness/registry/registry.hpp"
#include "harness/runner/run_experiment.hpp"

namespace rgbd::cli {

/// Exit codes (README, "Exit codes").
enum ExitCode : int {
  kOk = 0,
  kInputOrConfig = 1,  ///< bad config, bad input, or the CI gate found a regression
  kSomeFailed = 2,     ///< it ran, but some runs, cells or files failed (see the results)
  kInternal = 3,       ///< an unexpected error (a bug): the message names it
};

/// What every subcommand shares: the data root (--data-root), the command line, the registry.
struct Context {
  std::string data_root_flag;
  std::string cache_flag;          ///< --cache: the cache folder (decoded frames, synthetic sequences)
  double cache_limit_mib = 16384;  ///< --cache-limit: the decoded frames' size limit
  bool no_cache = false;           ///< --no-cache: decode every frame, render synthetic data into the results
  std::string command_line;
  Registry registry;
  std::string data_root() const;  ///< --data-root, else $RGBD_BENCH_DATA, else ../shared/datasets
  /// --cache, else default_cache_folder() (harness/io/frame_cache.hpp); "" with --no-cache.
  std::string cache_folder() const;
  /// Flags every experiment run shares: command line, data root and the analysis layer's cell steps (map fusion).
  ExperimentFlags experiment_flags() const;
};

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// Parses the experiment file once; an empty `output` becomes results/<its name>, and its synthetic datasets
/// are generated under `output`/data, so the results folder is self-contained.
Experiment load_experiment_for(const std::string& experiment_path, std::string& output, const std::string& data_root);

Command add_generate(CLI::App& app, Context& ctx);
Command add_run(CLI::App& app, Context& ctx);
Command add_pairwise(CLI::App& app, Context& ctx);
Command add_methods(CLI::App& app, Context& ctx);
Command add_evaluate(CLI::App& app, Context& ctx);
Command add_check(CLI::App& app, Context& ctx);
Command add_mesh(CLI::App& app, Context& ctx);
Command add_leaderboard(CLI::App& app, Context& ctx);
Command add_compare(CLI::App& app, Context& ctx);
std::vector<Command> add_cluster(CLI::App& app, Context& ctx);  ///< plan, run-cell, merge, slurm
Command add_room_width(CLI::App& app, Context& ctx);
Command add_cloud_error(CLI::App& app, Context& ctx);
Command add_time_offset(CLI::App& app, Context& ctx);
Command add_realism(CLI::App& app, Context& ctx);
Command add_localise(CLI::App& app, Context& ctx);
Command add_report(CLI::App& app, Context& ctx);
Command add_schema(CLI::App& app, Context& ctx);
Command add_serve(CLI::App& app, Context& ctx);
Command add_agreement(CLI::App& app, Context& ctx);
Command add_floors(CLI::App& app, Context& ctx);
Command add_scale_table(CLI::App& app, Context& ctx);
Command add_claims(CLI::App& app, Context& ctx);

}  // namespace rgbd::cli
