#include "apps/analysis/mesh_jobs.hpp"

#include <filesystem>
#include <iostream>

#include "algorithms/blocks/meshing/advancing_front.hpp"
#include "algorithms/blocks/meshing/mesh_stats.hpp"
#include "algorithms/blocks/meshing/oriented_normals.hpp"
#include "algorithms/blocks/meshing/poisson.hpp"
#include "algorithms/blocks/meshing/scale_space.hpp"
#include "algorithms/blocks/meshing/tsdf.hpp"
#include "harness/core/error.hpp"
#include "harness/core/memory.hpp"
#include "harness/core/timing.hpp"
#include "harness/io/csv.hpp"
#include "harness/results/mesh_schema.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

std::string fixed(double v, int digits) { return format_fixed(v, digits); }

/// One mesher's mesh of the input, its row and its judgement.
struct Meshed {
  std::string algorithm;
  blocks::SurfaceMesh mesh;
  MeshRow row;
  std::optional<JudgedMesh> judged;
  bool ok = false;
};

blocks::SurfaceMesh reconstruct(const std::string& algorithm, const MeshInput& in, const MeshContext& c,
                                double& normals_s, double& load_s) {
  if (algorithm == "tsdf") {
    blocks::TsdfIntegration tsdf{*c.tsdf};
    return tsdf.integrate(
        in.frame_poses,
        [&](size_t i) {
          Stopwatch read;  // reading a frame is the input's cost, as reading the cloud is for CGAL's meshers
          auto frame = load_frame(*in.seq, in.frames.at(i));
          load_s += read.elapsed_ms() / 1000;
          return frame;
        },
        in.seq->intrinsics);
  }
  // Every CGAL mesher turns its surface towards the cameras that saw it; Poisson also orients its normals by them.
  const auto viewpoints = in.cameras.empty() ? std::vector<Eigen::Vector3f>(in.points.size(), in.viewpoint)
                                             : blocks::viewpoints_for(in.points, in.cameras);
  if (algorithm == "advancing_front") {
    blocks::AdvancingFront afsr;
    afsr.setting.max_edge = c.options->max_edge;
    return afsr.reconstruct(in.points, viewpoints);
  }
  if (algorithm == "scale_space") {
    blocks::ScaleSpace ss;
    ss.setting.max_edge = c.options->max_edge;
    ss.setting.seed = c.options->seed;
    return ss.reconstruct(in.points, viewpoints);
  }
  Stopwatch w;
  const auto normals = blocks::JetNormals{}.estimate(in.points, viewpoints);
  normals_s = w.elapsed_ms() / 1000.0;
  blocks::PoissonReconstruction poisson;
  poisson.setting.seed = c.options->seed;
  return poisson.reconstruct(in.points, normals);
}

/// The exact distance to the box room (room-* scenes): of the mesh's samples and of the map's points.
void box_room_distances(const blocks::SurfaceMesh& mesh, const MeshInput& in, const MeshOptions& o, MeshRow& row) {
  auto to_room = [&](const Eigen::Vector3d& p) { return synth::distance_to_surface(*in.box_room, p); };
  const auto d = blocks::surface_distance(blocks::sample_surface(mesh, o.distance_samples, o.seed), to_room);
  std::vector<Eigen::Vector3d> map_points;
  for (const auto& p : in.points) map_points.push_back(p.xyz.cast<double>());
  const auto dm = blocks::surface_distance(map_points, to_room);
  row.insert({{"gt_samples", std::to_string(d.samples)},
              {"gt_mean_m", fixed(d.mean_m, 5)},
              {"gt_rms_m", fixed(d.rms_m, 5)},
              {"gt_p95_m", fixed(d.p95_m, 5)},
              {"map_gt_mean_m", fixed(dm.mean_m, 5)},
              {"map_gt_rms_m", fixed(dm.rms_m, 5)},
              {"map_gt_p95_m", fixed(dm.p95_m, 5)}});
}

