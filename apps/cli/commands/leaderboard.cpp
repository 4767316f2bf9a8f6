// rgbd-bench leaderboard: the methods of a results folder, best ATE first (the main job's last step).
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/report/leaderboard.hpp"
#include "harness/results/results_schema.hpp"

namespace rgbd::cli {

Command add_leaderboard(CLI::App& app, Context&) {
  auto dir = std::make_shared<std::string>();
  auto* c = app.add_subcommand("leaderboard",
                               "one line per method of a results folder, sorted by ATE: ATE, pairs "
                               "within bounds, frames/s per thread count, speedup");
  c->add_option("results", *dir, "results folder")->required();
  return {c, [dir] {
            namespace fs = std::filesystem;
            const fs::path runs = fs::path(*dir) / "runs.csv";
            if (!fs::exists(runs)) throw InputError(*dir + ": no runs.csv (not a results folder of `run`)");
            if (const auto why = results_schema_problem(*dir); !why.empty()) throw InputError(why);
            std::cout << format_leaderboard(leaderboard(read_csv(runs.string())));
            const fs::path report = fs::path(*dir) / "report.md";
            if (fs::exists(report)) std::cout << "report: " << report.string() << "\n";
            const fs::path page = fs::path(*dir) / "report.html";
            if (fs::exists(page)) std::cout << "page: " << page.string() << "\n";
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
