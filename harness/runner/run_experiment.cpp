#include "harness/runner/run_experiment.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>

#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/results/metadata.hpp"
#include "harness/results/results_summary.hpp"
#include "harness/results/splits.hpp"
#include "harness/runner/execution.hpp"
#include "harness/runner/results.hpp"
#include "harness/runner/runner.hpp"
#include "harness/synth/generator.hpp"
#include "harness/synth/raycaster.hpp"

namespace rgbd {

namespace {

/// The running binary's contents, hashed: cells are restored only into the build that recorded them,
/// so neither a rebuilt tree with uncommitted edits nor another machine's build mixes its numbers in.
std::string executable_fingerprint() {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes.empty() ? std::string("unknown-binary") : std::to_string(std::hash<std::string>{}(bytes));
}

}  // namespace

std::vector<PlannedCell> plan_cells(const Experiment& ex, const std::vector<int>& threads) {
  std::vector<PlannedCell> plan;
  // Repeats are the outer loop: every cell's first repeat, then every cell's second, and so on, with the thread
  // counts of one repeat side by side (t1 t2), never t1 t1 t1 t2 t2 t2. On a shared machine the load comes
  // and goes over minutes; run back to back, the repeats of one cell share one slow phase, and the median over
  // them cannot outvote it. Spread over the whole run, a phase shorter than one round of all cells reaches at
  // most one repeat of each.
  for (int rep = 0; rep < ex.repeats; ++rep)
    for (size_t di = 0; di < ex.datasets.size(); ++di)
      for (size_t mi = 0; mi < ex.methods.size(); ++mi)
        for (int t : threads)
          plan.push_back({plan.size(),
                          {ex.methods[mi].label, ex.methods[mi].key, ex.datasets[di].name, t, rep,
                           dataset_split(ex.datasets[di]), ex.methods[mi].sweep},
                          di,
                          mi});
  return plan;
}

std::string PlannedCell::id() const { return key.id(); }

nlohmann::json run_metadata(const Experiment& effective, const nlohmann::json& allocator,
                            const ExperimentFlags& flags) {
  nlohmann::json meta = build_metadata(effective, allocator, flags.command_line, flags.data_root);
  meta["libraries"]["embree_device"] = synth::kEmbreeDeviceConfig;  // the synthetic data's ray caster
  return meta;
}

std::string prepare_results_folder(const Experiment& ex, const std::string& out_dir, const ExperimentFlags& flags,
                                   bool write_meta) {
  namespace fs = std::filesystem;
  Experiment effective = ex;
  effective.threads = effective_threads(ex, flags);
  const auto allocator = apply_allocator_settings(ex.allocator);
  fs::create_directories(out_dir);
  const fs::path cells = fs::path(out_dir) / "cells";
  if (flags.force) fs::remove_all(cells);
  if (fs::is_directory(cells) && !fs::is_empty(cells)) {  // resuming: only the same experiment
    std::ifstream in(fs::path(out_dir) / "config.yaml");
    const std::string previous((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (previous != ex.source_text)
      throw ConfigError(out_dir +
                        " holds finished cells of a different experiment config; rerun with --force to "
                        "replace them, or choose another --output");
  }
  const auto meta = run_metadata(effective, allocator, flags);
  // Cells are checked against config.yaml; tasks that share the folder write the same text, atomically.
  if (write_meta || !fs::exists(fs::path(out_dir) / "config.yaml"))
    write_file_atomic((fs::path(out_dir) / "config.yaml").string(), ex.source_text);
  if (write_meta) write_file_atomic((fs::path(out_dir) / "meta.json").string(), meta.dump(2) + "\n");
  return meta["git"].value("revision", std::string()) + " " + executable_fingerprint();
}

void write_summary_and_report(const std::string& out_dir, const Experiment& ex, const ExperimentFlags& flags) {
  write_results_summary(out_dir);
  if (flags.report) flags.report(out_dir, ex);
}

std::vector<int> effective_threads(const Experiment& ex, const ExperimentFlags& flags) {
  return flags.threads ? std::vector<int>{*flags.threads} : ex.threads;
}

namespace {

/// Renders a synthetic dataset where it belongs: into the cache's synthetic/ (once for every results folder that
/// asks for the same config: the folder's name is the generator's description, its version included) and linked
/// from ds.path; into ds.path itself without a cache, or where ds.path is a folder of its own already.
synth::GenerateStats render_synthetic(const DatasetSpec& ds, const std::string& cache_folder) {
  namespace fs = std::filesystem;
  const fs::path target(ds.path);
  std::error_code ec;
  if (cache_folder.empty() || (fs::is_directory(fs::symlink_status(target, ec)) && !fs::is_symlink(target, ec)))
    return synth::generate_sequence(*ds.synthetic, ds.path);
  const fs::path cached = fs::path(cache_folder) / "synthetic" / target.filename();
  const auto stats = synth::generate_sequence(*ds.synthetic, cached.string());
  if (fs::is_symlink(target, ec) && fs::read_symlink(target, ec) == cached) return stats;
  fs::create_directories(target.parent_path());
  const fs::path link = target.string() + ".link." + std::to_string(::getpid());
  fs::remove(link, ec);
  fs::create_directory_symlink(fs::absolute(cached), link);
  fs::rename(link, target);  // atomic: a reader sees the old link or the new one
  return stats;
}

/// Every frame of `seq` through its frame cache once, on `threads` threads, before the first cell: each cell then
/// reads the same stored decode, so serial and parallel cells of one repeat load alike. Bad frames are left to the
/// cells, which report them.
void warm_frame_cache(const Sequence& seq, int threads) {
  if (!seq.frame_cache) return;
  const size_t misses = seq.frame_cache->misses();
  Stopwatch watch;
  parallel_for(seq.frames.size(), threads, [&](size_t i) {
    try {
      (void)load_frame(seq, i);
    } catch (const std::exception&) {
    }
  });
  if (seq.frame_cache->misses() > misses)
    std::cerr << "frame cache: decoded " << seq.name << " into " << seq.frame_cache->folder() << " in "
              << watch.elapsed_ms() / 1000.0 << " s\n";
}

}  // namespace

std::string open_experiment_dataset(const Experiment& ex, const DatasetSpec& ds, const ExperimentFlags& flags,
                                    Sequence& seq) {
  try {
    if (ds.synthetic) {
      const auto st = render_synthetic(ds, flags.cache_folder);
      if (!st.reused)
        std::cerr << "generated " << ds.name << " (" << ds.synthetic->frames << " frames"
                  << (ds.synthetic->render_every > 1
                          ? ", 1 in " + std::to_string(ds.synthetic->render_every) + " rendered"
                          : std::string())
                  << ", " << st.render_ms_per_frame << " ms/frame rendering) in " << ds.path << "\n";
    }
    seq = open_dataset(ds.path, ds.options);
    if (ex.frame_cache) seq.frame_cache = flags.frame_cache;
    return "";
  } catch (const std::exception& e) {
    std::cerr << "error: dataset " << ds.name << ": " << e.what() << "\n";
    return e.what();
  }
}

size_t frame_window(const Registry& registry, const std::string& key, const RegistrationMethod& method) {
  if (dynamic_cast<const ExternalMethod*>(&method)) return 0;
  return registry.find(key).global_step ? 0 : kStreamedFrameWindow;
}

bool run_planned_cell(const Experiment& ex, const PlannedCell& c, RegistrationMethod& method, const Sequence& seq,
                      const std::string& dataset_failure, const ExperimentFlags& flags, const CellSteps& steps,
                      ResultsFolder& results, size_t frame_window) {
  const CellKey& key = c.key;
  if (!dataset_failure.empty()) {
    results.add_failed_run(key, "dataset: " + dataset_failure);
    return false;
  }
  RunOptions opt;
  opt.threads = key.threads;
  opt.seed = ex.seed;
  opt.timeout_s = flags.cell_timeout_s ? *flags.cell_timeout_s : ex.cell_timeout_s;
  opt.success = ex.success;
  opt.progress = flags.progress;
  opt.label = key.method + " @ " + key.dataset + " t" + std::to_string(key.threads);
  opt.frame_window = frame_window;
  try {
    CellResult cell = run_cell(method, seq, opt);
    for (const auto& step : steps) step->run(seq, cell, results.dir() + "/" + step->output(key));
    results.add_cell(key, cell, seq.frames.size());
    std::cerr << opt.label << ": ATE RMSE "
              << (cell.ate ? std::to_string(cell.ate->error.rmse * 100) + " cm" : "n/a (" + cell.metrics_note + ")")
              << ", " << cell.total_s << " s\n";
    return true;
  } catch (const std::exception& e) {
    results.add_failed_run(key, e.what());
    std::cerr << "error: " << opt.label << ": " << e.what() << "\n";
    return false;
  }
}

size_t run_experiment(const Experiment& ex, const Registry& registry, const std::string& out_dir,
                      const ExperimentFlags& flags) {
  // Fail fast on configuration errors, before hours of computation.
  std::vector<std::unique_ptr<RegistrationMethod>> methods;
  for (const auto& m : ex.methods) methods.push_back(registry.create(m.key, m.params));
  const CellSteps steps = make_cell_steps(ex, flags.steps);
  ResultsFolder results(out_dir, prepare_results_folder(ex, out_dir, flags, true));
  const auto plan = plan_cells(ex, effective_threads(ex, flags));
  Sequence seq;
  std::string failure;
  for (size_t i = 0; i < plan.size(); ++i) {
    const PlannedCell& c = plan[i];
    if (i == 0 || c.dataset != plan[i - 1].dataset) {
      failure = open_experiment_dataset(ex, ex.datasets[c.dataset], flags, seq);
      const auto threads = effective_threads(ex, flags);
      if (failure.empty()) warm_frame_cache(seq, *std::max_element(threads.begin(), threads.end()));
    }
    if (failure.empty() && results.restore(c.key, step_outputs(steps, c.key))) {
      std::cerr << c.key.method << " @ " << c.key.dataset << " t" << c.key.threads << " r" << c.key.repeat
                << ": finished by an earlier run, restored (--force runs it again)\n";
      continue;
    }
    run_planned_cell(ex, c, *methods[c.method], seq, failure, flags, steps, results,
                     frame_window(registry, ex.methods[c.method].key, *methods[c.method]));
    if (i + 1 == plan.size() || plan[i + 1].dataset != c.dataset) write_summary_and_report(out_dir, ex, flags);
  }
  return results.failed_runs();
}

}  // namespace rgbd
