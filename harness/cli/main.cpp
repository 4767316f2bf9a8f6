// rgbd-bench: the command line (DESIGN.md, "The command line, as users will type it").
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/data_root.hpp"
#include "harness/metrics/evaluate.hpp"
#include "harness/runner/check.hpp"
#include "harness/runner/cluster.hpp"
#include "harness/runner/experiment.hpp"
#include "harness/runner/mesh_results.hpp"
#include "harness/runner/pairwise.hpp"
#include "harness/runner/registry.hpp"
#include "harness/runner/report.hpp"
#include "harness/runner/plots.hpp"
#include "harness/runner/result_maps.hpp"
#include "algorithms/micp/localisation.hpp"
#include "harness/runner/cloud_error.hpp"
#include "harness/runner/time_offset.hpp"
#include "harness/runner/room_width.hpp"
#include "harness/runner/run_experiment.hpp"
#include "harness/synth/generator.hpp"

namespace {

std::string join_args(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

/// The YAML of a one-off experiment built from `run --method ... --dataset ...`.
std::string adhoc_experiment(const std::string& method, const std::vector<std::string>& params,
                             const std::string& dataset, size_t stride, const std::string& frames, uint64_t seed) {
  std::ostringstream y;
  y << "name: " << method << "_adhoc\nseed: " << seed << "\ndatasets:\n  - path: \"" << dataset << "\"\n"
    << "    stride: " << stride << "\n";
  if (!frames.empty()) y << "    frames: \"" << frames << "\"\n";
  y << "methods:\n  - method: " << method << "\n";
  if (!params.empty()) {
    y << "    params:\n";
    for (const auto& p : params) {
      const auto eq = p.find('=');
      if (eq == std::string::npos) throw rgbd::ConfigError("--param '" + p + "': expected NAME=VALUE");
      y << "      " << p.substr(0, eq) << ": \"" << p.substr(eq + 1) << "\"\n";
    }
  }
  return y.str();
}

}  // namespace

int main(int argc, char** argv) {
  // libgomp's idle workers spin after a parallel region by default; on this 2-core machine a spinning
  // worker left by a 2-thread run slowed the next serial run by ~35% (5.7 s vs 4.2 s, sift_projection,
  // 40 frames), which would inflate every speedup. The policy is read when libgomp loads, before main,
  // so the program re-executes itself once with OMP_WAIT_POLICY=PASSIVE unless the user chose a policy.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    ::setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    ::execv("/proc/self/exe", argv);  // only returns on failure: then carry on with the default policy
  }
  CLI::App app{"rgbd-bench: reproducible benchmarking of RGB-D registration and reconstruction methods"};
  app.require_subcommand(1);
  std::string data_root_flag;
  app.add_option("--data-root", data_root_flag,
                 "folder of the shared real datasets (default: $RGBD_BENCH_DATA, else ../shared/datasets)");

  auto* gen = app.add_subcommand("generate", "write a synthetic RGB-D sequence (TUM layout) with exact ground truth");
  rgbd::synth::SequenceConfig sc;
  std::string gen_out;
  bool no_noise = false;
  gen->add_option("--output", gen_out, "output folder")->required();
  gen->add_option("--scene", sc.scene, "room-WxL or room-WxLxH in metres")->capture_default_str();
  gen->add_option("--trajectory", sc.trajectory, "handheld | robot | rotate")->capture_default_str();
  gen->add_option("--frames", sc.frames, "number of frames")->capture_default_str();
  gen->add_option("--seed", sc.seed, "random seed")->capture_default_str();
  gen->add_option("--lighting", sc.lighting, "1 = standard light, e.g. 0.35 = low light")->capture_default_str();
  gen->add_option("--landmarks", sc.landmarks, "poster landmarks on the walls")->capture_default_str();
  gen->add_option("--landmark-height", sc.landmark_height, "poster centres above the floor (m)")->capture_default_str();
  gen->add_flag("--no-noise", no_noise, "exact depth and colour (no Kinect noise model)");

