#include "apps/analysis/room_width.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>

#include "algorithms/blocks/mapping/plane_fit.hpp"
#include "algorithms/blocks/meshing/cloud_io.hpp"
#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/results/result_maps.hpp"
#include "harness/synth/generator.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

/// Paper 002, Table 1 (measured widths, m): the 7 m room's and the 10 m room's ten measurements.
const std::vector<double> kPaper7m = {6.9, 7.1, 6.92, 7.06, 6.95, 6.99, 7.03, 7.07, 6.97, 7.08};
const std::vector<double> kPaper10m = {9.96, 9.98, 10.01, 9.93, 9.95, 9.99, 10.05, 10.1, 9.97, 10.03};

struct Summary {
  double mean_measured = NAN, error_of_mean_pct = NAN, mean_abs_error_m = NAN, mean_abs_error_pct = NAN;
  size_t n = 0;
};

Summary summarise(const std::vector<double>& measured, double real) {
  Summary s;
  double sum = 0, abs_sum = 0;
  for (double m : measured)
    if (std::isfinite(m)) sum += m, abs_sum += std::abs(m - real), ++s.n;
  if (!s.n) return s;
  s.mean_measured = sum / s.n;
  s.error_of_mean_pct = 100.0 * (s.mean_measured - real) / real;
  s.mean_abs_error_m = abs_sum / s.n;
  s.mean_abs_error_pct = 100.0 * s.mean_abs_error_m / real;
  return s;
}

}  // namespace

