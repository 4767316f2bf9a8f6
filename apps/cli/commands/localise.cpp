// rgbd-bench localise: paper 001 Tables I/II, robot positions from recognised landmarks, measured vs true.
// `micp` is built through the registry: with a results folder, from its config's micp entry (--method
// picks one by label), and --param overrides either way.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/analysis/landmark_localisation.hpp"
#include "apps/cli/command.hpp"
#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/results/experiment.hpp"
#include "harness/results/result_maps.hpp"

namespace rgbd::cli {

Command add_localise(CLI::App& app, Context& ctx) {
  struct Options {
    std::string dataset, out, csv, summary, name, method;
    std::vector<std::string> params;
    size_t places = 0;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("localise",
                               "paper 001 Tables I/II: robot positions from recognised landmarks, measured vs true");
  c->add_option("dataset", o->dataset,
                "synthetic dataset folder with landmarks.txt and ground truth, or a results folder with --dataset")
      ->required();
  c->add_option("--dataset", o->name, "the dataset of that name in the results folder's config.yaml");
  c->add_option("--method", o->method,
                "the micp entry (label) of the results folder's config whose parameters to use "
                "(default: the first micp entry)");
  c->add_option("--param", o->params, "NAME=VALUE micp parameter (repeatable; overrides the results folder's)");
  c->add_option("--places", o->places, "table rows: evenly spread localised frames (0: every frame)")
      ->capture_default_str();
  c->add_option("--output", o->out, "write the Markdown table here (default: standard output)");
  c->add_option("--csv", o->csv, "also write every frame's row (localised or not, error in m) to this CSV");
  c->add_option("--summary", o->summary,
                "also write the localised frames' count and mean error (m) to this one-row CSV");
  return {c, [o, &ctx] {
            namespace fs = std::filesystem;
            const std::string data_root = ctx.data_root();
            std::string dataset = o->dataset;
            std::map<std::string, std::string> params;
            if (!o->method.empty() && o->name.empty())
              throw ConfigError(
                  "localise --method picks a micp entry of a results folder: give the folder and --dataset NAME");
            if (!o->name.empty()) {
              const auto datasets = results_datasets(o->dataset, data_root);
              const auto found = datasets.find(o->name);
              if (found == datasets.end())
                throw InputError(o->dataset + ": no dataset '" + o->name + "' in its config.yaml");
              dataset = found->second.path;
              const auto ex = load_experiment((fs::path(o->dataset) / "config.yaml").string(), data_root,
                                              (fs::path(o->dataset) / "data").string());
              const auto m = std::find_if(ex.methods.begin(), ex.methods.end(), [&](const MethodSpec& s) {
                return s.key == "micp" && (o->method.empty() || s.label == o->method);
              });
              if (m != ex.methods.end())
                params = m->params;
              else if (!o->method.empty())
                throw ConfigError(o->dataset + ": no micp entry labelled '" + o->method + "'");
            }
            for (const auto& p : o->params) {
              const auto eq = p.find('=');
              if (eq == std::string::npos) throw ConfigError("--param '" + p + "': expected NAME=VALUE");
              params[p.substr(0, eq)] = p.substr(eq + 1);
            }
            const auto micp = make_localiser(ctx.registry, "micp", params);
            const auto rows = localise_frames(*micp, open_dataset(dataset));
            const std::string md = localisation_table(rows, o->places);
            if (o->out.empty())
              std::cout << md;
            else
              write_file_atomic(o->out, md);
            if (!o->csv.empty()) write_file_atomic(o->csv, localisation_csv(rows));
            if (!o->summary.empty())
              write_file_atomic(o->summary, localisation_summary_csv(summarise_localisation(rows)));
            return int(std::any_of(rows.begin(), rows.end(), [](const auto& r) { return r.calculated.has_value(); })
                           ? kOk
                           : kSomeFailed);
          }};
}

}  // namespace rgbd::cli