  auto* run = app.add_subcommand("run", "run an experiment config, or one method on one dataset");
  std::string exp_path, out_dir, method, dataset, frames;
  std::vector<std::string> params;
  int threads = 0;
  size_t stride = 1;
  uint64_t seed = 1;
  bool quiet = false;
  run->add_option("experiment", exp_path, "experiment YAML (experiments/*.yaml)");
  run->add_option("--output", out_dir, "results folder (default: results/<experiment name>)");
  run->add_option("--threads", threads, "override the config's thread counts with this one");
  run->add_option("--method", method, "registry key (instead of an experiment)");
  run->add_option("--param", params, "NAME=VALUE method parameter (repeatable)");
  run->add_option("--dataset", dataset, "dataset folder (TUM, Redwood or 7-Scenes layout)");
  run->add_option("--stride", stride, "use every K-th frame")->capture_default_str();
  run->add_option("--frames", frames, "frame range A:B");
  run->add_option("--seed", seed, "seed (with --method)")->capture_default_str();
  run->add_flag("--quiet", quiet, "no progress bar");
  std::string profile;
  run->add_option("--profile", profile, "apply this entry of the experiment's profiles: section (fewer datasets, frames, repeats)");
  run->add_flag_callback("--quick", [&] { profile = "quick"; }, "the same as --profile quick");
  bool force = false;
  double cell_timeout = -1;
  run->add_option("--cell-timeout", cell_timeout, "wall-time limit per cell in seconds (0: none; default: the config's cell_timeout_s)");
  run->add_flag("--force", force, "run every cell again, discarding those an interrupted earlier run finished");

  auto* pair_cmd = app.add_subcommand("pairwise", "pairwise perturbation benchmark: an experiment with a 'pairwise' section");
  std::string pw_path, pw_out;
  int pw_threads = 0;
  pair_cmd->add_option("experiment", pw_path, "experiment YAML (experiments/pairwise_*.yaml)")->required();
  pair_cmd->add_option("--output", pw_out, "results folder (default: results/<experiment name>)");
  pair_cmd->add_option("--threads", pw_threads, "threads (default: the config's largest)");
  std::string pw_profile;
  pair_cmd->add_option("--profile", pw_profile, "apply this entry of the experiment's profiles: section");
  pair_cmd->add_flag_callback("--quick", [&] { pw_profile = "quick"; }, "the same as --profile quick");

  app.add_subcommand("methods", "list registered methods and their parameters");
  auto* eval = app.add_subcommand("evaluate", "ATE and RPE (1 frame, 1 s) of a TUM trajectory, as the TUM scripts print them");
  std::string eval_gt, eval_est;
  eval->add_option("groundtruth", eval_gt, "ground-truth trajectory (TUM format)")->required();
  eval->add_option("estimate", eval_est, "estimated trajectory (TUM format)")->required();
  auto* chk = app.add_subcommand("check", "CI gate: compare a results folder with recorded expectations");
  std::string chk_results, chk_expect;
  bool chk_update = false;
  chk->add_option("results", chk_results, "results folder (runs.csv)")->required();
  chk->add_option("expectations", chk_expect, "expectations YAML (results/baseline/*.yaml)")->required();
  chk->add_flag("--update", chk_update, "rewrite the expectations from these results (deliberately)");
  auto* mesh_cmd = app.add_subcommand("mesh", "CGAL meshes of a results folder's fused maps (or of one cloud file), "
                                                "with statistics and previews (previews need a display: xvfb-run)");
  std::string mesh_input, mesh_out;
  rgbd::MeshOptions mesh_opt;
  bool mesh_no_preview = false;
  mesh_cmd->add_option("input", mesh_input, "results folder (its maps/*.ply) or a point cloud file")->required();
  mesh_cmd->add_option("--algorithm", mesh_opt.algorithms, "advancing_front (default), scale_space, poisson; repeatable")
      ->capture_default_str();
  mesh_cmd->add_option("--max-edge", mesh_opt.max_edge, "longest triangle edge in metres (advancing front, scale space)")
      ->capture_default_str();
  mesh_cmd->add_option("--samples", mesh_opt.distance_samples, "surface samples for the ground-truth distance")
      ->capture_default_str();
  mesh_cmd->add_option("--seed", mesh_opt.seed, "seed of the surface sampling and of Poisson's mesher")->capture_default_str();
  mesh_cmd->add_option("--viewpoint", mesh_opt.viewpoint, "a cloud file's sensor position x y z (orients normals)")
      ->expected(3);
  mesh_cmd->add_option("--output", mesh_out, "output folder for a cloud file (default: next to it)");
  mesh_cmd->add_flag("--no-preview", mesh_no_preview, "skip the PNG previews");

