#include "apps/analysis/mesh_results.hpp"

#include "harness/report/mesh_report.hpp"

#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <set>

#include "algorithms/blocks/meshing/advancing_front.hpp"
#include "algorithms/blocks/meshing/cloud_io.hpp"
#include "algorithms/blocks/meshing/mesh_preview.hpp"
#include "algorithms/blocks/meshing/mesh_stats.hpp"
#include "algorithms/blocks/meshing/oriented_normals.hpp"
#include "algorithms/blocks/meshing/poisson.hpp"
#include "algorithms/blocks/meshing/scale_space.hpp"
#include "harness/core/error.hpp"
#include "harness/core/memory.hpp"
#include "harness/core/timing.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/dataset.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/metrics/ate.hpp"
#include "harness/io/csv.hpp"
#include "harness/results/experiment.hpp"
#include "harness/results/result_maps.hpp"
#include "harness/synth/generator.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;
const std::vector<std::string> kAlgorithms = {"advancing_front", "scale_space", "poisson"};
const std::vector<std::string> kColumns = {"method", "dataset", "algorithm", "status", "note", "map", "mesh", "preview",
                                           "points", "vertices", "faces", "boundary_edges", "non_manifold_edges",
                                           "components", "area_m2", "normals_s", "mesh_s", "peak_rss_mib",
                                           "gt_samples", "gt_mean_m", "gt_rms_m", "gt_p95_m", "map_gt_mean_m",
                                           "map_gt_rms_m", "map_gt_p95_m"};

/// One cloud to mesh, with what orients its normals and, on synthetic data, its true surface.
struct MeshJob {
  std::string method, dataset, cloud_path;
  std::vector<Pose> cameras;  ///< in the cloud's frame; empty: orient towards `viewpoint`
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  std::optional<synth::Scene> scene;
  Eigen::Isometry3d cloud_to_scene = Eigen::Isometry3d::Identity();
};

std::string num(double v, int digits = 4) { return format_fixed(v, digits); }

blocks::SurfaceMesh reconstruct(const std::string& algorithm, const std::vector<ColoredPoint>& points, const MeshJob& job,
                                const MeshOptions& o, double& normals_s) {
  // Every mesher turns its surface towards the cameras that saw it; Poisson also orients its normals by them.
  const auto viewpoints = job.cameras.empty() ? std::vector<Eigen::Vector3f>(points.size(), job.viewpoint)
                                              : blocks::viewpoints_for(points, job.cameras);
  if (algorithm == "advancing_front") {
    blocks::AdvancingFront afsr;
    afsr.setting.max_edge = o.max_edge;
    return afsr.reconstruct(points, viewpoints);
  }
  if (algorithm == "scale_space") {
    blocks::ScaleSpace ss;
    ss.setting.max_edge = o.max_edge;
    ss.setting.seed = o.seed;
    return ss.reconstruct(points, viewpoints);
  }
  Stopwatch w;
  const auto normals = blocks::JetNormals{}.estimate(points, viewpoints);
  normals_s = w.elapsed_ms() / 1000.0;
  blocks::PoissonReconstruction poisson;
  poisson.setting.seed = o.seed;
  return poisson.reconstruct(points, normals);
}

/// Meshes one job with every algorithm; one stats row each (failed rows keep the reason).
void mesh_job(const MeshJob& job, const MeshOptions& o, const std::string& out_dir,
              std::vector<std::map<std::string, std::string>>& rows, MeshSummary& summary) {
  for (const auto& algorithm : o.algorithms) {
    std::map<std::string, std::string> row{{"method", job.method}, {"dataset", job.dataset}, {"algorithm", algorithm},
                                           {"map", job.cloud_path}};
    const std::string stem = job.method + "__" + job.dataset + "__" + algorithm;
    try {
      const MemoryProbe memory = MemoryProbe::start();
      const auto points = blocks::read_colored_cloud(job.cloud_path);
      Stopwatch watch;
      double normals_s = 0;
      const blocks::SurfaceMesh mesh = reconstruct(algorithm, points, job, o, normals_s);
      const double mesh_s = watch.elapsed_ms() / 1000.0;
      const auto peak = memory.peak_rss_mib();
      write_ply_mesh((fs::path(out_dir) / (stem + ".ply")).string(), mesh.vertices, mesh.faces);
      const blocks::MeshStats s = blocks::mesh_stats(mesh);
      row.insert({{"status", "ok"}, {"mesh", stem + ".ply"}, {"points", std::to_string(points.size())},
                  {"vertices", std::to_string(s.vertices)}, {"faces", std::to_string(s.faces)},
                  {"boundary_edges", std::to_string(s.boundary_edges)},
                  {"non_manifold_edges", std::to_string(s.non_manifold_edges)},
                  {"components", std::to_string(s.components)}, {"area_m2", num(s.area_m2, 3)},
                  {"normals_s", num(normals_s, 3)}, {"mesh_s", num(mesh_s, 3)},
                  {"peak_rss_mib", peak ? num(*peak, 1) : ""}});
      if (job.scene) {
        auto samples = blocks::sample_surface(mesh, o.distance_samples, o.seed);
        for (auto& p : samples) p = job.cloud_to_scene * p;
        const auto d = blocks::surface_distance(samples, [&](const Eigen::Vector3d& p) {
          return synth::distance_to_surface(*job.scene, p);
        });
        // The map's own points against the same surface: what the registration left, before meshing.
        std::vector<Eigen::Vector3d> map_points;
        for (const auto& p : points) map_points.push_back(job.cloud_to_scene * p.xyz.cast<double>());
        const auto dm = blocks::surface_distance(map_points, [&](const Eigen::Vector3d& p) {
          return synth::distance_to_surface(*job.scene, p);
        });
        row.insert({{"gt_samples", std::to_string(d.samples)}, {"gt_mean_m", num(d.mean_m, 5)},
                    {"gt_rms_m", num(d.rms_m, 5)}, {"gt_p95_m", num(d.p95_m, 5)}, {"map_gt_mean_m", num(dm.mean_m, 5)},
                    {"map_gt_rms_m", num(dm.rms_m, 5)}, {"map_gt_p95_m", num(dm.p95_m, 5)}});
      }
      if (o.preview) {
        blocks::MeshPreview preview;
        const std::string why = preview.render(mesh, blocks::views_from_cameras(job.cameras),
                                               (fs::path(out_dir) / (stem + ".png")).string());
        if (why.empty()) row["preview"] = stem + ".png";
        else row["note"] = "no preview: " + why;
      }
      std::cerr << stem << ": " << s.vertices << " vertices, " << s.faces << " faces, " << s.components
                << " component(s), " << mesh_s << " s\n";
      ++summary.meshed;
    } catch (const std::exception& e) {
      row["status"] = "failed";
      row["note"] = plain_message(e.what());
      std::cerr << "error: " << stem << ": " << row["note"] << "\n";
      ++summary.failed;
    }
    rows.push_back(row);
  }
}

