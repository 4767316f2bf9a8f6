// rgbd-bench scale-table RESULTS: scripts/scale.sh's table (harness/report/scale_table.hpp), written to
// RESULTS/scale.md and printed.
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/report/scale_table.hpp"

namespace rgbd::cli {

Command add_scale_table(CLI::App& app, Context&) {
  auto dir = std::make_shared<std::string>();
  auto* c = app.add_subcommand("scale-table",
                               "wall time per phase and peak heap per method and sequence length, with each "
                               "column's growth exponent, from a scale run's runs.csv (writes scale.md)");
  c->add_option("results", *dir, "results folder of scripts/scale.sh")->required();
  return {c, [dir] {
            const std::string text =
                scale_table_markdown(read_csv((std::filesystem::path(*dir) / "runs.csv").string()));
            write_file_atomic((std::filesystem::path(*dir) / "scale.md").string(), text);
            std::cout << text;
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