  // Cluster runs (issue 13): the same experiment, cell by cell.
  std::string cl_exp, cl_out, slurm_partition, slurm_time;
  int cl_threads = 0;
  size_t cl_cell = 0;
  bool slurm_submit = false;
  auto cluster_command = [&](const std::string& name, const std::string& help) {
    auto* c = app.add_subcommand(name, help);
    c->add_option("experiment", cl_exp, "experiment YAML")->required();
    c->add_option("--output", cl_out, "results folder (default: results/<experiment name>)");
    c->add_option("--threads", cl_threads, "override the config's thread counts with this one");
    return c;
  };
  auto* plan_cmd = cluster_command("plan", "list an experiment's cells: index, id, finished / failed / missing");
  auto* cell_cmd = cluster_command("run-cell", "run one cell of an experiment (its index in `plan`) into the results folder");
  cell_cmd->add_option("--cell", cl_cell, "cell index")->required();
  cell_cmd->add_flag("--quiet", quiet, "no progress bar");
  auto* merge_cmd = cluster_command("merge", "build the tables and report from the cells present; names the missing ones");
  auto* slurm_cmd = cluster_command("slurm", "write an sbatch job array of the missing cells and a dependent merge job");
  slurm_cmd->add_option("--partition", slurm_partition, "Slurm partition (default: the cluster's)");
  slurm_cmd->add_option("--time", slurm_time, "sbatch --time per task (default: from cell_timeout_s)");
  slurm_cmd->add_flag("--submit", slurm_submit, "submit both jobs with sbatch");

  auto* width_cmd = app.add_subcommand("room-width", "paper 002 Table 1: wall-to-wall widths of the synthetic rooms' fused maps");
  std::string width_dir;
  int width_places = 10;
  width_cmd->add_option("results", width_dir, "results folder with maps/ (experiments/paper002_table1.yaml)")->required();
  width_cmd->add_option("--places", width_places, "measurements per wall pair")->capture_default_str();

  auto* cloud_cmd = app.add_subcommand("cloud-error", "paper 004 sec. 7.2: displacement of every cloud point between estimated and true placement");
  std::string cloud_dir;
  rgbd::CloudErrorSetting cloud_setting;
  cloud_cmd->add_option("results", cloud_dir, "results folder with trajectories/ (experiments/paper004_sequences.yaml)")->required();
  cloud_cmd->add_option("--pixel-stride", cloud_setting.pixel_stride, "every k-th pixel in both directions")->capture_default_str();
  cloud_cmd->add_option("--max-depth", cloud_setting.max_depth, "drop depth beyond this (m)")->capture_default_str();

  auto* offset_cmd = app.add_subcommand(
      "time-offset", "diagnostic: ATE and pair success against the ground truth's clock offset (TUM --offset)");
  std::string offset_dir;
  rgbd::TimeOffsetSetting offset_setting;
  offset_cmd->add_option("results", offset_dir, "results folder with trajectories/")->required();
  offset_cmd->add_option("--from", offset_setting.from, "first offset (s)")->capture_default_str();
  offset_cmd->add_option("--to", offset_setting.to, "last offset (s)")->capture_default_str();
  offset_cmd->add_option("--step", offset_setting.step, "step (s)")->capture_default_str();

