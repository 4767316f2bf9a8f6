// rgbd-bench mesh: CGAL meshes of a results folder's fused maps, or of one cloud file.
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/analysis/mesh_results.hpp"
#include "apps/cli/command.hpp"
#include "harness/report/report.hpp"

namespace rgbd::cli {

Command add_mesh(CLI::App& app, Context& ctx) {
  struct Options {
    std::string input, out;
    MeshOptions mesh;
    bool no_preview = false;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("mesh",
                               "CGAL (and TSDF) meshes of a results folder's fused maps judged against "
                               "references from the true poses, with contact sheets (or one cloud file's "
                               "mesh); pictures need a display: xvfb-run");
  c->add_option("input", o->input, "results folder (its maps/*.ply) or a point cloud file")->required();
  c->add_option("--algorithm", o->mesh.algorithms, "advancing_front (default), scale_space, poisson; repeatable")
      ->capture_default_str();
  c->add_option("--max-edge", o->mesh.max_edge, "longest triangle edge in metres (advancing front, scale space)")
      ->capture_default_str();
  c->add_option("--samples", o->mesh.distance_samples, "surface samples for the ground-truth distance")
      ->capture_default_str();
  c->add_option("--seed", o->mesh.seed, "seed of the surface sampling, the bootstrap and CGAL's meshers")
      ->capture_default_str();
  c->add_option("--threads", o->mesh.threads, "threads of the distance queries (the same numbers for any count)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--viewpoint", o->mesh.viewpoint, "a cloud file's sensor position x y z (orients normals)")
      ->expected(3);
  c->add_option("--output", o->out, "output folder for a cloud file (default: next to it)");
  c->add_flag("--no-preview", o->no_preview, "skip the pictures (contact sheets, slice, a cloud's preview)");
  return {c, [o, &ctx] {
            namespace fs = std::filesystem;
            o->mesh.preview = !o->no_preview;
            const bool folder = fs::is_directory(o->input);
            const auto summary =
                folder ? mesh_results(o->input, o->mesh, ctx.data_root())
                       : mesh_cloud(o->input, o->out.empty() ? fs::path(o->input).parent_path().string() : o->out,
                                    o->mesh);
            if (folder && fs::exists(fs::path(o->input) / "runs.csv")) write_report(o->input);
            std::cout << "meshes: " << summary.out_dir << " (mesh_stats.csv, meshes.md, index.json, *.ply, pictures/); "
                      << summary.meshed << " meshed, " << summary.failed << " failed\n";
            return int(summary.failed ? kSomeFailed : kOk);
          }};
}

}  // namespace rgbd::cli
