// rgbd-bench report: report.md and the plots of a results folder.
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/core/error.hpp"
#include "harness/report/plots.hpp"
#include "harness/report/report.hpp"
#include "harness/results/results_schema.hpp"
#include "harness/results/results_summary.hpp"

namespace rgbd::cli {

Command add_report(CLI::App& app, Context& ctx) {
  struct Options {
    std::string dir;
    bool no_plots = false;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("report", "rebuild report.md of a results folder");
  c->add_option("results", o->dir, "results folder")->required();
  c->add_flag("--no-plots", o->no_plots, "only report.md: skip the plots (plots/*.png, *.svg)");
  return {c, [o, &ctx] {
            namespace fs = std::filesystem;
            if (!fs::is_directory(o->dir)) throw InputError(o->dir + ": not a results folder");
            if (const auto why = results_schema_problem(o->dir); !why.empty()) throw InputError(why);
            write_results_summary(o->dir);  // the plots read the speedups from it
            if (!o->no_plots) {
              const auto plots = draw_plots(o->dir, ctx.data_root());
              if (plots.ok) std::cout << "plots: " << plots.files.size() << " in " << (fs::path(o->dir) / "plots").string() << "\n";
              else std::cerr << "warning: plots not drawn: " << plots.message << "\n";
            }
            if (!fs::exists(fs::path(o->dir) / "runs.csv")) {
              std::cout << "no runs.csv (a pairwise results folder): plots only\n";
              return int(kOk);
            }
            write_report(o->dir);
            std::cout << "wrote " << (fs::path(o->dir) / "report.md").string() << "\n";
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
