#include "harness/report/review_panel.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/ply_reader.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/report/display_mesh.hpp"
#include "harness/report/review_index.hpp"
#include "harness/results/result_maps.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;
using PanelJson = nlohmann::json;

/// Where one view's files go in the dataset's display frame, and the ground truth drawn beside it.
struct Placement {
  Eigen::Isometry3d to_display = Eigen::Isometry3d::Identity();
  Trajectory estimate, groundtruth;
  std::string note;  ///< how it was placed, or why it could not be
};

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  void add(const Eigen::Vector3d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  bool empty() const { return !(lo.array() <= hi.array()).all(); }
};

std::string file_key(const std::string& s) {
  std::string k;
  for (char c : s) k += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return k;
}

/// The ground truth over the estimate's time span (what the ATE compares), whole if there is no estimate.
Trajectory truth_during(const Trajectory& gt, const Trajectory& estimate) {
  if (estimate.empty()) return gt;
  Trajectory out;
  for (const auto& p : gt)
    if (p.stamp >= estimate.front().stamp - 0.05 && p.stamp <= estimate.back().stamp + 0.05) out.push_back(p);
  return out;
}

/// A method's files in the folders of today are in its own estimate's frame: placed by its first frame's
/// true pose (map_to_scene, as `rgbd-bench mesh` measures them), so that every method and the ground truth
/// share the dataset's frame and the linked cameras show the same place.
Placement place(const std::string& dir, const ReviewDataset& d, const ReviewView& v,
                const std::map<std::string, DatasetSpec>& datasets) {
  Placement p;
  auto read = [&](const std::string& rel, Trajectory& t, const char* what) {
    if (rel.empty()) return;
    try {
      t = read_tum_trajectory((fs::path(dir) / rel).string());
    } catch (const std::exception& e) {
      p.note += std::string(what) + " " + rel + ": " + plain_message(e.what()) + ". ";
    }
  };
  read(v.estimate, p.estimate, "estimated trajectory");
  if (d.common_frame) {
    read(v.groundtruth, p.groundtruth, "ground-truth trajectory");
    p.groundtruth = truth_during(p.groundtruth, p.estimate);
    return p;
  }
  const auto ds = datasets.find(d.name);
  try {
    if (ds == datasets.end()) throw InputError("dataset " + d.name + " is not in the folder's config.yaml");
    if (p.estimate.empty()) throw InputError("no estimated trajectory (trajectories/*.txt) to place it by");
    const Sequence seq = open_dataset(ds->second.path, ds->second.options);
    if (seq.groundtruth.empty()) throw InputError(ds->second.path + " has no ground truth");
    p.to_display = map_to_scene(ds->second, p.estimate);
    p.groundtruth = truth_during(seq.groundtruth, p.estimate);
    p.note += "Placed in the ground truth's frame by the first frame's true pose. ";
  } catch (const std::exception& e) {
    p.note += "Shown in the method's own frame, without ground truth: " + plain_message(e.what()) + ". ";
  }
  return p;
}

PanelJson trajectory_json(const Trajectory& t, const Eigen::Isometry3d& to_display, const char* kind) {
  PanelJson points = PanelJson::array();
  for (const auto& s : t) {
    const Eigen::Vector3d p = to_display * s.pose.translation();
    points.push_back({std::round(p.x() * 1e4) / 1e4, std::round(p.y() * 1e4) / 1e4, std::round(p.z() * 1e4) / 1e4});
  }
  return {{"kind", kind}, {"points", points}};
}

/// One float32 per vertex, little-endian (the index's `error_sidecar`).
std::vector<float> read_sidecar(const std::string& path, size_t vertices) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": not found");
  std::vector<float> v(vertices);
  in.read(reinterpret_cast<char*>(v.data()), std::streamsize(vertices * sizeof(float)));
  if (size_t(in.gcount()) != vertices * sizeof(float) || in.peek() != EOF)
    throw InputError(path + ": holds no " + std::to_string(vertices) + " float32 values, one per vertex");
  return v;
}

