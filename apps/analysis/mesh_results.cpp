#include "apps/analysis/mesh_results.hpp"

#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "algorithms/blocks/meshing/cloud_io.hpp"
#include "algorithms/blocks/meshing/mesh_preview.hpp"
#include "apps/analysis/map_fusion.hpp"
#include "apps/analysis/mesh_index.hpp"
#include "apps/analysis/mesh_jobs.hpp"
#include "apps/analysis/mesh_pictures.hpp"
#include "apps/analysis/mesh_truth.hpp"
#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/results/experiment.hpp"
#include "harness/results/mesh_schema.hpp"
#include "harness/results/result_maps.hpp"
#include "harness/synth/generator.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;
const std::vector<std::string> kAlgorithms = {"advancing_front", "scale_space", "poisson"};

/// Everything the review of one folder writes besides the meshes themselves.
struct ReviewOutputs {
  std::vector<MeshRow> rows, comparisons;
  nlohmann::json settings, datasets = nlohmann::json::object();
  MeshSummary summary;
};

/// A map that could not be reviewed at all: one failed row with the reason.
void record_failure(const MapFile& map, const std::string& why, ReviewOutputs& out) {
  out.rows.push_back(
      {{"method", map.method}, {"dataset", map.dataset}, {"algorithm", ""}, {"status", "failed"}, {"note", why}});
  ++out.summary.failed;
}

void count(const MeshedGroup& g, ReviewOutputs& out) {
  for (const auto& r : g.rows) (r.at("status") == "ok" ? out.summary.meshed : out.summary.failed)++;
  out.rows.insert(out.rows.end(), g.rows.begin(), g.rows.end());
  out.comparisons.insert(out.comparisons.end(), g.comparisons.begin(), g.comparisons.end());
}

void write_table(const std::string& path, const TableSchema& schema, const std::vector<MeshRow>& rows) {
  std::vector<std::string> columns;
  for (const auto& c : schema.columns) columns.push_back(c.name);
  for (const auto& r : rows) check_row(schema, r);
  write_file_atomic(path, to_csv(table_from_rows(rows, columns)));
}

void write_outputs(const std::string& out_dir, const ReviewOutputs& out) {
  write_table((fs::path(out_dir) / "mesh_stats.csv").string(), mesh_stats_schema(), out.rows);
  write_table((fs::path(out_dir) / "mesher_comparison.csv").string(), mesher_comparison_schema(), out.comparisons);
  if (!out.datasets.empty()) write_mesh_index(out_dir, out.settings, out.datasets);
  write_mesh_page(fs::path(out_dir).parent_path().string());
}

/// The folder's map: section (its tsdf and review settings); the defaults when there is none.
MapSettings folder_map_settings(const std::string& dir, const std::string& data_root) {
  const fs::path config = fs::path(dir) / "config.yaml";
  if (!fs::exists(config)) return {};
  const Experiment ex = load_experiment(config.string(), data_root, (fs::path(dir) / "data").string());
  for (const auto& s : ex.step_sections)
    if (s.name == "map") return parse_map_settings(s.yaml, config.string() + ".map");
  return {};
}

/// The exact surface of a room-* scene (the gt_* columns), or none.
std::optional<synth::Scene> box_room_of(const DatasetSpec& spec) {
  if (!spec.synthetic || spec.synthetic->scene.rfind("room-", 0) != 0) return std::nullopt;
  return synth::build_scene(synth::scene_config(*spec.synthetic));
}

std::vector<ColoredPoint> grey_points(const std::vector<Eigen::Vector3d>& points) {
  std::vector<ColoredPoint> out;
  for (const auto& p : points) out.push_back({p.cast<float>(), 160, 160, 160});
  return out;
}

/// The algorithms a map is meshed with: the ones asked for, and the TSDF where the experiment declares it.
std::vector<std::string> algorithms_for(const MeshContext& c, bool frames) {
  std::vector<std::string> a = c.options->algorithms;
  if (c.tsdf && frames) a.push_back("tsdf");
  return a;
}

