#include "harness/report/mesh_report.hpp"

#include <filesystem>

#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/report/mesh_tables.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;
using namespace mesh_tables;

/// The index's entry of a dataset, or null.
const nlohmann::json* index_entry(const MeshFiles& f, const std::string& dataset) {
  if (!f.index.is_object() || !f.index.contains("datasets") || !f.index["datasets"].is_object()) return nullptr;
  const auto it = f.index["datasets"].find(dataset);
  return it == f.index["datasets"].end() ? nullptr : &*it;
}

/// Links to the dataset's pictures that are there (meshes/pictures/ is committed whole, so a link written
/// here is a file the repository holds). The index's paths are from the results folder; `from_meshes`: the
/// page is meshes/meshes.md.
std::string pictures(const std::string& dir, const nlohmann::json* entry, bool from_meshes) {
  if (!entry || !entry->contains("pictures")) return "";
  std::string md;
  const std::vector<std::pair<std::string, std::string>> kinds = {
      {"shaded", "contact sheet, shaded"},
      {"error", "contact sheet, distance to each row's reference"},
      {"slice", "top-down slice"}};
  for (const auto& [key, what] : kinds) {
    const std::string path = (*entry)["pictures"].value(key, "");
    if (path.empty() || !fs::exists(fs::path(dir) / path)) continue;
    const std::string link = from_meshes && path.rfind("meshes/", 0) == 0 ? path.substr(7) : path;
    md += "![" + what + "](" + link + ")\n\n";
  }
  return md;
}

std::string method_text(const MeshFiles& f) {
  if (!f.index.is_object())
    return "Meshed without references (no meshes/index.json: a folder meshed before issue 53's review, or a "
           "single cloud): sizes, times and, on box rooms, the exact distance to the true surface only.\n";
  const nlohmann::json s =
      f.index.is_object() ? f.index.value("settings", nlohmann::json::object()) : nlohmann::json::object();
  auto num = [&](const char* k, double scale, int digits) {
    return s.contains(k) && s[k].is_number() ? format_fixed(s[k].get<double>() * scale, digits) : std::string("?");
  };
  std::string tsdf = "no TSDF (the experiment declares no map.tsdf)";
  if (s.contains("tsdf") && s["tsdf"].is_object())
    tsdf = "Open3D's ScalableTSDFVolume from the same frames and poses (voxel " +
           format_fixed(s["tsdf"].value("voxel_m", 0.0) * 1000, 2) + " mm, truncation " +
           format_fixed(s["tsdf"].value("sdf_trunc_m", 0.0) * 100, 1) + " cm, depth cut " +
           format_fixed(s["tsdf"].value("max_depth_m", 0.0), 1) + " m: Open3D's reconstruction system), marching cubes";
  std::string cut;
  if (s.contains("tsdf") && s["tsdf"].is_object() && s.contains("map") && s["map"].is_object() &&
      s["tsdf"].value("max_depth_m", 0.0) < s["map"].value("max_depth_m", 0.0))
    cut = " The TSDF integrates depth to " + format_fixed(s["tsdf"].value("max_depth_m", 0.0), 1) +
          " m, the map step to " + format_fixed(s["map"].value("max_depth_m", 0.0), 1) +
          " m: surfaces between are in the references and the CGAL meshes but never in a TSDF mesh, which lowers "
          "its completion, recall and F-score, not its accuracy.";
  return "Each map is meshed by CGAL and by " + tsdf + "." + cut +
         " A map's reference is the same frames placed with their "
         "true poses and fused by the same `map:` step in the map's own voxel grid, so the two differ by registration "
         "alone; the every-frame "
         "reference fuses every frame with a true pose, and on synthetic scenes the true surface any frame saw "
         "(inside an image, within the depth cut, unoccluded) is a third reference. Everything is placed in the "
         "ground truth's frame by the first frame's true pose (GT_0 EST_0^-1). A mesh is sampled uniformly (" +
         num("samples_per_m2", 1, 0) + " samples per m², completion's targets; " +
         num("accuracy_samples_per_m2", 1, 0) +
         " of them per m² start accuracy's distances); distances are nearest neighbours in Open3D's kd-tree. "
         "Accuracy: the mesh's samples to the reference's points; completion: the reference's points to the mesh's "
         "samples; P, R and F at 1, 2 and 5 cm as in Tanks and Temples (recall at 5 cm is NICE-SLAM's completion "
         "ratio). Intervals: 95% bootstrap over " +
         num("block_m", 100, 0) + " cm spatial blocks (" + num("resamples", 1, 0) +
         " resamples, seeded), the meshes of one map drawn together: neighbouring samples "
         "share their error, so single samples would give intervals far too narrow; blocks are not independent "
         "either (a frame spans several) and one trajectory per method is all there is, so they are narrower than "
         "the truth. The references are 2 cm voxels: a surface through them lies up to about 1.4 cm from the "
         "nearest point, so accuracy and precision at 1 cm have a floor, which the `reference` rows (the every-frame "
         "reference meshed and judged against itself) show.\n";
}

