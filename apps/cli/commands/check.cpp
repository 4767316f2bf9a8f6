// rgbd-bench check: the CI regression gate, a results folder against recorded expectations.
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/report/check.hpp"
#include "harness/results/results_schema.hpp"

namespace rgbd::cli {

Command add_check(CLI::App& app, Context&) {
  struct Options {
    std::string results, expectations;
    bool update = false;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("check", "CI gate: compare a results folder with recorded expectations");
  c->add_option("results", o->results, "results folder (runs.csv)")->required();
  c->add_option("expectations", o->expectations, "expectations YAML (results/baseline/*.yaml)")->required();
  c->add_flag("--update", o->update, "rewrite the expectations from these results (deliberately)");
  return {c, [o] {
            if (const auto why = results_schema_problem(o->results); !why.empty()) throw InputError(why);
            if (o->update) {
              update_expectations(o->results, o->expectations);
              std::cout << "recorded " << o->expectations << " from " << o->results << "\n";
              return int(kOk);
            }
            const auto outcome = check_results(o->results, o->expectations);
            write_file_atomic((std::filesystem::path(o->results) / "check.md").string(),
                              "# CI gate: " + o->results + " vs " + o->expectations + "\n\n" + outcome.table);
            std::cout << outcome.table << "\n"
                      << (outcome.failures ? "REGRESSION: " : "gate passed: ") << outcome.failures
                      << " failing check(s)\n";
            return int(outcome.failures ? kInputOrConfig : kOk);
          }};
}

}  // namespace rgbd::cli