Meshed mesh_once(const std::string& algorithm, const MeshInput& in, const std::vector<JudgeReference>& refs,
                 const MeshContext& c) {
  Meshed m;
  m.algorithm = algorithm;
  const MemoryProbe memory = MemoryProbe::start();
  Stopwatch watch;
  double normals_s = 0, load_s = 0;
  m.mesh = reconstruct(algorithm, in, c, normals_s, load_s);
  const double mesh_s = watch.elapsed_ms() / 1000.0 - load_s;
  const auto peak = memory.peak_rss_mib();
  const blocks::MeshStats s = blocks::mesh_stats(m.mesh);
  m.row = {{"status", "ok"},
           {"points", std::to_string(in.points.size())},
           {"vertices", std::to_string(s.vertices)},
           {"faces", std::to_string(s.faces)},
           {"boundary_edges", std::to_string(s.boundary_edges)},
           {"non_manifold_edges", std::to_string(s.non_manifold_edges)},
           {"components", std::to_string(s.components)},
           {"area_m2", fixed(s.area_m2, 3)},
           {"normals_s", fixed(normals_s, 3)},
           {"mesh_s", fixed(mesh_s, 3)},
           {"peak_rss_mib", peak ? fixed(*peak, 1) : ""}};
  if (!refs.empty()) {
    m.judged = judge_mesh(m.mesh, refs,
                          {c.review.samples_per_m2, c.review.accuracy_samples_per_m2, c.options->seed, c.threads});
    m.row["samples"] = std::to_string(m.judged->samples.size());
    m.row["accuracy_samples"] = std::to_string(m.judged->accuracy_samples.size());
  }
  if (in.box_room) box_room_distances(m.mesh, in, *c.options, m.row);
  m.ok = true;
  return m;
}

/// Poisson is not reproducible (poisson.hpp): it meshes the map poisson_repeats times and records the spread
/// of faces and ref_fscore_2cm (and, in the note, a repeat that failed); the first repeat is the row's.
void record_repeats(Meshed& first, const MeshInput& in, const std::vector<JudgeReference>& refs, const MeshContext& c) {
  const int repeats = first.algorithm == "poisson" ? c.review.poisson_repeats : 1;
  first.row["repeats"] = std::to_string(repeats);
  if (repeats < 2) return;
  size_t fmin = first.mesh.faces.size(), fmax = fmin;
  const size_t f2 = 1;  // index of 2 cm in reconstruction_thresholds_m()
  double smin = first.judged ? first.judged->scores[0].fscore[f2] : NAN, smax = smin;
  for (int r = 1; r < repeats; ++r) {
    Meshed again;
    try {
      again = mesh_once(first.algorithm, in, refs.empty() ? refs : std::vector<JudgeReference>{refs[0]}, c);
    } catch (const std::exception& e) {  // a repeat that fails is part of the spread, not the row's failure
      first.row["note"] += (first.row["note"].empty() ? "" : "; ") +
                           ("repeat " + std::to_string(r + 1) + " failed: " + plain_message(e.what()));
      continue;
    }
    fmin = std::min(fmin, again.mesh.faces.size()), fmax = std::max(fmax, again.mesh.faces.size());
    if (again.judged) {
      smin = std::min(smin, again.judged->scores[0].fscore[f2]);
      smax = std::max(smax, again.judged->scores[0].fscore[f2]);
    }
  }
  first.row.insert({{"repeat_faces_min", std::to_string(fmin)},
                    {"repeat_faces_max", std::to_string(fmax)},
                    {"repeat_ref_fscore_2cm_min", format_fixed(smin, 4)},
                    {"repeat_ref_fscore_2cm_max", format_fixed(smax, 4)}});
}

Meshed mesh_algorithm(const std::string& algorithm, const MeshInput& in, const std::vector<JudgeReference>& refs,
                      const MeshContext& c) {
  const std::string stem = in.stem + "__" + algorithm;
  Meshed m;
  try {
    m = mesh_once(algorithm, in, refs, c);
    record_repeats(m, in, refs, c);
    std::vector<VertexProperty> error;
    if (m.judged) error.push_back({"error_m", m.judged->vertex_error_m});
    write_ply_mesh((fs::path(c.out_dir) / (stem + ".ply")).string(), m.mesh.vertices, m.mesh.faces, error);
    m.row["mesh"] = stem + ".ply";
    std::cerr << stem << ": " << m.row["vertices"] << " vertices, " << m.row["faces"] << " faces, " << m.row["mesh_s"]
              << " s\n";
  } catch (const std::exception& e) {
    m = Meshed{};
    m.algorithm = algorithm;
    m.row = {{"status", "failed"}, {"note", plain_message(e.what())}};
    std::cerr << "error: " << stem << ": " << m.row["note"] << "\n";
  }
  m.row.insert({{"method", in.method},
                {"dataset", in.dataset},
                {"algorithm", algorithm},
                {"poses", in.poses},
                {"map", in.map_path},
                {"frames", in.seq ? std::to_string(in.frames.size()) : ""}});
  return m;
}

double metric_of(const ReconstructionScores& s, const std::string& name) {
  if (name == "acc_mean_m") return s.accuracy_mean_m;
  if (name == "comp_mean_m") return s.completion_mean_m;
  for (size_t k = 0; k < s.thresholds_m.size(); ++k)
    if (name == "fscore_" + threshold_name(s.thresholds_m[k])) return s.fscore[k];
  return NAN;
}

