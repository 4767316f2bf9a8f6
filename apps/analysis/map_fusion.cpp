#include "apps/analysis/map_fusion.hpp"

#include "algorithms/blocks/mapping/fuse_map.hpp"
#include "algorithms/blocks/mapping/greedy_triangulation.hpp"
#include "harness/io/ply_writer.hpp"
#include "harness/results/yaml_fields.hpp"

namespace rgbd {
namespace {

class MapFusionStep : public CellStep {
 public:
  explicit MapFusionStep(MapSettings settings) : settings_(std::move(settings)) {}
  std::string output(const CellKey& key) const override { return ResultsFolder::map_name(key); }
  void run(const Sequence& seq, CellResult& cell, const std::string& path) const override {
    write_fused_map(settings_, seq, cell, path);
  }

 private:
  MapSettings settings_;
};

}  // namespace

MapSettings parse_map_settings(const std::string& yaml, const std::string& w) {
  using yaml_fields::get;
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError(w + ": not valid YAML: " + e.what());
  }
  yaml_fields::check_keys(
      node, w, {"min_translation", "voxel", "pixel_stride", "max_depth", "mesh", "mesh_radius", "tsdf", "review"});
  MapSettings m;
  m.min_translation = get<double>(node, "min_translation", w, m.min_translation);
  m.voxel = get<double>(node, "voxel", w, m.voxel);
  m.pixel_stride = get<int>(node, "pixel_stride", w, m.pixel_stride);
  m.max_depth = get<double>(node, "max_depth", w, m.max_depth);
  m.mesh = get<std::string>(node, "mesh", w, m.mesh);
  m.mesh_radius = get<double>(node, "mesh_radius", w, m.mesh_radius);
  if (node["tsdf"]) m.tsdf = parse_tsdf_settings(node["tsdf"], w + ".tsdf");
  if (node["review"]) m.review = parse_review_settings(node["review"], w + ".review");
  if (m.voxel <= 0 || m.pixel_stride < 1) throw ConfigError(w + ": need voxel > 0 and pixel_stride >= 1");
  if (!m.mesh.empty() && m.mesh != "greedy_projection")
    throw ConfigError(w + ".mesh: unknown mesher '" + m.mesh + "'; known: greedy_projection");
  return m;
}

void write_fused_map(const MapSettings& m, const Sequence& seq, CellResult& cell, const std::string& path) {
  std::vector<size_t> frame_of_pose;  // trajectory entries are the frames that prepared, in order
  for (const auto& f : cell.frames)
    if (f.ok) frame_of_pose.push_back(f.index);
  std::vector<Pose> poses;
  for (const auto& p : cell.trajectory) poses.push_back(p.pose);
  blocks::MapFusion fusion{{m.min_translation, m.voxel, m.pixel_stride, m.max_depth}};
  const auto r = fusion.fuse(
      poses, [&](size_t i) { return load_frame(seq, frame_of_pose.at(i)); }, seq.intrinsics);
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

void register_analysis_steps(CellStepRegistry& steps) {
  steps.add("map", [](const std::string& yaml, const std::string& where) -> std::unique_ptr<CellStep> {
    return std::make_unique<MapFusionStep>(parse_map_settings(yaml, where));
  });
}

}  // namespace rgbd
