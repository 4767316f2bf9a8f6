// rgbd-bench: the command line (DESIGN.md, "The command line, as users will type it"). main() only
// dispatches: each subcommand is one file in apps/cli/commands/.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "algorithms/methods.hpp"
#include "apps/analysis/map_fusion.hpp"
#include "apps/cli/command.hpp"
#include "harness/core/eigen_kernels.hpp"
#include "harness/core/error.hpp"
#include "harness/io/data_root.hpp"
#include "harness/io/frame_cache.hpp"
#include "harness/report/report.hpp"
#include "harness/results/experiment.hpp"

namespace rgbd::cli {

std::string Context::data_root() const { return resolve_data_root(data_root_flag); }

std::string Context::cache_folder() const {
  return no_cache ? "" : cache_flag.empty() ? default_cache_folder() : cache_flag;
}

namespace {

/// The cell steps this program can run (the fused map of apps/analysis), for every experiment command.
const CellStepRegistry& analysis_steps() {
  static const CellStepRegistry steps = [] {
    CellStepRegistry s;
    register_analysis_steps(s);
    return s;
  }();
  return steps;
}

}  // namespace

ExperimentFlags Context::experiment_flags() const {
  ExperimentFlags flags;
  flags.command_line = command_line;
  flags.data_root = data_root();
  flags.steps = &analysis_steps();
  flags.report = write_run_report;  // after the runner's tables
  flags.cache_folder = cache_folder();
  if (!flags.cache_folder.empty())
    flags.frame_cache = std::make_shared<FrameCache>((std::filesystem::path(flags.cache_folder) / "frames").string(),
                                                     uint64_t(cache_limit_mib * 1024 * 1024));
  return flags;
}

Experiment load_experiment_for(const std::string& experiment_path, std::string& output, const std::string& data_root) {
  Experiment ex = load_experiment(experiment_path, data_root, "");
  if (output.empty()) output = (std::filesystem::path("results") / ex.name).string();
  place_synthetic_data(ex, (std::filesystem::path(output) / "data").string());
  return ex;
}

}  // namespace rgbd::cli

int main(int argc, char** argv) {
  // libgomp's idle workers spin after a parallel region by default; on a machine with few cores a spinning
  // worker left by a parallel run slows the next serial run, which would inflate every speedup. The policy is
  // read when libgomp loads, before main, so the program re-executes itself once with OMP_WAIT_POLICY=PASSIVE
  // unless the user chose a policy.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    ::setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    ::execv("/proc/self/exe", argv);  // only returns on failure: then carry on with the default policy
  }
  rgbd::pin_eigen_cache_sizes();  // Eigen's product blocking by fixed sizes, not this CPU's (core/eigen_kernels.hpp)
  using namespace rgbd::cli;
  CLI::App app{"rgbd-bench: reproducible benchmarking of RGB-D registration and reconstruction methods"};
  app.require_subcommand(1);
  Context ctx;
  app.add_option("--data-root", ctx.data_root_flag,
                 "folder of the shared real datasets (default: $RGBD_BENCH_DATA, else ../shared/datasets)");
  app.add_option("--cache", ctx.cache_flag,
                 "cache folder: decoded frames (frames/) and synthetic sequences (synthetic/), shared by runs "
                 "(default: $RGBD_BENCH_CACHE, else $XDG_CACHE_HOME/rgbd-bench, else ~/.cache/rgbd-bench)");
  app.add_option("--cache-limit", ctx.cache_limit_mib, "size limit of the cached decoded frames in MiB (default 16384)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--no-cache", ctx.no_cache, "decode every frame and render synthetic sequences into the results folder");
  for (int i = 0; i < argc; ++i) ctx.command_line += (i ? " " : "") + std::string(argv[i]);

  std::vector<Command> commands = {add_generate(app, ctx),    add_run(app, ctx),         add_pairwise(app, ctx),
                                   add_methods(app, ctx),     add_evaluate(app, ctx),    add_check(app, ctx),
                                   add_mesh(app, ctx),        add_room_width(app, ctx),  add_cloud_error(app, ctx),
                                   add_time_offset(app, ctx), add_localise(app, ctx),    add_report(app, ctx),
                                   add_leaderboard(app, ctx), add_compare(app, ctx),     add_realism(app, ctx),
                                   add_schema(app, ctx),      add_serve(app, ctx),       add_agreement(app, ctx),
                                   add_floors(app, ctx),      add_scale_table(app, ctx), add_claims(app, ctx)};
  for (auto& c : add_cluster(app, ctx)) commands.push_back(std::move(c));
  CLI11_PARSE(app, argc, argv);

  try {
    rgbd::register_builtin_methods(ctx.registry);
    for (const auto& c : commands)
      if (c.app->parsed()) return c.run();
    std::cerr << "error: no subcommand ran\n";
    return kInternal;
  } catch (const rgbd::ConfigError& e) {
    std::cerr << "config error: " << e.what() << "\n";
    return kInputOrConfig;
  } catch (const rgbd::InputError& e) {
    std::cerr << "input error: " << e.what() << "\n";
    return kInputOrConfig;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "file error: " << e.what() << " (is the folder writable and the disk not full?)\n";
    return kInputOrConfig;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return kInternal;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kInternal;
  } catch (...) {
    std::cerr << "internal error: an unknown exception\n";
    return kInternal;
  }
}
