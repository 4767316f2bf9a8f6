// rgbd-bench plan / run-cell / merge / slurm: the same experiment, cell by cell (Slurm job arrays).
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/results/experiment.hpp"
#include "harness/runner/cluster.hpp"

namespace rgbd::cli {
namespace {

struct Options {
  std::string experiment, out, partition, time, profile;
  int threads = 0;
  size_t cell = 0;
  bool submit = false, quiet = false, json = false;
};

CLI::App* cluster_command(CLI::App& app, const std::string& name, const std::string& help, Options& o) {
  auto* c = app.add_subcommand(name, help);
  c->add_option("experiment", o.experiment, "experiment YAML")->required();
  c->add_option("--output", o.out, "results folder (default: results/<experiment name>)");
  c->add_option("--threads", o.threads, "override the config's thread counts with this one");
  c->add_option("--profile", o.profile, "apply this entry of the experiment's profiles: section, as run does");
  return c;
}

}  // namespace

std::vector<Command> add_cluster(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<Options>();
  auto* plan = cluster_command(app, "plan", "list an experiment's cells: index, id, finished / failed / missing", *o);
  plan->add_flag("--json", o->json,
                 "the experiment's expansion as JSON (datasets with their splits, methods, threads, cells); "
                 "touches no results folder");
  auto* cell = cluster_command(app, "run-cell",
                               "run one cell of an experiment (its index in `plan`) into the results folder", *o);
  cell->add_option("--cell", o->cell, "cell index")->required();
  cell->add_flag("--quiet", o->quiet, "no progress bar");
  auto* merge =
      cluster_command(app, "merge", "build the tables and report from the cells present; names the missing ones", *o);
  auto* slurm =
      cluster_command(app, "slurm", "write an sbatch job array of the missing cells and a dependent merge job", *o);
  slurm->add_option("--partition", o->partition, "Slurm partition (default: the cluster's)");
  slurm->add_option("--time", o->time, "sbatch --time per task (default: from cell_timeout_s)");
  slurm->add_flag("--submit", o->submit, "submit both jobs with sbatch");

  // Synthetic data is generated inside the results folder, never into a cache another node may not see.
  auto setup = [o, &ctx] {
    auto ex = load_experiment_for(o->experiment, o->out, ctx.data_root());
    if (!o->profile.empty()) apply_profile(ex, o->profile);
    ExperimentFlags flags = ctx.experiment_flags();
    flags.cache_folder.clear();
    if (o->threads > 0) flags.threads = o->threads;
    flags.progress = !o->quiet;
    return std::make_pair(std::move(ex), std::move(flags));
  };
  return {
      {plan,
       [o, setup] {
         const auto [ex, flags] = setup();
         if (o->json) {
           std::cout << plan_description(ex, flags).dump(1) << "\n";
           return int(kOk);
         }
         for (const auto& s : cell_states(ex, o->out, flags))
           std::cout << s.cell.index << "\t" << s.cell.id() << "\t" << cell_state_name(s.state) << "\n";
         return int(kOk);
       }},
      {cell,
       [o, setup, &ctx] {
         const auto [ex, flags] = setup();
         return int(run_one_cell(ex, ctx.registry, o->out, o->cell, flags) ? kOk : kSomeFailed);
       }},
      {merge,
       [o, setup] {
         const auto [ex, flags] = setup();
         const auto m = merge_cells(ex, o->out, flags);
         std::cout << "merged " << o->out << ": " << m.finished << " finished, " << m.failed << " failed, "
                   << m.missing.size() << " missing cell(s)\n";
         for (const auto& c : m.missing) std::cout << "missing: " << c.index << "\t" << c.id() << "\n";
         return int(m.missing.empty() && !m.failed ? kOk : kSomeFailed);
       }},
      {slurm,
       [o, setup] {
         const auto [ex, flags] = setup();
         const SlurmOptions so{o->experiment, o->profile, o->partition, o->time, o->submit};
         const auto job = write_slurm_job(ex, o->out, so, flags);
         std::cout << "wrote " << job.array_script << " (" << job.tasks.size() << " task(s)) and " << job.merge_script
                   << "\n";
         if (o->submit)
           std::cout << "submitted: cells " << (job.array_job_id.empty() ? "(none missing)" : job.array_job_id)
                     << ", merge " << job.merge_job_id << "\n";
         else
           std::cout << "submit with: sbatch " << job.array_script << " (then sbatch --dependency=afterany:JOB "
                     << job.merge_script << ")\n";
         return int(kOk);
       }},
  };
}

}  // namespace rgbd::cli
