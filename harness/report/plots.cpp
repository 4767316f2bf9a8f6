#include "harness/report/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/metrics/ate.hpp"
#include "harness/results/result_maps.hpp"

#ifndef RGBD_BENCH_SOURCE_DIR
#define RGBD_BENCH_SOURCE_DIR "."
#endif

namespace rgbd {
namespace fs = std::filesystem;
namespace {

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

/// Single-quoted for /bin/sh.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A number as text that reads back as itself.
std::string round_trip(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::vector<std::string> pngs(const fs::path& dir) {
  std::vector<std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

size_t write_trajectory_errors(const std::string& results_dir, const std::map<std::string, DatasetSpec>& datasets) {
  std::string csv = "method,dataset,stamp,t_s,gt_x,gt_y,gt_z,est_x,est_y,est_z,err_m\n";
  std::string ates = "method,dataset,ate_rmse_m\n";
  size_t written = 0;
  for_each_run_with_truth(
      results_dir, datasets,
      [&](const MapFile& run, const Sequence& seq, const Trajectory& estimate) {
        if (estimate.size() < 2) return;  // a failed run: nothing to draw
        const AteResult ate = compute_ate(seq.groundtruth, estimate);
        auto position_at = [](const Trajectory& t, double stamp) {
          const auto it =
              std::lower_bound(t.begin(), t.end(), stamp, [](const StampedPose& p, double s) { return p.stamp < s; });
          return Eigen::Vector3d(it->pose.translation());
        };
        const double t0 = ate.matches.front().second;
        for (size_t i = 0; i < ate.matches.size(); ++i) {
          const auto [gt_stamp, est_stamp] = ate.matches[i];
          const Eigen::Vector3d g = position_at(seq.groundtruth, gt_stamp);
          const Eigen::Vector3d e = ate.rotation * position_at(estimate, est_stamp) + ate.translation;
          csv +=
              run.method + "," + run.dataset + "," + format_fixed(est_stamp, 6) + "," + format_fixed(est_stamp - t0, 4);
          for (const auto* v : {&g, &e})
            for (int k = 0; k < 3; ++k) csv += "," + format_fixed((*v)[k], 5);
          csv += "," + format_fixed(ate.errors[i], 6) + "\n";
        }
        ates += run.method + "," + run.dataset + "," + round_trip(ate.error.rmse) + "\n";
        ++written;
      },
      [](const MapFile& run, const std::string& why) {
        std::cerr << "warning: " << run.trajectory << ": " << why << " (not plotted)\n";
      });
  fs::create_directories(fs::path(results_dir) / "plots");
  write_file_atomic((fs::path(results_dir) / "plots" / "trajectory_errors.csv").string(), csv);
  write_file_atomic((fs::path(results_dir) / "plots" / "trajectory_ate.csv").string(), ates);
  return written;
}

void write_pair_error_medians(const std::string& results_dir) {
  const fs::path path = fs::path(results_dir) / "pairs.csv";
  if (!fs::exists(path)) return;
  const CsvTable pairs = read_csv(path.string());
  auto col = [&](const std::vector<std::string>& r, const std::string& name) {
    const int c = pairs.column(name);
    return c < 0 ? std::string() : r[c];
  };
  // The serial first repeat of each (method, dataset): its lowest thread count, repeat 0.
  std::map<std::pair<std::string, std::string>, int> lowest;
  for (const auto& r : pairs.rows) {
    const auto key = std::make_pair(col(r, "method"), col(r, "dataset"));
    const int t = std::atoi(col(r, "threads").c_str());
    if (!lowest.count(key) || t < lowest[key]) lowest[key] = t;
  }
  std::vector<std::pair<std::string, std::string>> order;  // (dataset, method) as the rows first give them
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, std::string>>> errors;
  for (const auto& r : pairs.rows) {
    const std::string m = col(r, "method"), d = col(r, "dataset"), e = col(r, "trans_err_cm");
    if (std::atoi(col(r, "threads").c_str()) != lowest[{m, d}] || col(r, "repeat") != "0" || col(r, "has_gt") != "1")
      continue;
    if (!errors.count({d, m})) order.push_back({d, m});
    const double v = parse_number(e);
    const bool estimated = col(r, "method_ok") == "1" && std::isfinite(v);
    errors[{d, m}].push_back(estimated ? std::make_pair(v, e) : std::make_pair(double(INFINITY), std::string("inf")));
  }
  std::string csv = "dataset,method,pairs,median_trans_err_cm\n";
  for (const auto& key : order) {
    auto v = errors[key];
    std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    csv += key.first + "," + key.second + "," + std::to_string(v.size()) + "," + v[v.size() / 2].second + "\n";
  }
  fs::create_directories(fs::path(results_dir) / "plots");
  write_file_atomic((fs::path(results_dir) / "plots" / "pair_error_medians.csv").string(), csv);
}

PlotOutcome draw_plots(const std::string& results_dir, const std::map<std::string, DatasetSpec>& datasets) {
  PlotOutcome out;
  const fs::path plots = fs::path(results_dir) / "plots";
  const fs::path failed = plots / "failed.txt";
  try {
    write_trajectory_errors(results_dir, datasets);
    write_pair_error_medians(results_dir);
    const std::string python = env_or("RGBD_BENCH_PYTHON", "/usr/bin/python3");
    const std::string script =
        env_or("RGBD_BENCH_PLOT_SCRIPT", std::string(RGBD_BENCH_SOURCE_DIR) + "/scripts/plot_results.py");
    if (!fs::exists(script)) throw InputError(script + ": plotting script not found (set RGBD_BENCH_PLOT_SCRIPT)");
    const fs::path log = plots / "plot.log";
    const std::string cmd = shell_quote(python) + " " + shell_quote(script) + " " + shell_quote(results_dir) + " > " +
                            shell_quote(log.string()) + " 2>&1";
    const int rc = std::system(cmd.c_str());
    if (rc != 0) {
      const std::string text = read_text(log);
      const auto last = text.find_last_not_of("\n");
      const auto line = text.rfind('\n', last == std::string::npos ? 0 : last);
      throw InputError(python + " " + script + " failed (exit " + std::to_string(rc) + "): " +
                       (line == std::string::npos ? text : text.substr(line + 1)) + " (full output: plots/plot.log)");
    }
    std::error_code ec;
    fs::remove(failed, ec);
    out.ok = true;
  } catch (const std::exception& e) {
    out.message = plain_message(e.what());
    std::error_code ec;
    fs::create_directories(plots, ec);
    try {
      write_file_atomic(failed.string(), out.message + "\n");
    } catch (const std::exception&) {
    }
  }
  out.files = pngs(plots);
  return out;
}

std::string plots_report_section(const std::string& results_dir) {
  const fs::path plots = fs::path(results_dir) / "plots";
  if (!fs::is_directory(plots)) return "";
  std::string md = "\n## Plots\n\n";
  if (fs::exists(plots / "failed.txt"))
    md += "Plotting failed, the tables above are unaffected: " + read_text(plots / "failed.txt") + "\n";
  const auto files = pngs(plots);
  if (files.empty()) return md + "No plots (`rgbd-bench report " + results_dir + "` draws them).\n";
  md += "PNG and SVG in `plots/` (drawn by `scripts/plot_results.py`).\n\n";
  for (const auto& f : files) md += "![" + fs::path(f).stem().string() + "](plots/" + f + ")\n";
  return md;
}

}  // namespace rgbd
