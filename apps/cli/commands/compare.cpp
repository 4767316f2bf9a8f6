// rgbd-bench compare: two methods of a results folder on the same frame pairs.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/report/paired_compare.hpp"

#include <nlohmann/json.hpp>

namespace rgbd::cli {
namespace {
/// The experiment's seed from the folder's meta.json (1, the configs' default, if it has none).
uint64_t experiment_seed(const std::string& dir) {
  std::ifstream in(std::filesystem::path(dir) / "meta.json");
  if (!in) return 1;
  const auto meta = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return meta.is_object() && meta.contains("seed") && meta["seed"].is_number_unsigned() ? meta["seed"].get<uint64_t>()
                                                                                        : 1;
}
}  // namespace

Command add_compare(CLI::App& app, Context&) {
  struct Options {
    std::string dir, a, b, dataset;
    uint64_t seed = 0;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("compare",
                               "paired comparison of two methods on the same pairs: median difference "
                               "with its bootstrap interval, Wilcoxon signed-rank test");
  c->add_option("results", o->dir, "results folder")->required();
  c->add_option("method_a", o->a, "method label (runs.csv `method`)")->required();
  c->add_option("method_b", o->b, "method label")->required();
  c->add_option("--dataset", o->dataset, "only this dataset (default: every dataset both ran)");
  c->add_option("--seed", o->seed, "bootstrap seed (default: the experiment's seed, from meta.json)");
  return {c, [o] {
            namespace fs = std::filesystem;
            if (!fs::is_directory(o->dir)) throw InputError(o->dir + ": not a results folder");
            const uint64_t seed = o->seed ? o->seed : experiment_seed(o->dir);
            const auto cs = compare_methods(o->dir, o->a, o->b, o->dataset, seed);
            const std::string md = paired_markdown(o->a, o->b, cs);
            const fs::path out = fs::path(o->dir) / ("compare_" + o->a + "_vs_" + o->b + ".md");
            write_file_atomic(out.string(), md);
            std::cout << md << "wrote " << out.string() << "\n";
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
