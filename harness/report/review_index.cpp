#include "harness/report/review_index.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "harness/io/csv.hpp"
#include "harness/results/result_maps.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;
using IndexJson = nlohmann::ordered_json;  // the index's order is the page's order

/// A path of the index, from the results folder: as written, or from meshes/ where that is where it is.
std::string resolve(const std::string& dir, const std::string& p) {
  if (p.empty() || fs::exists(fs::path(dir) / p) || !fs::exists(fs::path(dir) / "meshes" / p)) return p;
  return (fs::path("meshes") / p).string();
}

std::string text(const IndexJson& j, std::initializer_list<const char*> keys) {
  for (const char* k : keys)
    if (j.is_object() && j.contains(k) && j[k].is_string()) return j[k].get<std::string>();
  return "";
}

ReviewView& view_of(ReviewDataset& d, const std::string& label, bool reference) {
  for (auto& v : d.views)
    if (v.label == label && v.reference == reference) return v;
  d.views.push_back(ReviewView{label, reference, {}, "", ""});
  return d.views.back();
}

/// An index entry of one algorithm's mesh: its path, or an object with the path and where its error is.
ReviewItem index_item(const std::string& dir, const std::string& algorithm, const IndexJson& e) {
  ReviewItem item{algorithm, "", "", "", ""};
  if (e.is_string()) {
    item.ply = resolve(dir, e.get<std::string>());
    return item;
  }
  item.ply = resolve(dir, text(e, {"ply", "path", "mesh"}));
  item.error_property = text(e, {"error_property"});
  item.error_sidecar = resolve(dir, text(e, {"error_sidecar", "error_file"}));
  if (e.contains("error") && e["error"].is_object()) {
    item.error_property = text(e["error"], {"property", "vertex_property"});
    item.error_sidecar = resolve(dir, text(e["error"], {"sidecar", "file"}));
  } else if (e.contains("error") && e["error"].is_string()) {
    item.error_property = e["error"].get<std::string>();
  }
  if (e.contains("error") && e["error"].is_boolean() && e["error"].get<bool>()) item.error_property = "error_m";
  if (text(e, {"status"}) == "failed" || item.ply.empty())
    item.problem = "not made: " + (text(e, {"note"}).empty() ? std::string("no PLY listed") : text(e, {"note"}));
  return item;
}

void add_meshes(const std::string& dir, const IndexJson& meshes, ReviewView& view) {
  if (!meshes.is_object()) return;
  for (const auto& [algorithm, entry] : meshes.items()) view.items.push_back(index_item(dir, algorithm, entry));
}

std::array<double, 3> vec3(const IndexJson& j) {
  std::array<double, 3> v{0, 0, 0};
  if (j.is_array() && j.size() == 3)
    for (size_t k = 0; k < 3; ++k) v[k] = j[k].is_number() ? j[k].get<double>() : 0;
  return v;
}

ReviewDataset index_dataset(const std::string& dir, const std::string& name, const IndexJson& j) {
  ReviewDataset d;
  d.name = name;
  d.common_frame = true;
  const IndexJson refs =
      j.contains("references") ? j["references"] : (j.contains("reference") ? j["reference"] : IndexJson());
  for (const auto& r : refs.is_array() ? refs : IndexJson::array({refs})) {
    if (!r.is_object()) continue;
    ReviewView& v = view_of(d, text(r, {"label", "name"}).empty() ? "reference" : text(r, {"label", "name"}), true);
    add_meshes(dir, r.contains("meshes") ? r["meshes"] : r, v);
    v.groundtruth = resolve(dir, text(r, {"trajectory", "groundtruth"}));
  }
  if (j.contains("methods") && j["methods"].is_object())
    for (const auto& [method, m] : j["methods"].items()) {
      ReviewView& v = view_of(d, method, false);
      add_meshes(dir, m.contains("meshes") ? m["meshes"] : IndexJson(), v);
      v.estimate = resolve(dir, text(m, {"trajectory", "estimate", "estimated_trajectory"}));
      v.groundtruth = resolve(dir, text(m, {"groundtruth", "groundtruth_trajectory"}));
      if (v.groundtruth.empty()) v.groundtruth = resolve(dir, text(j, {"groundtruth"}));
    }
  if (j.contains("heatmap") && j["heatmap"].is_object()) {
    const IndexJson& h = j["heatmap"];
    const IndexJson range =
        h.contains("range_m") ? h["range_m"] : IndexJson::array({h.value("lo_m", 0.0), h.value("hi_m", 0.0)});
    if (range.is_array() && range.size() == 2 && range[1].get<double>() > range[0].get<double>())
      d.heat_range_m = std::array<double, 2>{range[0].get<double>(), range[1].get<double>()};
  }
  const IndexJson cams = j.contains("views") ? j["views"] : (j.contains("cameras") ? j["cameras"] : IndexJson());
  if (cams.is_array())
    for (const auto& c : cams)
      if (c.is_object() && c.contains("eye") && c.contains("target"))
        d.cameras.push_back({text(c, {"name", "label"}), vec3(c["eye"]), vec3(c["target"]),
                             c.contains("up") ? vec3(c["up"]) : std::array<double, 3>{0, 0, 1}});
  return d;
}

