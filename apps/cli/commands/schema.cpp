// rgbd-bench schema: the declared columns of runs.csv, pairs.csv and frames.csv (results/SCHEMA.md).
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "apps/cli/command.hpp"
#include "harness/results/results_schema.hpp"

namespace rgbd::cli {

Command add_schema(CLI::App& app, Context&) {
  auto json = std::make_shared<bool>(false);
  auto* c = app.add_subcommand("schema",
                               "the results contract: every column of runs.csv, pairs.csv and frames.csv "
                               "(type, unit, definition, deterministic or measured, who fills it)");
  c->add_flag("--json", *json, "as JSON, for scripts (default: the Markdown of results/SCHEMA.md)");
  return {c, [json] {
            if (*json)
              std::cout << schema_json().dump(1) << "\n";
            else
              std::cout << schema_markdown();
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