Interval interval_of(const ScoreIntervals& i, const std::string& name) {
  if (name == "acc_mean_m") return i.accuracy_mean;
  if (name == "comp_mean_m") return i.completion_mean;
  const auto& tau = reconstruction_thresholds_m();
  for (size_t k = 0; k < tau.size(); ++k)
    if (name == "fscore_" + threshold_name(tau[k])) return i.fscore.at(k);
  return {NAN, NAN};
}

/// mesher_comparison.csv's rows of one pair against every reference.
void compare_pair(const Meshed& a, const Meshed& b, const std::vector<JudgeReference>& refs, const GroupIntervals& g,
                  std::pair<size_t, size_t> pair, MeshRow base, std::vector<MeshRow>& out) {
  for (size_t r = 0; r < refs.size(); ++r)
    for (const auto& metric : compared_metrics()) {
      if (!refs[r].accuracy && metric != "comp_mean_m") continue;
      const double va = metric_of(a.judged->scores[r], metric), vb = metric_of(b.judged->scores[r], metric);
      const Interval d = interval_of(g.per_reference[r].differences.at(pair), metric);
      const bool lower_better = metric.rfind("fscore", 0) != 0;
      std::string closer = "neither";
      if (d.lo > 0) closer = lower_better ? "b" : "a";
      if (d.hi < 0) closer = lower_better ? "a" : "b";
      MeshRow row = base;
      row.insert({{"reference", refs[r].prefix},
                  {"a", a.algorithm},
                  {"b", b.algorithm},
                  {"metric", metric},
                  {"a_value", format_fixed(va, 5)},
                  {"b_value", format_fixed(vb, 5)},
                  {"difference", format_fixed(va - vb, 5)},
                  {"lo", format_fixed(d.lo, 5)},
                  {"hi", format_fixed(d.hi, 5)},
                  {"closer", closer}});
      out.push_back(row);
    }
}

}  // namespace

MeshedGroup mesh_group(const MeshInput& input, const std::vector<std::string>& algorithms,
                       const std::vector<JudgeReference>& references, const MeshContext& c) {
  std::vector<Meshed> meshed;
  for (const auto& a : algorithms) meshed.push_back(mesh_algorithm(a, input, references, c));
  std::vector<const JudgedMesh*> judged;
  std::vector<size_t> of;  // index into `meshed` of each judged mesh
  for (size_t i = 0; i < meshed.size(); ++i)
    if (meshed[i].ok && meshed[i].judged) judged.push_back(&*meshed[i].judged), of.push_back(i);
  std::vector<std::pair<size_t, size_t>> pairs;  // deterministic CGAL mesher vs TSDF, as indices into `judged`
  for (size_t b = 0; b < of.size(); ++b)
    if (meshed[of[b]].algorithm == "tsdf")
      for (size_t a = 0; a < of.size(); ++a)
        if (meshed[of[a]].algorithm == "advancing_front" || meshed[of[a]].algorithm == "scale_space")
          pairs.push_back({a, b});
  MeshedGroup out;
  const GroupIntervals g = judged.empty() ? GroupIntervals{}
                                          : group_intervals(judged, references, pairs, c.review.block_m,
                                                            c.review.resamples, c.options->seed);
  for (size_t j = 0; j < judged.size(); ++j) {
    MeshRow& row = meshed[of[j]].row;
    for (size_t r = 0; r < references.size(); ++r)
      row.merge(score_columns(references[r], judged[j]->scores[r], g.per_reference[r].scores[j]));
    row["metrics_s"] = format_fixed(judged[j]->seconds + g.seconds / double(judged.size()), 3);
  }
  for (const auto& p : pairs)
    compare_pair(meshed[of[p.first]], meshed[of[p.second]], references, g, p,
                 {{"dataset", input.dataset}, {"method", input.method}, {"poses", input.poses}}, out.comparisons);
  for (auto& m : meshed) {
    out.files[m.algorithm] = {{"ply", m.row.count("mesh") ? m.row["mesh"] : ""},
                              {"error", m.judged ? "true" : "false"},
                              {"status", m.row["status"]},
                              {"note", m.row.count("note") ? m.row["note"] : ""}};
    if (m.algorithm == c.review.sheet_mesher) {
      if (m.ok)
        out.sheet_mesh = std::move(m.mesh),
        out.sheet_error_m = m.judged ? m.judged->vertex_error_m : std::vector<float>{};
      else
        out.sheet_why = m.row["note"];
      if (m.ok && m.judged) out.sheet_fscore_2cm = m.judged->scores[0].fscore[1];
    }
    out.rows.push_back(std::move(m.row));
  }
  return out;
}

}  // namespace rgbd