std::string dataset_section(const std::string& dir, const MeshFiles& f, const std::string& d) {
  const nlohmann::json* entry = index_entry(f, d);
  const std::string mesher =
      f.index.is_object() ? f.index.value("settings", nlohmann::json::object()).value("sheet_mesher", "advancing_front")
                          : "advancing_front";
  std::string md = "\n### " + d + "\n\n";
  if (entry && entry->value("true_surface_note", "") != "")
    md +=
        "A recording: its true surface is unknown, and the reference is built from the motion-capture poses "
        "at time offset 0, like every other number here; TUM fr1's colour and motion-capture clocks are "
        "offset, so the reference itself carries that error.\n\n";
  md += pictures(dir, entry, true);
  const std::string own = scores_table(f, d, "ref"), every = completion_table(f, d), truth = scores_table(f, d, "true");
  if (!own.empty()) md += "Against each map's own reference (its frames, true poses):\n\n" + own + "\n";
  if (!every.empty())
    md += "Completion against the every-frame reference (R 5 cm: the completion ratio):\n\n" + every + "\n";
  if (!truth.empty()) md += "Against the true surface the cameras saw:\n\n" + truth + "\n";
  const std::string comparison = mesher_comparison_text(f, d), order = ordering_text(f, d, mesher);
  if (!comparison.empty()) md += "Which mesher lies closer (paired, the same block draws):\n\n" + comparison + "\n";
  if (!order.empty()) md += "Do the meshes order the methods as their trajectories do?\n\n" + order + "\n";
  md +=
      "Mesh statistics (time: normals, Poisson only, plus reconstruction, without reading and writing; metrics: "
      "sampling, trees, distances and the row's share of its bootstrap):\n\n" +
      statistics_table(f, d);
  return md;
}

}  // namespace

std::string mesh_report_section(const std::string& results_dir, const std::string& image_prefix) {
  const fs::path stats = fs::path(results_dir) / "meshes" / "mesh_stats.csv";
  if (!fs::exists(stats)) return "";
  const MeshFiles f = read_mesh_files(results_dir);
  std::string md =
      "\n## Meshes (`rgbd-bench mesh`; files in meshes/, the tables in [meshes.md](" + image_prefix + "meshes.md))\n\n";
  MarkdownTable table({"dataset", "map", "mesher", "F 2 cm, own reference [95%]", "completion ratio 5 cm, every frame",
                       "F 2 cm, true surface", "to the box room: mean [cm]"},
                      "lllrrrr");
  for (const auto& r : f.stats.rows) {
    // Every map's own mesh: also those of a folder meshed before the references (no poses column, no scores).
    if (f.cell(r, "status") != "ok" || f.cell(r, "poses") == "true" || f.cell(r, "method") == "reference") continue;
    auto with = [&](const std::string& c) {
      if (f.cell(r, c).empty()) return std::string("–");
      return f.cell(r, c) +
             (f.cell(r, c + "_lo").empty() ? "" : " [" + f.cell(r, c + "_lo") + ", " + f.cell(r, c + "_hi") + "]");
    };
    auto or_dash = [&](const std::string& c) { return f.cell(r, c).empty() ? std::string("–") : f.cell(r, c); };
    table.row({f.cell(r, "dataset"), f.cell(r, "method"), f.cell(r, "algorithm"), with("ref_fscore_2cm"),
               or_dash("all_recall_5cm"), or_dash("true_fscore_2cm"),
               f.cell(r, "gt_mean_m").empty() ? "–" : format_fixed(parse_number(f.cell(r, "gt_mean_m")) * 100, 2)});
  }
  if (table.rows()) md += table.str() + "\n";
  for (const auto& d : datasets_of(f)) {
    const std::string p = pictures(results_dir, index_entry(f, d), image_prefix.empty());
    if (!p.empty()) md += "**" + d + "**\n\n" + p;
  }
  return md;
}

void write_mesh_page(const std::string& results_dir) {
  const fs::path stats = fs::path(results_dir) / "meshes" / "mesh_stats.csv";
  if (!fs::exists(stats)) return;
  const MeshFiles f = read_mesh_files(results_dir);
  std::string md = "# Meshes: " + results_dir + "\n\n" + method_text(f);
  for (const auto& d : datasets_of(f)) md += dataset_section(results_dir, f, d);
  const std::string cost = cost_text(f);
  if (!cost.empty())
    md += "\n## Cost\n\nThe metrics' time beside each mesher's, every mesh of every dataset:\n\n" + cost;
  write_file_atomic((fs::path(results_dir) / "meshes" / "meshes.md").string(), md);
}

}  // namespace rgbd
