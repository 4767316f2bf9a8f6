#include "harness/runner/cluster.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/command.hpp"
#include "harness/results/splits.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

/// Output of a command (standard error too) and its exit status (sbatch's job id, or why it refused).
std::pair<int, std::string> run_with_stderr(const std::string& command) {
  const CommandOutput r = run_command(command + " 2>&1");
  return {r.status, r.status == -1 && r.out.empty() ? "cannot start: " + command : r.out};
}

/// sbatch --time from the per-cell timeout: the limit plus the setup around the cell, in whole minutes.
std::string time_limit_for(const Experiment& ex, const SlurmOptions& o) {
  if (!o.time_limit.empty()) return o.time_limit;
  if (ex.cell_timeout_s <= 0) return "";
  return std::to_string(int(ex.cell_timeout_s / 60.0) + 5);
}

}  // namespace

nlohmann::json plan_description(const Experiment& ex, const ExperimentFlags& flags) {
  nlohmann::json datasets = nlohmann::json::array(), methods = nlohmann::json::array(), cells = nlohmann::json::array();
  for (const auto& d : ex.datasets) {
    const bool to_end = d.options.last == static_cast<size_t>(-1);
    datasets.push_back({{"name", d.name},
                        {"path", d.path},
                        {"synthetic", bool(d.synthetic)},
                        {"first", d.options.first},
                        {"last", to_end ? nlohmann::json(nullptr) : nlohmann::json(d.options.last)},
                        {"stride", d.options.stride},
                        {"split", dataset_split(d)}});
  }
  for (const auto& m : ex.methods) {
    nlohmann::json sweep =
        m.sweep.parameter.empty()
            ? nlohmann::json(nullptr)
            : nlohmann::json{{"of", m.sweep.of}, {"parameter", m.sweep.parameter}, {"value", m.sweep.value}};
    methods.push_back({{"label", m.label}, {"key", m.key}, {"params", m.params}, {"sweep", sweep}});
  }
  const auto threads = effective_threads(ex, flags);
  for (const auto& c : plan_cells(ex, threads))
    cells.push_back({{"index", c.index},
                     {"id", c.id()},
                     {"method", c.key.method},
                     {"dataset", c.key.dataset},
                     {"threads", c.key.threads},
                     {"repeat", c.key.repeat},
                     {"split", c.key.split}});
  nlohmann::json profiles = nlohmann::json::array();
  for (const auto& [name, _] : ex.profiles) profiles.push_back(name);
  return {{"name", ex.name},
          {"origin", ex.origin},
          {"seed", ex.seed},
          {"repeats", ex.repeats},
          {"threads", threads},
          {"cell_timeout_s", ex.cell_timeout_s},
          {"success",
           {{"max_trans_cm", ex.success.max_trans_cm},
            {"max_rot_deg", ex.success.max_rot_deg},
            {"outlier_cm", ex.success.outlier_cm}}},
          {"pairwise", bool(ex.pairwise)},
          {"profiles", profiles},
          {"datasets", datasets},
          {"methods", methods},
          {"cells", cells}};
}

std::vector<CellStatus> cell_states(const Experiment& ex, const std::string& out_dir, const ExperimentFlags& flags) {
  ExperimentFlags quiet = flags;
  quiet.force = false;
  const ResultsFolder folder(out_dir, prepare_results_folder(ex, out_dir, quiet, false), /*write_tables=*/false);
  const CellSteps steps = make_cell_steps(ex, flags.steps);
  std::vector<CellStatus> states;
  for (const auto& c : plan_cells(ex, effective_threads(ex, flags)))
    states.push_back({c, folder.record_state(c.key, step_outputs(steps, c.key))});
  return states;
}

bool run_one_cell(const Experiment& ex, const Registry& registry, const std::string& out_dir, size_t index,
                  const ExperimentFlags& flags) {
  const auto plan = plan_cells(ex, effective_threads(ex, flags));
  if (index >= plan.size())
    throw ConfigError("run-cell --cell " + std::to_string(index) + ": the plan of " + ex.name + " has " +
                      std::to_string(plan.size()) + " cells (0.." + std::to_string(plan.size() - 1) + ")");
  const PlannedCell& c = plan[index];
  auto method = registry.create(ex.methods[c.method].key, ex.methods[c.method].params);
  const CellSteps steps = make_cell_steps(ex, flags.steps);  // a bad step section fails before the folder is touched
  ExperimentFlags no_force = flags;
  no_force.force = false;  // --force would wipe the other tasks' cells
  const std::string revision = prepare_results_folder(ex, out_dir, no_force, false);
  ResultsFolder results(out_dir, revision, /*write_tables=*/false);
  Sequence seq;
  const std::string failure = open_experiment_dataset(ex, ex.datasets[c.dataset], flags, seq);
  std::cerr << "cell " << index << " (" << c.id() << ")\n";
  return run_planned_cell(ex, c, *method, seq, failure, flags, steps, results,
                          frame_window(registry, ex.methods[c.method].key, *method));
}

MergeOutcome merge_cells(const Experiment& ex, const std::string& out_dir, const ExperimentFlags& flags) {
  ExperimentFlags no_force = flags;
  no_force.force = false;
  // Tables once at the end: rewriting them after each of hundreds of restored cells would be quadratic.
  ResultsFolder results(out_dir, prepare_results_folder(ex, out_dir, no_force, true), /*write_tables=*/false);
  const CellSteps steps = make_cell_steps(ex, flags.steps);
  MergeOutcome outcome;
  for (const auto& c : plan_cells(ex, effective_threads(ex, flags))) {
    const size_t before = results.failed_runs();
    if (results.restore(c.key, step_outputs(steps, c.key), /*include_failed=*/true)) {
      (results.failed_runs() > before ? outcome.failed : outcome.finished) += 1;
      continue;
    }
    outcome.missing.push_back(c);
    results.add_missing_run(
        c.key, "no record of this build in cells/ (not run yet, or its task died); rgbd-bench run-cell --cell " +
                   std::to_string(c.index) + " runs it");
  }
  results.write_tables();
  write_summary_and_report(out_dir, ex, flags);
  return outcome;
}

