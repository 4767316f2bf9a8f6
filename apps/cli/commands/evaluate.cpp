// rgbd-bench evaluate: ATE and RPE of any TUM trajectory, printed as the TUM scripts print them.
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/metrics/evaluate.hpp"

namespace rgbd::cli {

Command add_evaluate(CLI::App& app, Context&) {
  auto files = std::make_shared<std::pair<std::string, std::string>>();
  auto* c =
      app.add_subcommand("evaluate", "ATE and RPE (1 frame, 1 s) of a TUM trajectory, as the TUM scripts print them");
  c->add_option("groundtruth", files->first, "ground-truth trajectory (TUM format)")->required();
  c->add_option("estimate", files->second, "estimated trajectory (TUM format)")->required();
  return {c, [files] {
            std::cout << evaluate_files(files->first, files->second);
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