std::vector<WidthMeasurement> measure_room_widths(const std::vector<Eigen::Vector3d>& points, const synth::Scene& scene,
                                                  const RoomWidthSetting& o) {
  const blocks::PlaneFit fit;
  const auto planes =
      fit.segment(points, o.max_planes, std::max<size_t>(200, size_t(o.min_plane_fraction * double(points.size()))));
  const Eigen::Vector3d lo = scene.room_min, hi = scene.room_max;
  const double cos_tilt = std::cos(o.max_wall_tilt_deg * M_PI / 180);
  // Which plane is the wall at coordinate `at` on `axis`: ground truth as a label only.
  auto wall_plane = [&](int axis, double at) -> const blocks::PlaneFit::Result* {
    const blocks::PlaneFit::Result* best = nullptr;
    for (const auto& pl : planes) {
      if (std::abs(pl.normal[axis]) < cos_tilt) continue;
      double c = 0;
      for (int k : pl.inliers) c += points[k][axis];
      c /= double(pl.inliers.size());
      if (std::abs(c - at) > o.max_wall_offset) continue;
      if (!best || pl.inliers.size() > best->inliers.size()) best = &pl;
    }
    return best;
  };
  std::vector<WidthMeasurement> out;
  for (int axis : {0, 1}) {  // x walls (width), y walls (length); z is up
    const int along = 1 - axis;
    const blocks::PlaneFit::Result* wall[2] = {wall_plane(axis, lo[axis]), wall_plane(axis, hi[axis])};
    const char* name = axis == 0 ? "x" : "y";
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    if (wall[0] && wall[1])  // the mean normal, both turned to +axis
      normal = (wall[0]->normal * (wall[0]->normal[axis] < 0 ? -1 : 1) +
                wall[1]->normal * (wall[1]->normal[axis] < 0 ? -1 : 1))
                   .normalized();
    const double first = lo[along] + o.margin, last = hi[along] - o.margin;
    for (int i = 0; i < o.places; ++i) {
      WidthMeasurement m;
      m.walls = name;
      m.real_m = hi[axis] - lo[axis];
      m.place = i + 1;
      m.along_m = o.places == 1 ? 0.5 * (first + last) : first + (last - first) * i / (o.places - 1);
      m.measured_m = NAN;
      if (!wall[0] || !wall[1]) {
        m.why = std::string("no plane found for the wall at ") + name + " = " +
                format_fixed(wall[0] ? hi[axis] : lo[axis], 2, "") + " m";
        out.push_back(m);
        continue;
      }
      Eigen::Vector3d centroid[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      size_t count[2] = {0, 0};
      for (int w = 0; w < 2; ++w)
        for (int k : wall[w]->inliers) {
          const Eigen::Vector3d& p = points[k];
          if (p.z() < lo.z() + o.margin || p.z() > hi.z() - o.margin) continue;
          if (std::abs(p[along] - m.along_m) <= 0.5 * o.slice) centroid[w] += p, ++count[w];
        }
      m.points_a = count[0];
      m.points_b = count[1];
      if (count[0] && count[1])
        m.measured_m = std::abs(normal.dot(centroid[1] / count[1] - centroid[0] / count[0]));
      else
        m.why = "no wall point in the slice on " + std::string(count[0] ? "the far" : "the near") + " wall";
      out.push_back(m);
    }
  }
  return out;
}

namespace {

std::string room_width_intro(const RoomWidthSetting& o) {
  return "# Paper 002, Table 1: room width, measured vs real\n\n"
         "Each method's fused map of each synthetic room. Its planes are segmented by sequential RANSAC "
         "(inliers within 3 cm) with no knowledge of the walls; the ground truth only labels which plane "
         "is which wall (normal within " +
         format_cell(o.max_wall_tilt_deg, 0) + " deg, centroid within " + format_cell(o.max_wall_offset, 1) +
         " m, the map placed by the first frame's true pose) and spreads " + std::to_string(o.places) +
         " places along the real walls. At each place: the distance between the two planes' inlier centroids in a " +
         format_cell(o.slice * 100, 0) +
         " cm slice, along the mean normal. A place without a plane or without points in its slice is unmeasured. "
         "The paper measured one 7 m and one 10 m room; the synthetic 7 m x 10 m room gives both widths at once. "
         "\"Error of the mean\" is (mean measured - real) / real (the paper's 0.023% is of this kind); "
         "\"mean |error|\" averages each place's error.\n\n";
}

/// The table's cells for one set of widths: real, each place, mean, error of the mean, mean |error|, unmeasured.
std::vector<std::string> width_cells(const std::vector<double>& values, double real, int digits) {
  const Summary s = summarise(values, real);
  std::string cells;
  for (double v : values) cells += (cells.empty() ? "" : ", ") + format_cell(v, digits);
  return {format_cell(real, 2),
          cells,
          format_cell(s.mean_measured, 3),
          format_cell(s.error_of_mean_pct, 3) + "%",
          format_cell(s.mean_abs_error_m * 100, 1) + " cm (" + format_cell(s.mean_abs_error_pct, 2) + "%)",
          std::to_string(values.size() - s.n) + " of " + std::to_string(values.size())};
}

/// One map's widths at every place, as room_width.csv rows and one table row per pair of walls.
struct MapWidths {
  std::vector<std::map<std::string, std::string>> rows;  ///< room_width.csv's rows
  std::vector<std::vector<std::string>> table_rows;      ///< room_width.md's rows
  std::string error;                                     ///< why the map was not measured; empty if it was
};

void measure_map(const MapFile& map, const DatasetSpec& ds, const RoomWidthSetting& o, MapWidths& out) {
  if (ds.synthetic->scene.rfind("mesh:", 0) == 0)  // a loaded mesh has no known walls
    throw InputError("scene " + ds.synthetic->scene +
                     ": room widths need a generated room (room-*, clutter-*, desk-*)");
  const synth::Scene scene = synth::build_scene(synth::scene_config(*ds.synthetic));
  const Eigen::Isometry3d to_scene = map_to_scene(ds, read_tum_trajectory(map.trajectory));
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : blocks::read_colored_cloud(map.map)) points.push_back(to_scene * p.xyz.cast<double>());
  const auto widths = measure_room_widths(points, scene, o);
  for (const std::string walls : {"x", "y"}) {
    std::vector<double> values;
    double real = 0;
    for (const auto& w : widths) {
      if (w.walls != walls) continue;
      real = w.real_m;
      values.push_back(w.measured_m);
      out.rows.push_back({{"method", map.method},
                          {"dataset", map.dataset},
                          {"walls", walls},
                          {"real_m", format_cell(real, 3)},
                          {"place", std::to_string(w.place)},
                          {"along_m", format_cell(w.along_m, 3)},
                          {"measured_m", format_cell(w.measured_m, 4)},
                          {"error_m", format_cell(w.measured_m - real, 4)},
                          {"points_a", std::to_string(w.points_a)},
                          {"points_b", std::to_string(w.points_b)},
                          {"unmeasured_why", w.why}});
    }
    auto cells = width_cells(values, real, 3);
    cells.insert(cells.begin(), {map.method, map.dataset});
    out.table_rows.push_back(cells);
  }
}

}  // namespace

