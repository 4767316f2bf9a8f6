// rgbd-bench floors: the error floors a realism tuning compares (apps/analysis/realism_floors.hpp), as JSON
// for the script that applies the tuning's rule (scripts/kinect_effects_tuning.py).
#include <iostream>
#include <memory>

#include "apps/analysis/realism_floors.hpp"
#include "apps/cli/command.hpp"
#include "harness/core/error.hpp"

namespace rgbd::cli {
namespace {

/// NAME=VALUE, ConfigError naming the option otherwise.
std::pair<std::string, std::string> named(const std::string& text, const char* option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw ConfigError(std::string(option) + " '" + text + "': expected NAME=LIST");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

}  // namespace

Command add_floors(CLI::App& app, Context&) {
  struct Options {
    std::string runs;
    std::vector<std::string> sequences, kinds;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("floors",
                               "median per-pair rotation error per method and sequence, and each kind's "
                               "floor (the mean of its methods' medians), as JSON");
  c->add_option("runs", o->runs, "results folder with pairs.csv (or pairs.csv.gz)")->required();
  c->add_option("--sequence", o->sequences,
                "NAME=DATASETS: a sequence's dataset names (comma-separated, '*' ends a prefix), repeatable")
      ->required();
  c->add_option("--kind", o->kinds, "NAME=METHOD,METHOD: the methods a floor averages, repeatable")->required();
  return {c, [o] {
            std::vector<FloorSequence> sequences;
            for (const auto& s : o->sequences) {
              const auto [name, datasets] = named(s, "--sequence");
              sequences.push_back({name, datasets});
            }
            std::vector<FloorKind> kinds;
            for (const auto& k : o->kinds) {
              const auto [name, list] = named(k, "--kind");
              FloorKind kind{name, {}};
              for (size_t a = 0; a <= list.size();) {
                const size_t b = std::min(list.find(',', a), list.size());
                if (b > a) kind.methods.push_back(list.substr(a, b - a));
                a = b + 1;
              }
              kinds.push_back(std::move(kind));
            }
            std::cout << error_floors(o->runs, sequences, kinds).dump(1) << "\n";
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