/// What the review declared, as index.json's `settings` (the report states them from here).
nlohmann::json settings_json(const MeshContext& c, const MapSettings& m) {
  const ReviewSettings& r = c.review;
  nlohmann::json tsdf = nullptr;
  if (c.tsdf)
    tsdf = {{"voxel_m", c.tsdf->voxel}, {"sdf_trunc_m", c.tsdf->sdf_trunc}, {"max_depth_m", c.tsdf->max_depth}};
  return {{"algorithms", c.options->algorithms},
          {"max_edge_m", c.options->max_edge},
          {"seed", c.options->seed},
          {"sheet_mesher", r.sheet_mesher},
          {"samples_per_m2", r.samples_per_m2},
          {"accuracy_samples_per_m2", r.accuracy_samples_per_m2},
          {"block_m", r.block_m},
          {"resamples", r.resamples},
          {"thresholds_m", reconstruction_thresholds_m()},
          {"heatmap_max_m", r.heatmap_max_m},
          {"poisson_repeats", r.poisson_repeats},
          {"tsdf", tsdf},
          {"map",
           {{"min_translation_m", m.min_translation},
            {"voxel_m", m.voxel},
            {"pixel_stride", m.pixel_stride},
            {"max_depth_m", m.max_depth}}}};
}

/// One dataset's pictures: the sheet rows and slice panels, collected as its maps are meshed.
struct DatasetPictures {
  std::optional<ReviewViews> views;
  std::vector<SheetRow> rows;
  std::vector<SlicePanel> slices;
  std::vector<Pose> cameras;
};

void add_sheet_row(const MeshedGroup& g, const std::string& label, const MeshContext& c, DatasetPictures& pictures) {
  if (!c.options->preview || !pictures.views) return;
  std::vector<std::string> lines = {label, c.review.sheet_mesher};
  if (std::isfinite(g.sheet_fscore_2cm)) lines.push_back("F-score 2 cm: " + format_fixed(g.sheet_fscore_2cm, 3));
  if (!g.sheet_mesh) {
    SheetRow row;
    row.label = lines;
    row.why = g.sheet_why.empty() ? "no " + c.review.sheet_mesher + " mesh" : g.sheet_why;
    pictures.rows.push_back(row);
    return;
  }
  pictures.rows.push_back(render_row(lines, *g.sheet_mesh, g.sheet_error_m, *pictures.views, c.review.heatmap_max_m));
}

void write_pictures(const std::string& dataset, const DatasetPictures& p, const MeshContext& c, nlohmann::json& entry) {
  if (!c.options->preview || !p.views || p.rows.empty()) return;
  fs::create_directories(fs::path(c.out_dir) / "pictures");
  const std::string stem = "pictures/" + dataset + "__" + c.review.sheet_mesher;
  const std::string title = dataset + ": " + c.review.sheet_mesher + " meshes, the every-frame reference first";
  write_picture((fs::path(c.out_dir) / (stem + "__shaded.png")).string(),
                contact_sheet(title + " (shaded)", p.rows, *p.views, false, c.review.heatmap_max_m));
  write_picture(
      (fs::path(c.out_dir) / (stem + "__error.png")).string(),
      contact_sheet(title + " (distance to each row's reference)", p.rows, *p.views, true, c.review.heatmap_max_m));
  entry["pictures"] = {{"shaded", indexed(stem + "__shaded.png")}, {"error", indexed(stem + "__error.png")}};
  const auto slice = c.review.slice_m.find(dataset);
  if (slice == c.review.slice_m.end() || p.slices.empty()) return;
  const std::string path = "pictures/" + dataset + "__slice.png";
  write_picture((fs::path(c.out_dir) / path).string(),
                slice_overlay(dataset + ": top-down slice through each map and its reference", p.slices, c.review.up,
                              horizontal_forward(p.cameras, c.review.up), slice->second, 0.04));
  entry["pictures"]["slice"] = indexed(path);
  entry["slice"] = {{"height_m", slice->second}, {"thickness_m", 0.04}};
}

}  // namespace

