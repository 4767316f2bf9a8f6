#include "harness/analysis/room_width.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>

#include "algorithms/blocks/mapping/plane_fit.hpp"
#include "algorithms/blocks/meshing/cloud_io.hpp"
#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/io/csv.hpp"
#include "harness/runner/result_maps.hpp"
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

std::string f(double v, int digits) { return format_fixed(v, digits, "–"); }

}  // namespace

std::vector<WidthMeasurement> measure_room_widths(const std::vector<Eigen::Vector3d>& points, const synth::Scene& scene,
                                                  const RoomWidthSetting& o) {
  std::vector<WidthMeasurement> out;
  const Eigen::Vector3d lo = scene.room_min, hi = scene.room_max;
  for (int axis : {0, 1}) {  // x walls (width), y walls (length); z is up
    const int along = 1 - axis;
    std::vector<Eigen::Vector3d> wall[2];
    for (const auto& p : points) {
      if (p.z() < lo.z() + o.margin || p.z() > hi.z() - o.margin) continue;
      if (p[along] < lo[along] + o.margin || p[along] > hi[along] - o.margin) continue;
      if (std::abs(p[axis] - lo[axis]) < o.band) wall[0].push_back(p);
      if (std::abs(p[axis] - hi[axis]) < o.band) wall[1].push_back(p);
    }
    blocks::PlaneFit fit;
    const blocks::PlaneFit::Result planes[2] = {fit.fit(wall[0]), fit.fit(wall[1])};
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    normal[axis] = 1;
    if (planes[0].ok && planes[1].ok)  // the mean normal, both turned to +axis
      normal = (planes[0].normal * (planes[0].normal[axis] < 0 ? -1 : 1) +
                planes[1].normal * (planes[1].normal[axis] < 0 ? -1 : 1)).normalized();
    const double first = lo[along] + o.margin, last = hi[along] - o.margin;
    for (int i = 0; i < o.places; ++i) {
      WidthMeasurement m;
      m.walls = axis == 0 ? "x" : "y";
      m.real_m = hi[axis] - lo[axis];
      m.place = i + 1;
      m.along_m = o.places == 1 ? 0.5 * (first + last) : first + (last - first) * i / (o.places - 1);
      m.measured_m = NAN;
      Eigen::Vector3d centroid[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      size_t count[2] = {0, 0};
      for (int w = 0; w < 2 && planes[0].ok && planes[1].ok; ++w)
        for (int k : planes[w].inliers)
          if (std::abs(wall[w][k][along] - m.along_m) <= 0.5 * o.slice) centroid[w] += wall[w][k], ++count[w];
      m.points_a = count[0];
      m.points_b = count[1];
      if (count[0] && count[1]) m.measured_m = std::abs(normal.dot(centroid[1] / count[1] - centroid[0] / count[0]));
      out.push_back(m);
    }
  }
  return out;
}

size_t room_width_report(const std::string& results_dir, const std::string& data_root, const RoomWidthSetting& o) {
  if (!fs::is_directory(results_dir)) throw InputError(results_dir + ": not a results folder");
  const auto maps = find_maps(results_dir);
  if (maps.empty())
    throw InputError(results_dir + ": no fused maps (maps/*.ply); run an experiment with a `map:` section, "
                                   "e.g. experiments/paper002_table1.yaml");
  const auto datasets = results_datasets(results_dir, data_root);
  std::vector<std::map<std::string, std::string>> rows;
  std::string md = "# Paper 002, Table 1: room width, measured vs real\n\n"
                   "Each method's fused map of each synthetic room, placed in the scene by the first frame's true "
                   "pose. Per pair of opposite walls: RANSAC plane per wall (inliers within 3 cm), then at " +
                   std::to_string(o.places) + " places along the walls the distance between the two walls' inlier "
                   "centroids in a " + f(o.slice * 100, 0) + " cm slice, along the mean wall normal. The paper "
                   "measured one 7 m and one 10 m room; the synthetic 7 m x 10 m room gives both widths at once. "
                   "\"Error of the mean\" is (mean measured - real) / real (the paper's 0.023% is of this kind); "
                   "\"mean |error|\" averages each place's error.\n\n"
                   "| method | dataset | real [m] | measured at each place [m] | mean [m] | error of the mean | mean abs error |\n"
                   "|---|---|---:|---|---:|---:|---:|\n";
  size_t measured_maps = 0;
  for (const auto& map : maps) {
    const auto ds = datasets.find(map.dataset);
    if (ds == datasets.end() || !ds->second.synthetic) continue;
    try {
      const synth::Scene scene = synth::build_scene(synth::scene_config(*ds->second.synthetic));
      const Eigen::Isometry3d to_scene = map_to_scene(ds->second, read_tum_trajectory(map.trajectory));
      std::vector<Eigen::Vector3d> points;
      for (const auto& p : blocks::read_colored_cloud(map.map)) points.push_back(to_scene * p.xyz.cast<double>());
      const auto widths = measure_room_widths(points, scene, o);
      for (const std::string walls : {"x", "y"}) {
        std::vector<double> values;
        std::string cells;
        double real = 0;
        for (const auto& w : widths) {
          if (w.walls != walls) continue;
          real = w.real_m;
          values.push_back(w.measured_m);
          cells += (cells.empty() ? "" : ", ") + f(w.measured_m, 3);
          rows.push_back({{"method", map.method}, {"dataset", map.dataset}, {"walls", walls}, {"real_m", f(real, 3)},
                          {"place", std::to_string(w.place)}, {"along_m", f(w.along_m, 3)},
                          {"measured_m", f(w.measured_m, 4)}, {"error_m", f(w.measured_m - real, 4)},
                          {"points_a", std::to_string(w.points_a)}, {"points_b", std::to_string(w.points_b)}});
        }
        const Summary s = summarise(values, real);
        md += "| " + map.method + " | " + map.dataset + " | " + f(real, 2) + " | " + cells + " | " +
              f(s.mean_measured, 3) + " | " + f(s.error_of_mean_pct, 3) + "% | " + f(s.mean_abs_error_m * 100, 1) +
              " cm (" + f(s.mean_abs_error_pct, 2) + "%) |\n";
      }
      ++measured_maps;
    } catch (const std::exception& e) {
      std::cerr << "warning: " << map.map << ": " << plain_message(e.what()) << " (not measured)\n";
      md += "| " + map.method + " | " + map.dataset + " | – | not measured: " + plain_message(e.what()) + " | | | |\n";
    }
  }
  for (const auto& [real, values] : {std::make_pair(7.0, kPaper7m), std::make_pair(10.0, kPaper10m)}) {
    const Summary s = summarise(values, real);
    std::string cells;
    for (double v : values) cells += (cells.empty() ? "" : ", ") + f(v, 2);
    md += "| paper 002 (published, Kinect, real room) | – | " + f(real, 2) + " | " + cells + " | " +
          f(s.mean_measured, 3) + " | " + f(s.error_of_mean_pct, 3) + "% | " + f(s.mean_abs_error_m * 100, 1) + " cm (" +
          f(s.mean_abs_error_pct, 2) + "%) |\n";
  }
  write_file_atomic((fs::path(results_dir) / "room_width.csv").string(),
                    to_csv(table_from_rows(rows, {"method", "dataset", "walls", "real_m", "place", "along_m", "measured_m",
                                                  "error_m", "points_a", "points_b"})));
  write_file_atomic((fs::path(results_dir) / "room_width.md").string(), md);
  return measured_maps;
}

}  // namespace rgbd