ReviewIndex from_index(const std::string& dir, const fs::path& path) {
  ReviewIndex out;
  out.source = "meshes/index.json";
  try {
    std::ifstream in(path);
    const IndexJson j = IndexJson::parse(in);
    const IndexJson& ds = j.contains("datasets") ? j["datasets"] : j;
    if (ds.is_object())
      for (const auto& [name, d] : ds.items()) out.datasets.push_back(index_dataset(dir, name, d));
    else if (ds.is_array())
      for (const auto& d : ds) out.datasets.push_back(index_dataset(dir, text(d, {"name", "dataset"}), d));
  } catch (const std::exception& e) {
    out.problems.push_back(path.string() + ": unreadable (" + e.what() + "); no meshes shown from it");
  }
  return out;
}

ReviewDataset& dataset_of(ReviewIndex& idx, const std::string& name) {
  for (auto& d : idx.datasets)
    if (d.name == name) return d;
  idx.datasets.push_back(ReviewDataset{name, {}, std::nullopt, {}, false});
  return idx.datasets.back();
}

/// meshes/<method>__<dataset>__<algorithm>.ply of `rgbd-bench mesh`, failed ones from mesh_stats.csv, the
/// fused maps as clouds, and each run's estimated trajectory.
ReviewIndex from_folders(const std::string& dir) {
  ReviewIndex out;
  out.source = "meshes/mesh_stats.csv, meshes/*.ply, maps/*.ply, trajectories/*.txt";
  const fs::path meshes = fs::path(dir) / "meshes";
  auto add = [&](const std::string& method, const std::string& dataset, ReviewItem item) {
    ReviewView& v = view_of(dataset_of(out, dataset), method, false);
    if (std::none_of(v.items.begin(), v.items.end(),
                     [&](const ReviewItem& i) { return i.algorithm == item.algorithm; }))
      v.items.push_back(item);
  };
  if (fs::exists(meshes / "mesh_stats.csv")) {
    const CsvTable t = read_csv((meshes / "mesh_stats.csv").string());
    auto col = [&](const std::vector<std::string>& r, const char* c) { return t.column(c) < 0 ? "" : r[t.column(c)]; };
    for (const auto& r : t.rows) {
      const std::string mesh = col(r, "mesh");
      ReviewItem item{col(r, "algorithm"), mesh.empty() ? "" : "meshes/" + mesh, "", "", ""};
      if (col(r, "status") != "ok") item.problem = "meshing failed: " + col(r, "note");
      add(col(r, "method"), col(r, "dataset"), item);
    }
  }
  const std::regex name(R"((.+)__(.+)__([a-z_]+))");
  std::vector<fs::path> plys;
  if (fs::is_directory(meshes))
    for (const auto& e : fs::directory_iterator(meshes))
      if (e.path().extension() == ".ply") plys.push_back(e.path());
  std::sort(plys.begin(), plys.end());
  for (const auto& p : plys) {
    std::smatch m;
    const std::string stem = p.stem().string();
    if (std::regex_match(stem, m, name))
      add(m[1], m[2], ReviewItem{m[3], "meshes/" + p.filename().string(), "", "", ""});
  }
  for (const auto& map : find_maps(dir))
    add(map.method, map.dataset, ReviewItem{"map", fs::relative(map.map, dir).string(), "", "", ""});
  for (const auto& run : find_trajectories(dir))
    for (auto& d : out.datasets)
      for (auto& v : d.views)
        if (d.name == run.dataset && v.label == run.method) v.estimate = fs::relative(run.trajectory, dir).string();
  return out;
}

}  // namespace

ReviewIndex find_review_items(const std::string& dir) {
  const fs::path index = fs::path(dir) / "meshes" / "index.json";
  if (!fs::exists(index)) return from_folders(dir);
  ReviewIndex out = from_index(dir, index);
  if (!out.datasets.empty()) return out;
  ReviewIndex folders = from_folders(dir);  // an unreadable index: show what the folders hold
  folders.problems.insert(folders.problems.begin(), out.problems.begin(), out.problems.end());
  return folders;
}

}  // namespace rgbd
