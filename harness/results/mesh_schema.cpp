#include "harness/results/mesh_schema.hpp"

#include "harness/io/markdown_table.hpp"
#include "harness/metrics/reconstruction.hpp"

namespace rgbd {
namespace {

constexpr bool kSameMesh = true, kTimedMesh = false;
const std::string kMeshRow = "mesh_algorithm (apps/analysis/mesh_jobs.cpp)";
const std::string kScoreRow = "score_columns (apps/analysis/mesh_scoring.cpp)";

/// The three columns of a value with its 95% block-bootstrap interval.
void with_interval(std::vector<ColumnSpec>& cols, const std::string& name, const std::string& unit,
                   const std::string& definition) {
  const std::string u = unit.empty() ? "" : "_" + unit;
  cols.push_back({name + u, "real", unit, kSameMesh, definition, kScoreRow});
  cols.push_back(
      {name + "_lo" + u, "real", unit, kSameMesh, "lower end of its 95% block-bootstrap interval", kScoreRow});
  cols.push_back({name + "_hi" + u, "real", unit, kSameMesh, "upper end of the same interval", kScoreRow});
}

/// Every score of one reference (prefix ref, all or true); completion's alone without accuracy.
void score_columns_of(std::vector<ColumnSpec>& cols, const std::string& p, const std::string& against,
                      bool accuracy = true) {
  cols.push_back({p + "_points", "int", "", kSameMesh, "points of " + against, kScoreRow});
  if (accuracy) {
    with_interval(cols, p + "_acc_mean", "m", "accuracy: mean distance of the mesh's samples to " + against);
    with_interval(cols, p + "_acc_median", "m",
                  "accuracy: median of the same distances (its interval from 0.5 mm histogram bins, interpolated)");
  }
  with_interval(cols, p + "_comp_mean", "m",
                "completion: mean distance of the points of " + against + " to the mesh's samples");
  with_interval(cols, p + "_comp_median", "m", "completion: median of the same distances");
  for (double tau : reconstruction_thresholds_m()) {
    const std::string t = threshold_name(tau);
    if (accuracy)
      with_interval(cols, p + "_precision_" + t, "", "share of the mesh's samples closer than " + t + " to " + against);
    with_interval(cols, p + "_recall_" + t, "",
                  "share of the points of " + against + " closer than " + t + " to the mesh");
    if (accuracy) with_interval(cols, p + "_fscore_" + t, "", "F-score at " + t + ": 2 P R / (P + R)");
  }
}

std::vector<ColumnSpec> mesh_columns() {
  std::vector<ColumnSpec> c = {
      {"method", "text", "", kSameMesh, "the method's label, or `reference` for the every-frame reference", kMeshRow},
      {"dataset", "text", "", kSameMesh, "the dataset's name in the experiment", kMeshRow},
      {"algorithm", "text", "", kSameMesh, "advancing_front, scale_space, poisson (CGAL) or tsdf (Open3D)", kMeshRow},
      {"poses", "text", "", kSameMesh,
       "estimated: the method's map; true: the same frames with their true poses (its reference)", kMeshRow},
      {"status", "text", "", kSameMesh, "ok or failed (note says why)", kMeshRow},
      {"note", "text", "", kSameMesh, "why it failed, or what weakens the row", kMeshRow},
      {"map", "text", "", kSameMesh, "the fused map meshed (path)", kMeshRow},
      {"mesh", "text", "", kSameMesh, "the PLY written, relative to meshes/ (vertex property error_m)", kMeshRow},
      {"preview", "text", "", kSameMesh, "a single cloud's PNG preview, relative to meshes/", kMeshRow},
      {"frames", "int", "", kSameMesh, "frames the map fused (the TSDF integrated the same ones)", kMeshRow},
      {"points", "int", "", kSameMesh, "points of the map meshed", kMeshRow},
      {"vertices", "int", "", kSameMesh, "vertices of the mesh", kMeshRow},
      {"faces", "int", "", kSameMesh, "triangles of the mesh", kMeshRow},
      {"boundary_edges", "int", "", kSameMesh, "edges of exactly one triangle", kMeshRow},
      {"non_manifold_edges", "int", "", kSameMesh, "edges of three or more triangles", kMeshRow},
      {"components", "int", "", kSameMesh, "triangle sets connected through shared edges", kMeshRow},
      {"area_m2", "real", "m2", kSameMesh, "surface area", kMeshRow},
      {"normals_s", "real", "s", kTimedMesh, "jet normals (Poisson only)", kMeshRow},
      {"mesh_s", "real", "s", kTimedMesh,
       "the reconstruction (TSDF: integration and marching cubes, frames read outside)", kMeshRow},
      {"metrics_s", "real", "s", kTimedMesh,
       "sampling, kd-trees, distances and scores, and the row's share of its group's bootstrap", kMeshRow},
      {"peak_rss_mib", "real", "MiB", kTimedMesh, "peak resident memory while meshing", kMeshRow},
      {"samples", "int", "", kSameMesh,
       "uniform samples of the mesh's surface (area x samples_per_m2): completion's targets", kMeshRow},
      {"accuracy_samples", "int", "", kSameMesh,
       "the first of them (area x accuracy_samples_per_m2): accuracy's starts", kMeshRow}};
  score_columns_of(c, "ref", "the map's reference (its frames, true poses)");
  score_columns_of(c, "all", "the every-frame reference (completion only: it holds frames the map never fused)", false);
  score_columns_of(c, "true", "the true surface some frame saw (synthetic scenes)");
  const std::vector<ColumnSpec> rest = {
      {"repeats", "int", "", kSameMesh, "times the map was meshed (Poisson: review.poisson_repeats, to see its spread)",
       kMeshRow},
      {"repeat_faces_min", "int", "", kTimedMesh, "fewest faces over the repeats (Poisson is not reproducible)",
       kMeshRow},
      {"repeat_faces_max", "int", "", kTimedMesh, "most faces over the repeats", kMeshRow},
      {"repeat_ref_fscore_2cm_min", "real", "", kTimedMesh, "lowest ref_fscore_2cm over the repeats", kMeshRow},
      {"repeat_ref_fscore_2cm_max", "real", "", kTimedMesh, "highest ref_fscore_2cm over the repeats", kMeshRow},
      {"gt_samples", "int", "", kSameMesh, "samples of the exact distance to the box room's surface (room-* only)",
       kMeshRow},
      {"gt_mean_m", "real", "m", kSameMesh, "mean exact distance of the samples to the room's whole surface", kMeshRow},
      {"gt_rms_m", "real", "m", kSameMesh, "RMS of the same", kMeshRow},
      {"gt_p95_m", "real", "m", kSameMesh, "95th percentile of the same", kMeshRow},
      {"map_gt_mean_m", "real", "m", kSameMesh, "mean exact distance of the map's own points to the room's surface",
       kMeshRow},
      {"map_gt_rms_m", "real", "m", kSameMesh, "RMS of the same", kMeshRow},
      {"map_gt_p95_m", "real", "m", kSameMesh, "95th percentile of the same", kMeshRow}};
  c.insert(c.end(), rest.begin(), rest.end());
  return c;
}

}  // namespace

const std::vector<std::string>& compared_metrics() {
  static const std::vector<std::string> m = {"acc_mean_m", "comp_mean_m", "fscore_1cm", "fscore_2cm", "fscore_5cm"};
  return m;
}

const TableSchema& mesh_stats_schema() {
  static const TableSchema t{"meshes/mesh_stats.csv", mesh_columns(), {"method", "dataset", "algorithm", "status"}};
  return t;
}

const TableSchema& mesher_comparison_schema() {
  const std::string by = "compare_pair (apps/analysis/mesh_jobs.cpp)";
  static const TableSchema t{
      "meshes/mesher_comparison.csv",
      {{"dataset", "text", "", kSameMesh, "the dataset", by},
       {"method", "text", "", kSameMesh, "the method whose map both meshers meshed", by},
       {"poses", "text", "", kSameMesh, "estimated (the method's map) or true (its reference's frames)", by},
       {"reference", "text", "", kSameMesh, "ref, all or true: the reference both are judged against", by},
       {"a", "text", "", kSameMesh, "a deterministic CGAL mesher (advancing_front, scale_space)", by},
       {"b", "text", "", kSameMesh, "the other mesher (tsdf)", by},
       {"metric", "text", "", kSameMesh, "acc_mean_m, comp_mean_m (lower is closer) or fscore_TAU (higher is closer)",
        by},
       {"a_value", "real", "", kSameMesh, "a's value", by},
       {"b_value", "real", "", kSameMesh, "b's value", by},
       {"difference", "real", "", kSameMesh, "a - b", by},
       {"lo", "real", "", kSameMesh, "lower end of the difference's 95% paired block-bootstrap interval", by},
       {"hi", "real", "", kSameMesh, "upper end of the same", by},
       {"closer", "text", "", kSameMesh,
        "a or b when the interval excludes 0 (the one the metric favours), else neither", by}},
      {"dataset", "method", "poses", "reference", "a", "b", "metric"}};
  return t;
}

std::string mesh_index_markdown() {
  MarkdownTable t({"key", "holds"}, "ll");
  t.row({"`format`, `version`", "`" + std::string(kMeshIndexFormat) + "`, " + std::to_string(kMeshIndexVersion)});
  t.row({"`frame`",
         "every mesh, point map and trajectory is in its dataset's ground-truth world frame; a method's "
         "estimate is placed by GT_0 EST_0^-1 (its `anchor`, 4 x 4, rows)"});
  t.row({"`paths`", "every path is from the results folder (the folder that holds meshes/)"});
  t.row({"`error`",
         "how per-vertex errors are stored: a float32 PLY vertex property `error_m`, each vertex's "
         "distance (m) to the nearest point of its mesh's reference"});
  t.row({"`settings`",
         "what the review declared: meshers, sampling densities, bootstrap blocks and resamples, "
         "thresholds, the heatmap's top, the TSDF's voxel, truncation and depth cut, the map step's"});
  t.row({"`datasets`", "{NAME: DATASET}"});
  t.row({"DATASET",
         "`heatmap` {`lo_m`, `hi_m`, `colormap`}: one colour scale per dataset, OpenCV's turbo, farther "
         "saturates; `views` [{`name`, `eye`, `target`, `up`, `fov_y_deg`, `width`, `height`, "
         "`z_near`}]: the shared cameras (pinhole, principal point at the centre; geometry nearer than "
         "`z_near` along the view is clipped); `references` [REFERENCE]; `methods` {METHOD: MAP}; "
         "`true_surface` {`points`} (synthetic scenes) or null, `true_surface_note`; `pictures` "
         "{`shaded`, `error`, `slice`}; `slice` {`height_m`, `thickness_m`}; `timing` {`reference_s`, "
         "`true_surface_s`}"});
  t.row({"REFERENCE",
         "`label`; `points` (the every-frame reference's point map, PLY); `frames`; `meshes` {ALGORITHM: "
         "MESH}; `trajectory` (the true poses of its frames, TUM)"});
  t.row({"MAP",
         "`map` (the method's map, placed, PLY); `reference_points` (its frames with their true poses, PLY); "
         "`frames`; `anchor`; `note`; `meshes` {ALGORITHM: MESH}; `reference_meshes` {ALGORITHM: MESH} (its "
         "reference meshed); `trajectory` (the estimate, placed, TUM); `groundtruth` (the true pose at each "
         "of its stamps, TUM)"});
  t.row({"MESH",
         "`{\"ply\": PATH, \"error\": {\"property\": \"error_m\"} or null, \"status\": \"ok\" or \"failed\", "
         "\"note\": TEXT}`"});
  return "\n## meshes/index.json\n\nWritten by `rgbd-bench mesh` beside mesh_stats.csv (apps/analysis/mesh_index.cpp). "
         "The PLYs and trajectories are written where the command runs and are not committed: a committed "
         "results/meshes holds the index, the tables and the pictures.\n\n" +
         t.str();
}

}  // namespace rgbd