SlurmJob write_slurm_job(const Experiment& ex, const std::string& out_dir_arg, const SlurmOptions& o,
                         const ExperimentFlags& flags) {
  const fs::path out_dir = fs::absolute(out_dir_arg);
  // Datasets first: a synthetic one is generated here once, not by every task at the same moment.
  for (const auto& ds : ex.datasets) {
    Sequence seq;
    const std::string failure = open_experiment_dataset(ex, ds, flags, seq);
    if (!failure.empty()) std::cerr << "warning: dataset " << ds.name << ": " << failure << " (its cells will fail)\n";
  }
  ExperimentFlags no_force = flags;
  no_force.force = false;
  prepare_results_folder(ex, out_dir.string(), no_force, true);  // config.yaml, so the tasks check against it

  SlurmJob job;
  for (const auto& s : cell_states(ex, out_dir.string(), flags))
    if (s.state != CellState::Finished) job.tasks.push_back(s.cell.index);
  const auto threads = effective_threads(ex, flags);
  const int cpus = *std::max_element(threads.begin(), threads.end());
  // Speedup compares thread counts: a neighbour sharing the node would distort either side.
  const bool exclusive = std::set<int>(threads.begin(), threads.end()).size() > 1;
  const std::string exe = fs::canonical("/proc/self/exe").string();
  const std::string exp = fs::absolute(o.experiment_path).string();
  std::string args = shell_quoted(exp) + " --output " + shell_quoted(out_dir.string());
  if (flags.threads) args += " --threads " + std::to_string(*flags.threads);
  if (!o.profile.empty()) args += " --profile " + shell_quoted(o.profile);
  // The tasks read decoded frames from the same cache as this command (a shared folder serves every node).
  std::string cache = " --no-cache";
  if (flags.frame_cache)
    cache = " --cache " + shell_quoted(fs::path(flags.frame_cache->folder()).parent_path().string()) +
            " --cache-limit " + std::to_string(flags.frame_cache->limit_bytes() >> 20);

  const fs::path slurm_dir = out_dir / "slurm";
  fs::create_directories(slurm_dir / "logs");
  const std::string time = time_limit_for(ex, o);
  auto header = [&](const std::string& name, int cpus_per_task, const std::string& log) {
    std::string h = "#!/bin/bash\n# Written by `rgbd-bench slurm` for experiment " + ex.name + ".\n";
    h += "#SBATCH --job-name=" + name + "\n#SBATCH --cpus-per-task=" + std::to_string(cpus_per_task) + "\n";
    h += "#SBATCH --output=" + (slurm_dir / "logs" / log).string() + "\n";
    if (!o.partition.empty()) h += "#SBATCH --partition=" + o.partition + "\n";
    if (!time.empty()) h += "#SBATCH --time=" + time + "\n";
    return h;
  };
  std::ostringstream tasks;
  for (size_t i = 0; i < job.tasks.size(); ++i) tasks << (i ? "," : "") << job.tasks[i];
  job.array_script = (slurm_dir / "cells.sbatch").string();
  job.merge_script = (slurm_dir / "merge.sbatch").string();
  std::string cells = header("rgbd-" + ex.name, cpus, "cell_%a.log");
  if (!job.tasks.empty()) cells += "#SBATCH --array=" + tasks.str() + "\n";
  if (exclusive) cells += "#SBATCH --exclusive\n";
  cells += "# One task per cell still missing; the task id is the cell's index in `rgbd-bench plan`.\n";
  cells += "exec " + shell_quoted(exe) + " --data-root " + shell_quoted(flags.data_root) + cache + " run-cell " + args +
           " --quiet --cell \"$SLURM_ARRAY_TASK_ID\"\n";
  std::string merge = header("rgbd-" + ex.name + "-merge", 1, "merge.log");
  merge +=
      "exec " + shell_quoted(exe) + " --data-root " + shell_quoted(flags.data_root) + cache + " merge " + args + "\n";
  write_file_atomic(job.array_script, cells);
  write_file_atomic(job.merge_script, merge);
  fs::permissions(job.array_script, fs::perms::owner_exec, fs::perm_options::add);
  fs::permissions(job.merge_script, fs::perms::owner_exec, fs::perm_options::add);

  if (o.submit) {
    auto job_id = [](const std::string& out) { return out.substr(0, out.find_first_of(";\n")); };
    std::string dependency;
    if (!job.tasks.empty()) {
      const auto [rc, out] = run_with_stderr("sbatch --parsable " + shell_quoted(job.array_script));
      if (rc != 0) throw InputError("sbatch " + job.array_script + " failed (exit " + std::to_string(rc) + "): " + out);
      job.array_job_id = job_id(out);
      dependency = " --dependency=afterany:" + job.array_job_id;
    }
    const auto [rc, out] = run_with_stderr("sbatch --parsable" + dependency + " " + shell_quoted(job.merge_script));
    if (rc != 0) throw InputError("sbatch " + job.merge_script + " failed (exit " + std::to_string(rc) + "): " + out);
    job.merge_job_id = job_id(out);
  }
  return job;
}

}  // namespace rgbd
