#include "apps/analysis/mesh_review_settings.hpp"

#include "harness/results/yaml_fields.hpp"

namespace rgbd {

namespace {

std::map<std::string, double> heights_by_dataset(const YAML::Node& node, const std::string& key, const std::string& w) {
  std::map<std::string, double> out;
  if (!node[key]) return out;
  if (!node[key].IsMap()) throw ConfigError(w + "." + key + ": expected a mapping of dataset name to height (m)");
  for (const auto& kv : node[key]) {
    const std::string dataset = kv.first.as<std::string>();
    out[dataset] = yaml_fields::get<double>(node[key], dataset, w + "." + key, 0.0);
  }
  return out;
}

}  // namespace

ReviewSettings parse_review_settings(const YAML::Node& node, const std::string& w) {
  using yaml_fields::get;
  yaml_fields::check_keys(node, w,
                          {"sheet_mesher", "samples_per_m2", "accuracy_samples_per_m2", "block_m", "resamples",
                           "heatmap_max_cm", "poisson_repeats", "up", "slice_m", "panel"});
  ReviewSettings r;
  r.sheet_mesher = get<std::string>(node, "sheet_mesher", w, r.sheet_mesher);
  r.samples_per_m2 = get<double>(node, "samples_per_m2", w, r.samples_per_m2);
  r.accuracy_samples_per_m2 = get<double>(node, "accuracy_samples_per_m2", w, r.accuracy_samples_per_m2);
  if (!(r.accuracy_samples_per_m2 > 0) || r.accuracy_samples_per_m2 > r.samples_per_m2)
    throw ConfigError(w + ".accuracy_samples_per_m2: need 0 < accuracy_samples_per_m2 <= samples_per_m2");
  r.block_m = get<double>(node, "block_m", w, r.block_m);
  r.resamples = get<int>(node, "resamples", w, r.resamples);
  r.heatmap_max_m = get<double>(node, "heatmap_max_cm", w, r.heatmap_max_m * 100) / 100;
  r.poisson_repeats = get<int>(node, "poisson_repeats", w, r.poisson_repeats);
  const auto up = get<std::vector<double>>(node, "up", w, {r.up.x(), r.up.y(), r.up.z()});
  if (up.size() != 3 || Eigen::Vector3d(up[0], up[1], up[2]).norm() < 1e-9)
    throw ConfigError(w + ".up: expected a non-zero direction [x, y, z]");
  r.up = Eigen::Vector3d(up[0], up[1], up[2]).normalized();
  r.slice_m = heights_by_dataset(node, "slice_m", w);
  const auto panel = get<std::vector<int>>(node, "panel", w, {r.panel_width, r.panel_height});
  if (panel.size() != 2 || panel[0] < 64 || panel[1] < 48 || panel[0] > 2048 || panel[1] > 2048)
    throw ConfigError(w + ".panel: expected [width, height] in pixels, 64 x 48 to 2048 x 2048");
  r.panel_width = panel[0], r.panel_height = panel[1];
  if (r.sheet_mesher != "advancing_front" && r.sheet_mesher != "scale_space" && r.sheet_mesher != "poisson" &&
      r.sheet_mesher != "tsdf")
    throw ConfigError(w + ".sheet_mesher: '" + r.sheet_mesher +
                      "'; known: advancing_front, scale_space, poisson, tsdf");
  if (!(r.samples_per_m2 > 0) || !(r.block_m > 0) || r.resamples < 0 || !(r.heatmap_max_m > 0) || r.poisson_repeats < 1)
    throw ConfigError(
        w + ": need samples_per_m2 > 0, block_m > 0, resamples >= 0, heatmap_max_cm > 0, poisson_repeats >= 1");
  return r;
}

blocks::TsdfIntegration::Setting parse_tsdf_settings(const YAML::Node& node, const std::string& w) {
  using yaml_fields::get;
  yaml_fields::check_keys(node, w, {"voxel", "sdf_trunc", "max_depth"});
  blocks::TsdfIntegration::Setting t;
  t.voxel = get<double>(node, "voxel", w, t.voxel);
  t.sdf_trunc = get<double>(node, "sdf_trunc", w, t.sdf_trunc);
  t.max_depth = get<double>(node, "max_depth", w, t.max_depth);
  if (!(t.voxel > 0) || !(t.sdf_trunc > t.voxel) || !(t.max_depth > 0))
    throw ConfigError(w + ": need voxel > 0, sdf_trunc > voxel and max_depth > 0");
  return t;
}

}  // namespace rgbd
