#include "harness/runner/run_experiment.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <iostream>

#include "algorithms/blocks/mapping/fuse_map.hpp"
#include "algorithms/blocks/mapping/greedy_triangulation.hpp"
#include "harness/core/error.hpp"
#include "harness/io/ply_writer.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/runner/metadata.hpp"
#include "harness/runner/report.hpp"
#include "harness/runner/results.hpp"
#include "harness/runner/runner.hpp"

namespace rgbd {

namespace {

/// The run's fused map (paper 000's 10 cm rule, voxel-downsampled) as a PLY; its size goes into runs.csv.
void fuse_and_write_map(const MapSettings& m, const Sequence& seq, CellResult& cell, const std::string& path) {
  std::vector<size_t> frame_of_pose;  // trajectory entries are the frames that prepared, in order
  for (const auto& f : cell.frames)
    if (f.ok) frame_of_pose.push_back(f.index);
  std::vector<Pose> poses;
  for (const auto& p : cell.trajectory) poses.push_back(p.pose);
  blocks::MapFusion fusion{{m.min_translation, m.voxel, m.pixel_stride, m.max_depth}};
  const auto r = fusion.fuse(poses, [&](size_t i) { return load_frame(seq, frame_of_pose.at(i)); }, seq.intrinsics);
  write_ply(path, r.points);
  cell.map_points = r.points.size();
  cell.map_frames = r.frames_fused;
  if (m.mesh == "greedy_projection") {
    blocks::GreedyTriangulation mesher;
    mesher.setting.search_radius = m.mesh_radius;
    const auto faces = mesher.triangulate(r.points);
    write_ply_mesh(path.substr(0, path.size() - 4) + "_mesh.ply", r.points, faces);
    cell.map_triangles = faces.size();
  }
}

/// The running binary's contents, hashed: cells are restored only into the build that recorded them,
/// so neither a rebuilt tree with uncommitted edits nor another machine's build mixes its numbers in.
std::string executable_fingerprint() {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes.empty() ? std::string("unknown-binary") : std::to_string(std::hash<std::string>{}(bytes));
}

}  // namespace

size_t run_experiment(const Experiment& ex, const Registry& registry, const std::string& out_dir,
                      const ExperimentFlags& flags) {
  namespace fs = std::filesystem;
  // Fail fast on configuration errors, before hours of computation.
  std::vector<std::unique_ptr<RegistrationMethod>> methods;
  for (const auto& m : ex.methods) methods.push_back(registry.create(m.key, m.params));

  const std::vector<int> threads = flags.threads ? std::vector<int>{*flags.threads} : ex.threads;
  Experiment effective = ex;
  effective.threads = threads;
  const auto allocator = apply_allocator_settings(ex.allocator);
  fs::create_directories(out_dir);
  const fs::path cells = fs::path(out_dir) / "cells";
  if (flags.force) fs::remove_all(cells);
  if (fs::is_directory(cells) && !fs::is_empty(cells)) {  // resuming: only the same experiment
    std::ifstream in(fs::path(out_dir) / "config.yaml");
    const std::string previous((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (previous != ex.source_text)
      throw ConfigError(out_dir + " holds finished cells of a different experiment config; rerun with --force to "
                                  "replace them, or choose another --output");
  }
  write_file_atomic((fs::path(out_dir) / "config.yaml").string(), ex.source_text);
  const auto meta = build_metadata(effective, allocator, flags.command_line, flags.data_root);
  write_file_atomic((fs::path(out_dir) / "meta.json").string(), meta.dump(2) + "\n");
  const std::string revision = meta["git"].value("revision", std::string()) + " " + executable_fingerprint();

  ResultsFolder results(out_dir, revision);
  for (const auto& ds : ex.datasets) {
    Sequence seq;
    std::string failure;
    try {
      if (ds.synthetic) {
        const auto st = synth::generate_sequence(*ds.synthetic, ds.path);
        if (!st.reused)
          std::cerr << "generated " << ds.name << " (" << ds.synthetic->frames << " frames, "
                    << st.render_ms_per_frame << " ms/frame rendering) in " << ds.path << "\n";
      }
      seq = open_dataset(ds.path, ds.options);
    } catch (const std::exception& e) {
      failure = e.what();
      std::cerr << "error: dataset " << ds.name << ": " << failure << "\n";
    }
    for (size_t mi = 0; mi < ex.methods.size(); ++mi) {
      // Repeats are interleaved across thread counts (t1 t2 t1 t2 ...), never t1 t1 t1 t2 t2 t2: on a shared
      // machine the load drifts over minutes, and interleaving lets a slow phase hit serial and parallel runs
      // alike instead of landing on one side of the speedup ratio (CI once measured 10.6, 12.1, 12.6 s for
      // three consecutive 2-thread runs after 18.5-18.8 s serial ones: 1.55x instead of 1.95x).
      for (int rep = 0; rep < ex.repeats; ++rep) {
        for (int t : threads) {
          const CellKey key{ex.methods[mi].label, ex.methods[mi].key, ds.name, t, rep};
          if (!failure.empty()) {
            results.add_failed_run(key, "dataset: " + failure);
            continue;
          }
          if (results.restore(key, ex.map ? ResultsFolder::map_name(key) : "")) {
            std::cerr << key.method << " @ " << key.dataset << " t" << t << " r" << rep
                      << ": finished by an earlier run, restored (--force runs it again)\n";
            continue;
          }
          RunOptions opt;
          opt.threads = t;
          opt.seed = ex.seed;
          opt.timeout_s = flags.cell_timeout_s ? *flags.cell_timeout_s : ex.cell_timeout_s;
          opt.success = ex.success;
          opt.progress = flags.progress;
          opt.label = key.method + " @ " + key.dataset + " t" + std::to_string(t);
          try {
            CellResult cell = run_cell(*methods[mi], seq, opt);
            if (ex.map) fuse_and_write_map(*ex.map, seq, cell, out_dir + "/" + ResultsFolder::map_name(key));
            results.add_cell(key, cell, seq.frames.size());
            std::cerr << opt.label << ": ATE RMSE "
                      << (cell.ate ? std::to_string(cell.ate->error.rmse * 100) + " cm" : "n/a (" + cell.metrics_note + ")")
                      << ", " << cell.total_s << " s\n";
          } catch (const std::exception& e) {
            results.add_failed_run(key, e.what());
            std::cerr << "error: " << opt.label << ": " << e.what() << "\n";
          }
        }
      }
    }
    write_report(out_dir);
  }
  return results.failed_runs();
}

}  // namespace rgbd