/// Reads one PLY (and its error), places it and writes its display copy; the manifest entry it returns says
/// what is shown or why nothing is. `box`: the copy's extent in the display frame.
PanelJson load_item(const std::string& dir, const ReviewItem& item, const Placement& at, const ReviewOptions& o,
                    const std::string& key, ReviewPanel& panel, Box& box, std::vector<float>& errors) {
  const fs::path ply = fs::path(dir) / item.ply;
  if (!item.problem.empty()) return {{"problem", item.problem}};
  if (!fs::exists(ply))
    return {{"problem", item.ply + ": not in this folder (committed results folders keep no PLYs; `rgbd-bench mesh " +
                            dir + "` makes them)"}};
  try {
    const PlyData data = read_ply(ply.string(), item.error_property);
    DisplayMesh m;
    for (const auto& v : data.vertices) m.positions.push_back((at.to_display * v.xyz.cast<double>()).cast<float>());
    if (data.has_colour)
      for (const auto& v : data.vertices) m.colours.push_back({v.r, v.g, v.b});
    m.error_m = !item.error_sidecar.empty()
                    ? read_sidecar((fs::path(dir) / item.error_sidecar).string(), m.positions.size())
                    : data.scalar;
    for (const auto& f : data.faces) m.indices.insert(m.indices.end(), f.v.begin(), f.v.end());
    if (m.positions.empty()) throw InputError(item.ply + ": no vertices");
    if (!item.error_property.empty() && data.scalar.empty() && item.error_sidecar.empty())
      throw InputError(item.ply + ": no vertex property '" + item.error_property + "' (meshes/index.json lists one)");
    const DisplayMesh shown = decimate_for_display(m, o.face_budget, o.point_budget);
    for (const auto& p : shown.positions) box.add(p.cast<double>());
    for (float e : shown.error_m)
      if (std::isfinite(e)) errors.push_back(e);
    const std::string script = display_mesh_script(shown, key);
    fs::create_directories(fs::path(dir) / "review");
    write_file_atomic((fs::path(dir) / "review" / (key + ".js")).string(), script);
    ++panel.copies, panel.bytes += script.size();
    return {{"script", "review/" + key + ".js"},
            {"key", key},
            {"faces", shown.faces()},
            {"points", shown.indices.empty() ? shown.positions.size() : 0},
            {"full_faces", data.faces.size()},
            {"full_vertices", data.vertices.size()},
            {"ply", item.ply},
            {"ply_mib", std::round(double(fs::file_size(ply)) / (1 << 20) * 10) / 10},
            {"error", !shown.error_m.empty()}};
  } catch (const std::exception& e) {
    return {{"problem", plain_message(e.what())}};
  }
}

/// The box every view frames: the reference's where there is one (what every method should match), else the
/// per-axis median of the methods' boxes, so that one diverged method does not shrink the others to a dot.
Box framing(const std::vector<std::pair<bool, Box>>& boxes) {
  Box out;
  for (const auto& [reference, b] : boxes)
    if (reference) out.add(b.lo), out.add(b.hi);
  if (!out.empty()) return out;
  std::vector<double> lo[3], hi[3];
  for (const auto& [_, b] : boxes)
    for (int k = 0; k < 3; ++k) lo[k].push_back(b.lo[k]), hi[k].push_back(b.hi[k]);
  if (boxes.empty()) return out;
  for (int k = 0; k < 3; ++k) {
    std::nth_element(lo[k].begin(), lo[k].begin() + long(lo[k].size() / 2), lo[k].end());
    std::nth_element(hi[k].begin(), hi[k].begin() + long(hi[k].size() / 2), hi[k].end());
    out.lo[k] = lo[k][lo[k].size() / 2], out.hi[k] = hi[k][hi[k].size() / 2];
  }
  return out;
}

PanelJson vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// Named cameras when the index gives none, about one up axis (the cameras' mean up: -y of the optical
/// frame): from behind the cameras (their mean viewing direction) and from above, both at the distance where
/// the box fills a 50° view (the page fits it to each view's shape).
PanelJson default_cameras(const Box& box, const Trajectory& cameras) {
  Eigen::Vector3d forward = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::Zero();
  for (const auto& c : cameras) forward += c.pose.linear().col(2), up -= c.pose.linear().col(1);
  if (forward.norm() < 1e-9 || up.norm() < 1e-9) forward = Eigen::Vector3d(0, 1, 0), up = Eigen::Vector3d(0, 0, 1);
  forward.normalize();
  up = (up - up.dot(forward) * forward).normalized();
  const Eigen::Vector3d centre = (box.lo + box.hi) / 2;
  const double distance = std::max(1e-3, (box.hi - box.lo).norm() / 2 / std::sin(25 * M_PI / 180));
  const Eigen::Vector3d above = (up - 0.3 * forward).normalized();  // off the pole, where orbiting is steady
  return PanelJson::array(
      {{{"name", "behind the cameras"},
        {"eye", vec(centre - distance * forward)},
        {"target", vec(centre)},
        {"up", vec(up)}},
       {{"name", "from above"}, {"eye", vec(centre + distance * above)}, {"target", vec(centre)}, {"up", vec(up)}}});
}