RoomWidthCounts room_width_report(const std::string& results_dir, const std::string& data_root,
                                  const RoomWidthSetting& o) {
  if (!fs::is_directory(results_dir)) throw InputError(results_dir + ": not a results folder");
  const auto maps = find_maps(results_dir);
  if (maps.empty())
    throw InputError(results_dir +
                     ": no fused maps (maps/*.ply); run an experiment with a `map:` section, "
                     "e.g. experiments/paper002_table1.yaml");
  const auto datasets = results_datasets(results_dir, data_root);
  std::vector<std::map<std::string, std::string>> rows;
  MarkdownTable table({"method", "dataset", "real [m]", "measured at each place [m]", "mean [m]", "error of the mean",
                       "mean abs error", "unmeasured"},
                      "llrlrrrr");
  // Maps are measured in parallel, one map per thread (each map's RANSAC keeps its fixed seed, so the widths do not
  // depend on the thread count), and written in the folder's order.
  std::vector<const DatasetSpec*> spec(maps.size(), nullptr);
  for (size_t i = 0; i < maps.size(); ++i) {
    const auto ds = datasets.find(maps[i].dataset);
    if (ds != datasets.end() && ds->second.synthetic) spec[i] = &ds->second;
  }
  std::vector<MapWidths> measured(maps.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < int(maps.size()); ++i) {
    if (!spec[i]) continue;
    try {
      measure_map(maps[i], *spec[i], o, measured[i]);
    } catch (const std::exception& e) {
      const std::string why = plain_message(e.what());
      measured[i] = MapWidths{{}, {}, why.empty() ? "an error without a message" : why};
    }
  }
  RoomWidthCounts counts;
  for (size_t i = 0; i < maps.size(); ++i) {
    if (!spec[i]) continue;
    const MapWidths& m = measured[i];
    if (!m.error.empty()) {
      std::cerr << "warning: " << maps[i].map << ": " << m.error << " (not measured)\n";
      table.row({maps[i].method, maps[i].dataset, "–", "not measured: " + m.error, "", "", "", ""});
      ++counts.failed;
      continue;
    }
    rows.insert(rows.end(), m.rows.begin(), m.rows.end());
    for (const auto& r : m.table_rows) table.row(r);
    ++counts.measured;
  }
  for (const auto& [real, values] : {std::make_pair(7.0, kPaper7m), std::make_pair(10.0, kPaper10m)}) {
    auto cells = width_cells(values, real, 2);
    cells.insert(cells.begin(), {"paper 002 (published, Kinect, real room)", "–"});
    table.row(cells);
  }
  write_file_atomic((fs::path(results_dir) / "room_width.csv").string(),
                    to_csv(table_from_rows(rows, {"method", "dataset", "walls", "real_m", "place", "along_m",
                                                  "measured_m", "error_m", "points_a", "points_b", "unmeasured_why"})));
  write_file_atomic((fs::path(results_dir) / "room_width.md").string(), room_width_intro(o) + table.str());
  return counts;
}

}  // namespace rgbd
