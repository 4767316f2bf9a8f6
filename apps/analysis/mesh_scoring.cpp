#include "apps/analysis/mesh_scoring.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "algorithms/blocks/meshing/mesh_stats.hpp"
#include "harness/core/timing.hpp"
#include "harness/io/csv.hpp"

namespace rgbd {
namespace {

std::string metres(double v) { return std::isfinite(v) ? format_fixed(v, 5) : ""; }
std::string share(double v) { return std::isfinite(v) ? format_fixed(v, 4) : ""; }

void put(std::map<std::string, std::string>& row, const std::string& name, double value, const Interval& i,
         bool in_metres) {
  const std::string unit = in_metres ? "_m" : "";
  auto text = in_metres ? metres : share;
  row[name + unit] = text(value);
  row[name + "_lo" + unit] = text(i.lo);
  row[name + "_hi" + unit] = text(i.hi);
}

}  // namespace

std::vector<Eigen::Vector3d> positions(const std::vector<ColoredPoint>& points) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(p.xyz.cast<double>());
  return out;
}

JudgeReference judge_reference(const std::string& prefix, std::vector<Eigen::Vector3d> points, bool accuracy) {
  blocks::sort_spatially(points);
  JudgeReference r{prefix, std::move(points), nullptr, accuracy};
  r.tree = std::make_shared<blocks::NearestPoints>(r.points);
  return r;
}

JudgedMesh judge_mesh(const blocks::SurfaceMesh& mesh, const std::vector<JudgeReference>& references,
                      const JudgeSetting& setting) {
  Stopwatch watch;
  JudgedMesh j;
  double area = 0;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices[f.v[0]].xyz.cast<double>();
    area +=
        0.5 * (mesh.vertices[f.v[1]].xyz.cast<double>() - a).cross(mesh.vertices[f.v[2]].xyz.cast<double>() - a).norm();
  }
  j.samples = blocks::sample_surface(mesh, size_t(std::llround(area * setting.samples_per_m2)), setting.seed);
  // The samples are independent draws, so their first share is itself a uniform sample.
  const size_t n_accuracy = std::min(j.samples.size(), size_t(std::llround(area * setting.accuracy_samples_per_m2)));
  j.accuracy_samples.assign(j.samples.begin(), j.samples.begin() + long(n_accuracy));
  blocks::sort_spatially(j.samples);
  blocks::sort_spatially(j.accuracy_samples);
  const blocks::NearestPoints samples(j.samples);
  for (const auto& ref : references) {
    j.accuracy_m.push_back(ref.accuracy ? ref.tree->distances(j.accuracy_samples, setting.threads)
                                        : std::vector<double>{});
    j.completion_m.push_back(samples.distances(ref.points, setting.threads));
    j.scores.push_back(
        reconstruction_scores(j.accuracy_m.back(), j.completion_m.back(), reconstruction_thresholds_m()));
  }
  if (!references.empty()) {
    const auto vertex = references.front().tree->distances(positions(mesh.vertices), setting.threads);
    j.vertex_error_m.assign(vertex.begin(), vertex.end());
  }
  j.seconds = watch.elapsed_ms() / 1000;
  return j;
}

GroupIntervals group_intervals(const std::vector<const JudgedMesh*>& meshes,
                               const std::vector<JudgeReference>& references,
                               const std::vector<std::pair<size_t, size_t>>& pairs, double block_m, int resamples,
                               uint64_t seed) {
  Stopwatch watch;
  GroupIntervals g;
  for (size_t r = 0; r < references.size(); ++r) {
    // One grid per reference and group: the blocks a resample draws are the ones these samples occupy.
    SpatialBlocks grid(block_m);
    const auto reference_blocks = grid.ids(references[r].points);
    std::vector<BlockedScores> inputs;
    for (const JudgedMesh* m : meshes)
      inputs.push_back({m->accuracy_m[r], m->completion_m[r],
                        references[r].accuracy ? grid.ids(m->accuracy_samples) : std::vector<uint32_t>{},
                        reference_blocks});
    BootstrapSetting setting;
    setting.blocks = grid.size();
    setting.resamples = resamples;
    setting.seed = seed;
    g.per_reference.push_back(bootstrap_reconstruction(inputs, reconstruction_thresholds_m(), setting, pairs));
  }
  g.seconds = watch.elapsed_ms() / 1000;
  return g;
}

std::map<std::string, std::string> score_columns(const JudgeReference& ref, const ReconstructionScores& s,
                                                 const ScoreIntervals& i) {
  const std::string& p = ref.prefix;
  std::map<std::string, std::string> row;
  row[p + "_points"] = std::to_string(s.completion_samples);
  if (ref.accuracy) {
    put(row, p + "_acc_mean", s.accuracy_mean_m, i.accuracy_mean, true);
    put(row, p + "_acc_median", s.accuracy_median_m, i.accuracy_median, true);
  }
  put(row, p + "_comp_mean", s.completion_mean_m, i.completion_mean, true);
  put(row, p + "_comp_median", s.completion_median_m, i.completion_median, true);
  for (size_t k = 0; k < s.thresholds_m.size(); ++k) {
    const std::string tau = threshold_name(s.thresholds_m[k]);
    if (ref.accuracy) put(row, p + "_precision_" + tau, s.precision[k], i.precision.at(k), false);
    put(row, p + "_recall_" + tau, s.recall[k], i.recall.at(k), false);
    if (ref.accuracy) put(row, p + "_fscore_" + tau, s.fscore[k], i.fscore.at(k), false);
  }
  return row;
}

}  // namespace rgbd