namespace {

/// What every map of one dataset is judged against besides its own reference.
struct DatasetReferences {
  DatasetTruth truth;
  JudgeReference all;
  std::optional<JudgeReference> true_surface;
  std::optional<synth::Scene> box_room;
};

std::vector<JudgeReference> references_with(const JudgeReference& own, const DatasetReferences& d) {
  std::vector<JudgeReference> refs = {own, d.all};
  if (d.true_surface) refs.push_back(*d.true_surface);
  return refs;
}

void write_points(const std::string& out_dir, const std::string& name, const std::vector<ColoredPoint>& points) {
  fs::create_directories(fs::path(out_dir) / "points");
  write_ply((fs::path(out_dir) / "points" / name).string(), points);
}

/// The every-frame reference meshed by every mesher, judged against itself (the floor of each mesher).
nlohmann::json review_reference(const DatasetReferences& d, const MeshContext& c, DatasetPictures& pictures,
                                ReviewOutputs& out) {
  const std::string name = d.truth.spec.name, points = "points/reference__" + name + ".ply";
  write_points(c.out_dir, "reference__" + name + ".ply", d.truth.reference);
  MeshInput in{"reference", name, "true", points, "reference__" + name};
  in.points = d.truth.reference;
  in.cameras = d.truth.cameras;
  in.seq = &d.truth.seq;
  in.frames = d.truth.frames;
  in.frame_poses = d.truth.cameras;
  in.box_room = d.box_room ? &*d.box_room : nullptr;
  const JudgeReference own{"ref", d.all.points, d.all.tree, true};
  const MeshedGroup g = mesh_group(in, algorithms_for(c, true), references_with(own, d), c);
  count(g, out);
  add_sheet_row(g, "reference (every frame)", c, pictures);
  pictures.slices.push_back({"reference (every frame)", d.all.points, {}});
  Trajectory truth;
  for (size_t i = 0; i < d.truth.frames.size(); ++i)
    truth.push_back({d.truth.seq.frames[d.truth.frames[i]].stamp, d.truth.cameras[i]});
  const std::string gt = "trajectories/" + name + "__groundtruth.txt";
  fs::create_directories(fs::path(c.out_dir) / "trajectories");
  write_file_atomic((fs::path(c.out_dir) / gt).string(), format_tum_trajectory(truth));
  return {{"label", "reference (every frame)"},
          {"points", indexed(points)},
          {"frames", d.truth.frames.size()},
          {"meshes", meshes_json(g.files)},
          {"trajectory", indexed(gt)}};
}

void write_trajectories(const std::string& out_dir, const std::string& stem, const MethodFrames& m,
                        nlohmann::json& entry) {
  fs::create_directories(fs::path(out_dir) / "trajectories");
  const std::string est = "trajectories/" + stem + "__estimated.txt", gt = "trajectories/" + stem + "__groundtruth.txt";
  write_file_atomic((fs::path(out_dir) / est).string(), format_tum_trajectory(m.placed));
  write_file_atomic((fs::path(out_dir) / gt).string(), format_tum_trajectory(m.truth_at_stamps));
  entry["trajectory"] = indexed(est);  // TUM, placed like the meshes
  entry["groundtruth"] = indexed(gt);  // the true pose at each of its stamps
}

/// One method's map: placed, meshed by every mesher, its reference meshed by the sheet's mesher and the TSDF.
nlohmann::json review_method(const MapFile& map, const DatasetReferences& d, const MapSettings& settings,
                             const MeshContext& c, DatasetPictures& pictures, ReviewOutputs& out) {
  const std::string stem = map.method + "__" + map.dataset;
  const MethodFrames m = method_frames(map, d.truth, settings);
  if (!m.note.empty()) std::cerr << "warning: " << stem << ": " << m.note << "\n";
  write_points(c.out_dir, stem + "__map.ply", m.map);
  write_points(c.out_dir, stem + "__reference.ply", m.reference);
  nlohmann::json entry = {{"map", indexed("points/" + stem + "__map.ply")},
                          {"reference_points", indexed("points/" + stem + "__reference.ply")},
                          {"frames", m.frames.size()},
                          {"anchor", matrix_json(m.anchor)},
                          {"note", m.note}};
  write_trajectories(c.out_dir, stem, m, entry);
  const auto refs = references_with(judge_reference("ref", positions(m.reference)), d);
  MeshInput in{map.method, map.dataset, "estimated", map.map, stem};
  in.points = m.map;
  for (const auto& p : m.placed) in.cameras.push_back(p.pose);
  in.seq = &d.truth.seq;
  in.frames = m.frames;
  in.frame_poses = m.estimated;
  in.box_room = d.box_room ? &*d.box_room : nullptr;
  MeshedGroup g = mesh_group(in, algorithms_for(c, true), refs, c);
  for (auto& r : g.rows) r["note"] += (r["note"].empty() || m.note.empty() ? "" : "; ") + m.note;
  count(g, out);
  add_sheet_row(g, map.method, c, pictures);
  pictures.slices.push_back({map.method, refs[0].points, positions(m.map)});
  // Its reference through the sheet's mesher and the TSDF: what the same frames give with the true poses.
  MeshInput truth_in = in;
  truth_in.poses = "true";
  truth_in.stem = stem + "__true";
  truth_in.map_path = "points/" + stem + "__reference.ply";
  truth_in.points = m.reference;
  truth_in.cameras = m.truth;
  truth_in.frame_poses = m.truth;
  std::vector<std::string> truth_algorithms = {c.review.sheet_mesher};
  if (c.tsdf && c.review.sheet_mesher != "tsdf") truth_algorithms.push_back("tsdf");
  const MeshedGroup t =
      m.truth.size() == m.frames.size() ? mesh_group(truth_in, truth_algorithms, refs, c) : MeshedGroup{};
  count(t, out);
  entry["meshes"] = meshes_json(g.files);
  entry["reference_meshes"] = meshes_json(t.files);  // its frames with their true poses
  return entry;
}

}  // namespace

