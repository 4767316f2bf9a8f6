// rgbd-bench agreement: does a synthetic sequence rank methods as a second real recording does? The
// declared statistic, its joint block bootstrap and the decision rule (docs/realism-agreement.md), from a
// results folder's per-pair errors.
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/analysis/realism_agreement.hpp"
#include "apps/cli/command.hpp"
#include "harness/io/atomic_file.hpp"

namespace rgbd::cli {

Command add_agreement(CLI::App& app, Context&) {
  struct Options {
    AgreementInputs in;
    AgreementSetting setting;
    std::string out, note;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("agreement",
                               "rank agreement of a synthetic sequence with two real chunks (Kendall tau-b, "
                               "block bootstrap, decision): agreement.md");
  c->add_option("runs", o->in.runs_dir, "results folder with pairs.csv (or pairs.csv.gz)")->required();
  // Dataset names: one, a comma-separated list, or a prefix ending in '*' (a sequence at its stride offsets).
  c->add_option("--synthetic", o->in.synthetic, "the synthetic sequence's dataset names")->required();
  c->add_option("--synthetic-repeat", o->in.synthetic_repeat, "the same scene and path with another seed (optional)");
  c->add_option("--real-a", o->in.real_a, "a real chunk's dataset names")->required();
  c->add_option("--real-b", o->in.real_b, "a disjoint real chunk of the same sensor")->required();
  c->add_option("--block-s", o->setting.block_s, "bootstrap block length in seconds of target time")
      ->capture_default_str();
  c->add_option("--resamples", o->setting.resamples, "bootstrap resamples")->capture_default_str();
  c->add_option("--output", o->out, "where agreement.md goes (default: the results folder)");
  // A comparison that puts another sequence in a role (a second real recording as S) says so above its tables.
  c->add_option("--note", o->note, "a paragraph printed under the title (what the roles hold, when not their names)");
  return {c, [o] {
            const std::string md = agreement_report(o->in, o->setting);
            const std::string dir = o->out.empty() ? o->in.runs_dir : o->out;
            std::filesystem::create_directories(dir);
            const std::string note = o->note.empty() ? "" : o->note + "\n\n";
            write_file_atomic((std::filesystem::path(dir) / "agreement.md").string(),
                              "# Realism: ranking agreement\n\n" + note + md);
            std::cout << md << "wrote " << dir << "/agreement.md\n";
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