  auto* loc_cmd = app.add_subcommand("localise", "paper 001 Tables I/II: robot positions from recognised landmarks, measured vs true");
  std::string loc_dataset, loc_out;
  size_t loc_places = 0;
  loc_cmd->add_option("dataset", loc_dataset, "synthetic dataset folder with landmarks.txt and ground truth, or a results folder with --dataset")->required();
  std::string loc_name;
  loc_cmd->add_option("--dataset", loc_name, "the dataset of that name in the results folder's config.yaml");
  loc_cmd->add_option("--places", loc_places, "table rows: evenly spread localised frames (0: every frame)")->capture_default_str();
  loc_cmd->add_option("--output", loc_out, "write the Markdown table here (default: standard output)");

  auto* rep = app.add_subcommand("report", "rebuild report.md of a results folder");
  std::string rep_dir;
  rep->add_option("results", rep_dir, "results folder")->required();
  bool rep_no_plots = false;
  rep->add_flag("--no-plots", rep_no_plots, "only report.md: skip the plots (plots/*.png, *.svg)");

  CLI11_PARSE(app, argc, argv);
  const std::string data_root = rgbd::resolve_data_root(data_root_flag);
  rgbd::Registry registry;
  rgbd::register_builtin_methods(registry);

  try {
    if (gen->parsed()) {
      sc.noise = !no_noise;
      const auto st = rgbd::synth::generate_sequence(sc, gen_out);
      std::cout << (st.reused ? "up to date: " : "wrote ") << gen_out << " (" << sc.frames << " frames";
      if (!st.reused) std::cout << ", rendering " << st.render_ms_per_frame << " ms/frame, " << st.total_s << " s total";
      std::cout << ")\n";
      return 0;
    }
    if (app.got_subcommand("methods")) {
      for (const auto& key : registry.keys()) {
        const auto& info = registry.find(key);
        std::cout << key << "\n  " << info.summary << "\n  implements: " << info.paper << "\n  parameters:\n";
        for (const auto& p : info.params)
          std::cout << "    " << p.name << " (" << rgbd::type_name(p.type) << ", default " << p.default_value
                    << "): " << p.help << "\n";
      }
      return 0;
    }
    if (eval->parsed()) {
      std::cout << rgbd::evaluate_files(eval_gt, eval_est);
      return 0;
    }
    if (chk->parsed()) {
      if (chk_update) {
        rgbd::update_expectations(chk_results, chk_expect);
        std::cout << "recorded " << chk_expect << " from " << chk_results << "\n";
        return 0;
      }
      const auto outcome = rgbd::check_results(chk_results, chk_expect);
      rgbd::write_file_atomic((std::filesystem::path(chk_results) / "check.md").string(),
                              "# CI gate: " + chk_results + " vs " + chk_expect + "\n\n" + outcome.table);
      std::cout << outcome.table << "\n" << (outcome.failures ? "REGRESSION: " : "gate passed: ") << outcome.failures
                << " failing check(s)\n";
      return outcome.failures ? 1 : 0;
    }
    if (mesh_cmd->parsed()) {
      mesh_opt.preview = !mesh_no_preview;
      const bool folder = std::filesystem::is_directory(mesh_input);
      const auto summary =
          folder ? rgbd::mesh_results(mesh_input, mesh_opt, data_root)
                 : rgbd::mesh_cloud(mesh_input,
                                    mesh_out.empty() ? std::filesystem::path(mesh_input).parent_path().string() : mesh_out,
                                    mesh_opt);
      if (folder && std::filesystem::exists(std::filesystem::path(mesh_input) / "runs.csv")) rgbd::write_report(mesh_input);
      std::cout << "meshes: " << summary.out_dir << " (mesh_stats.csv, meshes.md, *.ply, *.png); " << summary.meshed
                << " meshed, " << summary.failed << " failed\n";
      return summary.failed ? 2 : 0;
    }
    if (plan_cmd->parsed() || cell_cmd->parsed() || merge_cmd->parsed() || slurm_cmd->parsed()) {
      // As `run` does: synthetic data is generated inside the results folder.
      if (cl_out.empty()) cl_out = (std::filesystem::path("results") / rgbd::load_experiment(cl_exp, data_root, "").name).string();
      const auto ex = rgbd::load_experiment(cl_exp, data_root, (std::filesystem::path(cl_out) / "data").string());
      rgbd::ExperimentFlags flags;
      if (cl_threads > 0) flags.threads = cl_threads;
      flags.progress = !quiet;
      flags.command_line = join_args(argc, argv);
      flags.data_root = data_root;
      if (plan_cmd->parsed()) {
        for (const auto& s : rgbd::cell_states(ex, cl_out, flags))
          std::cout << s.cell.index << "\t" << s.cell.id() << "\t" << s.state << "\n";
        return 0;
      }
      if (cell_cmd->parsed()) return rgbd::run_one_cell(ex, registry, cl_out, cl_cell, flags) ? 0 : 2;
      if (merge_cmd->parsed()) {
        const auto m = rgbd::merge_cells(ex, cl_out, flags);
        std::cout << "merged " << cl_out << ": " << m.finished << " finished, " << m.failed << " failed, "
                  << m.missing.size() << " missing cell(s)\n";
        for (const auto& c : m.missing) std::cout << "missing: " << c.index << "\t" << c.id() << "\n";
        return m.missing.empty() && !m.failed ? 0 : 2;
      }
      rgbd::SlurmOptions so{cl_exp, slurm_partition, slurm_time, slurm_submit};
      const auto job = rgbd::write_slurm_job(ex, cl_out, so, flags);
      std::cout << "wrote " << job.array_script << " (" << job.tasks.size() << " task(s)) and " << job.merge_script << "\n";
      if (slurm_submit)
        std::cout << "submitted: cells " << (job.array_job_id.empty() ? "(none missing)" : job.array_job_id) << ", merge "
                  << job.merge_job_id << "\n";
      else
        std::cout << "submit with: sbatch " << job.array_script << " (then sbatch --dependency=afterany:JOB "
                  << job.merge_script << ")\n";
      return 0;
    }
    if (width_cmd->parsed()) {
      rgbd::RoomWidthSetting ws;
      ws.places = width_places;
      const size_t n = rgbd::room_width_report(width_dir, data_root, ws);
      std::cout << "room widths of " << n << " map(s): " << (std::filesystem::path(width_dir) / "room_width.md").string() << "\n";
      return n ? 0 : 2;
    }
    if (cloud_cmd->parsed()) {
      const size_t n = rgbd::cloud_error_report(cloud_dir, data_root, cloud_setting);
      std::cout << "cloud errors of " << n << " run(s): " << (std::filesystem::path(cloud_dir) / "cloud_error.md").string() << "\n";
      return n ? 0 : 2;
    }
    if (offset_cmd->parsed()) {
      const size_t n = rgbd::time_offset_report(offset_dir, data_root, offset_setting);
      std::cout << "time offsets of " << n << " run(s): " << (std::filesystem::path(offset_dir) / "time_offset.md").string() << "\n";
      return n ? 0 : 2;
    }
    if (loc_cmd->parsed()) {
      if (!loc_name.empty()) {
        const auto datasets = rgbd::results_datasets(loc_dataset, data_root);
        const auto found = datasets.find(loc_name);
        if (found == datasets.end()) throw rgbd::InputError(loc_dataset + ": no dataset '" + loc_name + "' in its config.yaml");
        loc_dataset = found->second.path;
      }
      const auto rows = rgbd::localise_frames(rgbd::Micp(rgbd::Micp::Setting{}), rgbd::open_dataset(loc_dataset));
      const std::string md = rgbd::localisation_table(rows, loc_places);
      if (loc_out.empty()) std::cout << md; else rgbd::write_file_atomic(loc_out, md);
      return std::any_of(rows.begin(), rows.end(), [](const auto& r) { return r.calculated.has_value(); }) ? 0 : 2;
    }
    if (rep->parsed()) {
      if (!std::filesystem::is_directory(rep_dir)) throw rgbd::InputError(rep_dir + ": not a results folder");
      if (!rep_no_plots) {
        const auto plots = rgbd::draw_plots(rep_dir, data_root);
        if (plots.ok) std::cout << "plots: " << plots.files.size() << " in " << (std::filesystem::path(rep_dir) / "plots").string() << "\n";
        else std::cerr << "warning: plots not drawn: " << plots.message << "\n";
      }
      if (!std::filesystem::exists(std::filesystem::path(rep_dir) / "runs.csv")) {
        std::cout << "no runs.csv (a pairwise results folder): plots only\n";
        return 0;
      }
      rgbd::write_report(rep_dir);
      std::cout << "wrote " << (std::filesystem::path(rep_dir) / "report.md").string() << "\n";
      return 0;
    }
    if (pair_cmd->parsed()) {
      const auto provisional = rgbd::load_experiment(pw_path, data_root, "");
      if (pw_out.empty()) pw_out = (std::filesystem::path("results") / provisional.name).string();
      auto ex = rgbd::load_experiment(pw_path, data_root, (std::filesystem::path(pw_out) / "data").string());
      if (!pw_profile.empty()) rgbd::apply_profile(ex, pw_profile);
      rgbd::ExperimentFlags flags;
      if (pw_threads > 0) flags.threads = pw_threads;
      flags.command_line = join_args(argc, argv);
      flags.data_root = data_root;
      const size_t failed = rgbd::run_pairwise(ex, registry, pw_out, flags);
      std::cout << "results: " << pw_out << " (pairwise.md, pairwise.csv, pairwise_summary.csv); " << failed
                << " estimate(s) failed\n";
      return 0;
    }
    // run
    if (exp_path.empty() == method.empty())
      throw rgbd::ConfigError("run: give an experiment YAML, or --method with --dataset");
    std::string yaml, origin = exp_path;
    if (!method.empty()) {
      if (dataset.empty()) throw rgbd::ConfigError("run --method: --dataset is required");
      yaml = adhoc_experiment(method, params, dataset, stride, frames, seed);
      origin = "command line";
    }
    // Synthetic datasets are generated into the results folder, so it is self-contained.
    auto provisional = method.empty() ? rgbd::load_experiment(exp_path, data_root, "")
                                      : rgbd::parse_experiment(yaml, origin, data_root, "");
    if (out_dir.empty()) out_dir = (std::filesystem::path("results") / provisional.name).string();
    const std::string synth_dir = (std::filesystem::path(out_dir) / "data").string();
    auto ex = method.empty() ? rgbd::load_experiment(exp_path, data_root, synth_dir)
                             : rgbd::parse_experiment(yaml, origin, data_root, synth_dir);
    if (!profile.empty()) rgbd::apply_profile(ex, profile);
    rgbd::ExperimentFlags flags;
    if (threads > 0) flags.threads = threads;
    flags.progress = !quiet;
    flags.force = force;
    if (cell_timeout >= 0) flags.cell_timeout_s = cell_timeout;
    flags.command_line = join_args(argc, argv);
    flags.data_root = data_root;
    const size_t failed = rgbd::run_experiment(ex, registry, out_dir, flags);
    std::cout << "results: " << out_dir << " (report.md, runs.csv, pairs.csv, trajectories/)";
    if (failed) std::cout << "; " << failed << " run(s) failed, see report.md";
    std::cout << "\n";
    return failed ? 2 : 0;
  } catch (const rgbd::ConfigError& e) {
    std::cerr << "config error: " << e.what() << "\n";
    return 1;
  } catch (const rgbd::InputError& e) {
    std::cerr << "input error: " << e.what() << "\n";
    return 1;
  }
}