void write_outputs(const std::string& out_dir, const std::vector<std::map<std::string, std::string>>& rows) {
  write_file_atomic((fs::path(out_dir) / "mesh_stats.csv").string(), to_csv(table_from_rows(rows, kColumns)));
  write_mesh_page(fs::path(out_dir).parent_path().string());
}

}  // namespace

void check_mesh_algorithms(const std::vector<std::string>& names) {
  if (names.empty()) throw ConfigError("mesh: no algorithm given (advancing_front, scale_space, poisson)");
  for (const auto& n : names)
    if (std::find(kAlgorithms.begin(), kAlgorithms.end(), n) == kAlgorithms.end())
      throw ConfigError("mesh: unknown algorithm '" + n + "' (advancing_front, scale_space, poisson)");
}

MeshSummary mesh_results(const std::string& results_dir, const MeshOptions& o, const std::string& data_root) {
  check_mesh_algorithms(o.algorithms);
  if (!fs::is_directory(results_dir)) throw InputError(results_dir + ": not a results folder");
  const auto maps = find_maps(results_dir);
  if (maps.empty())
    throw InputError(results_dir + ": no fused maps (maps/*.ply); run the experiment with a `map:` section");
  const auto datasets = results_datasets(results_dir, data_root);  // for ground truth
  MeshSummary summary;
  summary.out_dir = (fs::path(results_dir) / "meshes").string();
  fs::create_directories(summary.out_dir);
  std::vector<std::map<std::string, std::string>> rows;
  for (const auto& map : maps) {
    MeshJob job;
    job.method = map.method;
    job.dataset = map.dataset;
    job.cloud_path = map.map;
    Trajectory estimate;
    try {
      estimate = read_tum_trajectory(map.trajectory);
      for (const auto& p : estimate) job.cameras.push_back(p.pose);
    } catch (const std::exception& e) {
      std::cerr << "warning: " << map.trajectory << ": " << plain_message(e.what()) << "; normals face the origin\n";
    }
    const auto ds = datasets.find(map.dataset);
    if (ds != datasets.end() && ds->second.synthetic && !estimate.empty()) {
      try {
        job.cloud_to_scene = map_to_scene(ds->second, estimate);
        if (ds->second.synthetic->scene.rfind("room-", 0) != 0)  // clutter, desk and mesh: scenes have more surfaces
          throw InputError("scene " + ds->second.synthetic->scene + ": the exact distance to the surface is known for the box room (room-*) only");
        job.scene = synth::build_scene(synth::scene_config(*ds->second.synthetic));
      } catch (const std::exception& e) {
        std::cerr << "warning: " << map.dataset << ": " << plain_message(e.what()) << " (no ground-truth distance)\n";
      }
    }
    mesh_job(job, o, summary.out_dir, rows, summary);
    write_outputs(summary.out_dir, rows);  // after every map: an interrupted run keeps what it did
  }
  return summary;
}

MeshSummary mesh_cloud(const std::string& cloud_path, const std::string& out_dir, const MeshOptions& o) {
  check_mesh_algorithms(o.algorithms);
  if (o.viewpoint.size() != 3) throw ConfigError("mesh --viewpoint: expected three numbers x,y,z");
  MeshJob job;
  job.method = fs::path(cloud_path).stem().string();
  job.dataset = "cloud";
  job.cloud_path = cloud_path;
  job.viewpoint = Eigen::Vector3f(float(o.viewpoint[0]), float(o.viewpoint[1]), float(o.viewpoint[2]));
  MeshSummary summary;
  summary.out_dir = (fs::path(out_dir) / "meshes").string();
  fs::create_directories(summary.out_dir);
  std::vector<std::map<std::string, std::string>> rows;
  mesh_job(job, o, summary.out_dir, rows, summary);
  write_outputs(summary.out_dir, rows);
  return summary;
}

}  // namespace rgbd
