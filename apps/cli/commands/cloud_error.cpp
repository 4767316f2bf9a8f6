// rgbd-bench cloud-error: paper 004 sec. 7.2, every cloud point placed with the estimated vs true pose.
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/analysis/cloud_error.hpp"
#include "apps/cli/command.hpp"

namespace rgbd::cli {

Command add_cloud_error(CLI::App& app, Context& ctx) {
  struct Options {
    std::string dir;
    CloudErrorSetting setting;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand(
      "cloud-error", "paper 004 sec. 7.2: displacement of every cloud point between estimated and true placement");
  c->add_option("results", o->dir, "results folder with trajectories/ (experiments/paper004_sequences.yaml)")
      ->required();
  c->add_option("--pixel-stride", o->setting.pixel_stride, "every k-th pixel in both directions")
      ->capture_default_str();
  c->add_option("--max-depth", o->setting.max_depth, "drop depth beyond this (m)")->capture_default_str();
  return {c, [o, &ctx] {
            const size_t n = cloud_error_report(o->dir, ctx.data_root(), o->setting);
            std::cout << "cloud errors of " << n
                      << " run(s): " << (std::filesystem::path(o->dir) / "cloud_error.md").string() << "\n";
            return int(n ? kOk : kSomeFailed);
          }};
}

}  // namespace rgbd::cli
