// rgbd-bench time-offset: diagnostic, accuracy against the ground truth's clock offset (TUM --offset).
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/analysis/time_offset.hpp"
#include "apps/cli/command.hpp"

namespace rgbd::cli {

Command add_time_offset(CLI::App& app, Context& ctx) {
  struct Options {
    std::string dir;
    TimeOffsetSetting setting;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand(
      "time-offset", "diagnostic: ATE and pair success against the ground truth's clock offset (TUM --offset)");
  c->add_option("results", o->dir, "results folder with trajectories/")->required();
  c->add_option("--from", o->setting.from, "first offset (s)")->capture_default_str();
  c->add_option("--to", o->setting.to, "last offset (s)")->capture_default_str();
  c->add_option("--step", o->setting.step, "step (s)")->capture_default_str();
  return {c, [o, &ctx] {
            const size_t n = time_offset_report(o->dir, ctx.data_root(), o->setting);
            std::cout << "time offsets of " << n
                      << " run(s): " << (std::filesystem::path(o->dir) / "time_offset.md").string() << "\n";
            return int(n ? kOk : kSomeFailed);
          }};
}

}  // namespace rgbd::cli