namespace {

/// A dataset without ground truth: its maps meshed as they are (in the estimate's frame), without references.
void mesh_without_truth(const std::vector<MapFile>& maps, const std::string& why, const MeshContext& c,
                        ReviewOutputs& out) {
  for (const auto& map : maps) {
    MeshInput in{map.method, map.dataset, "estimated", map.map, map.method + "__" + map.dataset};
    try {
      in.points = blocks::read_colored_cloud(map.map);
      for (const auto& p : read_tum_trajectory(map.trajectory)) in.cameras.push_back(p.pose);
    } catch (const std::exception& e) {
      if (in.points.empty()) {
        record_failure(map, plain_message(e.what()), out);
        continue;
      }
      std::cerr << "warning: " << map.trajectory << ": " << plain_message(e.what()) << "; normals face the origin\n";
    }
    MeshedGroup g = mesh_group(in, c.options->algorithms, {}, c);
    for (auto& r : g.rows) r["note"] += (r["note"].empty() ? "" : "; ") + ("no reference: " + why);
    count(g, out);
  }
}

void review_dataset(const DatasetSpec& spec, const std::vector<MapFile>& maps, const MapSettings& settings,
                    const MeshContext& c, ReviewOutputs& out) {
  DatasetReferences d;
  try {
    d.truth = dataset_truth(spec, settings, c.review.samples_per_m2, c.options->seed, c.threads);
  } catch (const std::exception& e) {
    std::cerr << "warning: " << spec.name << ": " << plain_message(e.what()) << " (meshed without references)\n";
    return mesh_without_truth(maps, plain_message(e.what()), c, out);
  }
  std::cerr << spec.name << ": every-frame reference of " << d.truth.frames.size() << " frames, "
            << d.truth.reference.size() << " points (" << d.truth.reference_s << " s); true surface "
            << d.truth.visible_surface.size() << " samples (" << d.truth.surface_s << " s)\n";
  d.all = judge_reference("all", positions(d.truth.reference), false);
  nlohmann::json entry = {{"heatmap", {{"lo_m", 0.0}, {"hi_m", c.review.heatmap_max_m}, {"colormap", "turbo"}}},
                          {"timing", {{"reference_s", d.truth.reference_s}, {"true_surface_s", d.truth.surface_s}}},
                          {"true_surface", nullptr},
                          {"true_surface_note", d.truth.surface_note}};
  if (!d.truth.visible_surface.empty()) {
    d.true_surface = judge_reference("true", d.truth.visible_surface);
    write_points(c.out_dir, "true_surface__" + spec.name + ".ply", grey_points(d.truth.visible_surface));
    entry["true_surface"] = {{"points", indexed("points/true_surface__" + spec.name + ".ply")}};
  }
  d.box_room = box_room_of(spec);
  DatasetPictures pictures;
  pictures.cameras = d.truth.cameras;
  pictures.views =
      review_views(d.truth.cameras, d.all.points, c.review.up, c.review.panel_width, c.review.panel_height);
  entry["views"] = views_json(*pictures.views);
  entry["references"] = nlohmann::json::array({review_reference(d, c, pictures, out)});
  entry["methods"] = nlohmann::json::object();
  for (const auto& map : maps) {
    try {
      entry["methods"][map.method] = review_method(map, d, settings, c, pictures, out);
    } catch (const std::exception& e) {
      record_failure(map, plain_message(e.what()), out);
      std::cerr << "error: " << map.method << " on " << map.dataset << ": " << plain_message(e.what()) << "\n";
    }
  }
  write_pictures(spec.name, pictures, c, entry);
  out.datasets[spec.name] = entry;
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
  for (const auto& m : maps)
    if (m.method == "reference")
      throw InputError(results_dir + ": a method is labelled 'reference', the name the review gives its references");
  const MapSettings settings = folder_map_settings(results_dir, data_root);
  const auto datasets = results_datasets(results_dir, data_root);
  MeshContext c{&o, settings.tsdf, settings.review, (fs::path(results_dir) / "meshes").string(), o.threads};
  fs::create_directories(c.out_dir);
  ReviewOutputs out;
  out.summary.out_dir = c.out_dir;
  out.settings = settings_json(c, settings);
  std::map<std::string, std::vector<MapFile>> by_dataset;
  for (const auto& m : maps) by_dataset[m.dataset].push_back(m);
  for (const auto& [name, of] : by_dataset) {
    const auto ds = datasets.find(name);
    if (ds == datasets.end())
      mesh_without_truth(of, "dataset " + name + " is not in the folder's config.yaml", c, out);
    else
      review_dataset(ds->second, of, settings, c, out);
    write_outputs(c.out_dir, out);  // after every dataset: an interrupted run keeps what it did
  }
  return out.summary;
}

MeshSummary mesh_cloud(const std::string& cloud_path, const std::string& out_dir, const MeshOptions& o) {
  check_mesh_algorithms(o.algorithms);
  if (o.viewpoint.size() != 3) throw ConfigError("mesh --viewpoint: expected three numbers x,y,z");
  MeshContext c{&o, std::nullopt, ReviewSettings{}, (fs::path(out_dir) / "meshes").string(), o.threads};
  c.review.sheet_mesher = o.algorithms.front();  // the preview's mesh
  fs::create_directories(c.out_dir);
  const std::string name = fs::path(cloud_path).stem().string();
  MeshInput in{name, "cloud", "estimated", cloud_path, name + "__cloud"};
  in.viewpoint = Eigen::Vector3f(float(o.viewpoint[0]), float(o.viewpoint[1]), float(o.viewpoint[2]));
  ReviewOutputs out;
  out.summary.out_dir = c.out_dir;
  try {
    in.points = blocks::read_colored_cloud(cloud_path);
  } catch (const std::exception& e) {
    out.rows.push_back({{"method", name},
                        {"dataset", "cloud"},
                        {"algorithm", o.algorithms.front()},
                        {"status", "failed"},
                        {"note", plain_message(e.what())},
                        {"map", cloud_path}});
    ++out.summary.failed;
    write_outputs(c.out_dir, out);
    return out.summary;
  }
  MeshedGroup g = mesh_group(in, o.algorithms, {}, c);
  if (o.preview && g.sheet_mesh) {
    const std::string png = in.stem + "__" + c.review.sheet_mesher + ".png";
    const std::string why = blocks::MeshPreview{}.render(*g.sheet_mesh, blocks::views_from_cameras({}),
                                                         (fs::path(c.out_dir) / png).string());
    for (auto& r : g.rows)
      if (r["algorithm"] == c.review.sheet_mesher)
        (why.empty() ? r["preview"] : r["note"]) = why.empty() ? png : "no preview: " + why;
  }
  count(g, out);
  write_outputs(c.out_dir, out);
  return out.summary;
}

}  // namespace rgbd