/// The heatmap's range: the index's, else 0 to the largest 95th percentile of the shown meshes' errors.
PanelJson heat_range(const ReviewDataset& d, std::vector<std::vector<float>>& errors) {
  if (d.heat_range_m)
    return {{"lo_m", (*d.heat_range_m)[0]}, {"hi_m", (*d.heat_range_m)[1]}, {"source", "meshes/index.json"}};
  double hi = 0;
  for (auto& e : errors) {
    if (e.empty()) continue;
    std::nth_element(e.begin(), e.begin() + long(e.size() * 95 / 100), e.end());
    hi = std::max(hi, double(e[e.size() * 95 / 100]));
  }
  if (!(hi > 0)) return nullptr;
  return {{"lo_m", 0.0}, {"hi_m", hi}, {"source", "0 to the largest 95th percentile of the meshes' per-vertex errors"}};
}

PanelJson dataset_json(const std::string& dir, const ReviewDataset& d,
                       const std::map<std::string, DatasetSpec>& datasets, const ReviewOptions& o, ReviewPanel& panel) {
  PanelJson views = PanelJson::array(), algorithms = PanelJson::array();
  std::vector<std::pair<bool, Box>> boxes;
  std::vector<std::vector<float>> errors;
  Trajectory cameras;
  for (const auto& v : d.views) {
    const Placement at = place(dir, d, v, datasets);
    PanelJson items = PanelJson::object();
    for (const auto& item : v.items) {
      Box box;
      errors.emplace_back();
      items[item.algorithm] = load_item(dir, item, at, o, file_key(d.name + "__" + v.label + "__" + item.algorithm),
                                        panel, box, errors.back());
      if (items[item.algorithm].contains("problem"))
        panel.problems.push_back(d.name + ", " + v.label + ", " + item.algorithm + ": " +
                                 items[item.algorithm]["problem"].get<std::string>());
      if (!box.empty()) boxes.push_back({v.reference, box});
      if (std::find(algorithms.begin(), algorithms.end(), item.algorithm) == algorithms.end())
        algorithms.push_back(item.algorithm);
    }
    PanelJson trajectories = PanelJson::array();
    if (!at.groundtruth.empty())
      trajectories.push_back(trajectory_json(at.groundtruth, Eigen::Isometry3d::Identity(), "groundtruth"));
    if (!at.estimate.empty()) trajectories.push_back(trajectory_json(at.estimate, at.to_display, "estimate"));
    if (cameras.empty()) cameras = at.groundtruth;
    if (cameras.empty())  // no ground truth: the method's own cameras, as shown
      for (const auto& p : at.estimate) cameras.push_back({p.stamp, at.to_display * p.pose});
    views.push_back({{"label", v.label},
                     {"reference", v.reference},
                     {"items", items},
                     {"trajectories", trajectories},
                     {"note", at.note}});
  }
  const Box box = framing(boxes);
  PanelJson out{{"name", d.name}, {"views", views}, {"algorithms", algorithms}, {"heatmap", heat_range(d, errors)}};
  // Shown first: the algorithm with the most views to show (the first such in the index's order).
  size_t best = 0;
  for (const auto& a : algorithms) {
    size_t shown = 0;
    for (const auto& v : views) shown += v["items"].contains(a) && v["items"][a].contains("script");
    if (shown > best) best = shown, out["default_algorithm"] = a;
  }
  if (box.empty()) return out;
  out["bounds"] = {{"min", vec(box.lo)}, {"max", vec(box.hi)}};
  PanelJson named = PanelJson::array();
  for (const auto& c : d.cameras)
    named.push_back({{"name", c.name}, {"eye", c.eye}, {"target", c.target}, {"up", c.up}});
  out["cameras"] = named.empty() ? default_cameras(box, cameras) : named;
  return out;
}

}  // namespace

ReviewPanel write_review_panel(const std::string& dir, const ReviewOptions& o) {
  ReviewPanel panel;
  const ReviewIndex index = find_review_items(dir);
  panel.problems = index.problems;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "review", ec))  // copies of meshes since removed
    if (e.path().extension() == ".js") fs::remove(e.path(), ec);
  std::map<std::string, DatasetSpec> datasets;
  const bool placed =
      std::all_of(index.datasets.begin(), index.datasets.end(), [](const ReviewDataset& d) { return d.common_frame; });
  if (!placed && !index.datasets.empty()) datasets = results_datasets(dir, o.data_root);
  PanelJson list = PanelJson::array();
  for (const auto& d : index.datasets) list.push_back(dataset_json(dir, d, datasets, o, panel));
  panel.manifest = {{"source", index.source}, {"datasets", list}, {"problems", index.problems}};
  return panel;
}

}  // namespace rgbd
