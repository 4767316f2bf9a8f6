#include "harness/results/result_maps.hpp"

#include <filesystem>
#include <iostream>
#include <regex>

#include "harness/core/error.hpp"
#include "harness/io/dataset.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/metrics/ate.hpp"

namespace rgbd {

namespace fs = std::filesystem;

namespace {

/// run name "METHOD__DATASET__tT_rR" + ext in dir/sub: the first repeat with the fewest threads per
/// method and dataset, by dataset then method.
std::vector<std::pair<std::pair<std::string, std::string>, std::string>> first_serial_runs(const fs::path& folder,
                                                                                           const std::string& ext) {
  const std::regex name(R"((.+)__(.+)__t(\d+)_r(\d+))");
  std::map<std::pair<std::string, std::string>, std::pair<std::pair<int, int>, std::string>> best;  // -> order, stem
  if (!fs::is_directory(folder)) return {};
  for (const auto& e : fs::directory_iterator(folder)) {
    std::smatch m;
    const std::string stem = e.path().stem().string();
    if (e.path().extension() != ext || !std::regex_match(stem, m, name)) continue;  // also skips *_mesh.ply
    const auto id = std::make_pair(m[2].str(), m[1].str());
    const std::pair<int, int> order{std::stoi(m[4]), std::stoi(m[3])};  // first repeat, then fewest threads
    auto it = best.find(id);
    if (it == best.end() || order < it->second.first) best[id] = {order, stem};
  }
  std::vector<std::pair<std::pair<std::string, std::string>, std::string>> out;
  for (const auto& [id, v] : best) out.push_back({id, v.second});
  return out;
}

}  // namespace

std::vector<MapFile> find_maps(const std::string& dir) {
  std::vector<MapFile> out;
  for (const auto& [id, stem] : first_serial_runs(fs::path(dir) / "maps", ".ply"))
    out.push_back({id.second, id.first, (fs::path(dir) / "maps" / (stem + ".ply")).string(),
                   (fs::path(dir) / "trajectories" / (stem + ".txt")).string()});
  return out;
}

std::vector<MapFile> find_trajectories(const std::string& dir) {
  std::vector<MapFile> out;
  for (const auto& [id, stem] : first_serial_runs(fs::path(dir) / "trajectories", ".txt"))
    out.push_back({id.second, id.first, "", (fs::path(dir) / "trajectories" / (stem + ".txt")).string()});
  return out;
}

std::optional<Experiment> folder_experiment(const std::string& results_dir, const std::string& data_root, bool quiet) {
  const fs::path config = fs::path(results_dir) / "config.yaml";
  if (!fs::exists(config)) return std::nullopt;
  try {
    return load_experiment(config.string(), data_root, (fs::path(results_dir) / "data").string());
  } catch (const std::exception& e) {
    if (!quiet)
      std::cerr << "warning: " << config.string() << ": " << plain_message(e.what()) << " (no ground truth)\n";
  }
  return std::nullopt;
}

std::map<std::string, DatasetSpec> datasets_by_name(const std::optional<Experiment>& experiment) {
  std::map<std::string, DatasetSpec> datasets;
  if (experiment)
    for (const auto& d : experiment->datasets) datasets[d.name] = d;
  return datasets;
}

std::map<std::string, DatasetSpec> results_datasets(const std::string& results_dir, const std::string& data_root) {
  return datasets_by_name(folder_experiment(results_dir, data_root));
}

void for_each_run_with_truth(const std::string& results_dir, const std::string& data_root,
                             const std::function<void(const MapFile&, const Sequence&, const Trajectory&)>& measure,
                             const std::function<void(const MapFile&, const std::string&)>& failed) {
  for_each_run_with_truth(results_dir, results_datasets(results_dir, data_root), measure, failed);
}

void for_each_run_with_truth(const std::string& results_dir, const std::map<std::string, DatasetSpec>& datasets,
                             const std::function<void(const MapFile&, const Sequence&, const Trajectory&)>& measure,
                             const std::function<void(const MapFile&, const std::string&)>& failed) {
  const auto runs = find_trajectories(results_dir);
  for (const auto& run : runs) {
    const auto ds = datasets.find(run.dataset);
    if (ds == datasets.end()) continue;
    try {
      const Sequence seq = open_dataset(ds->second.path, ds->second.options);
      if (seq.groundtruth.empty()) continue;
      measure(run, seq, read_tum_trajectory(run.trajectory));
    } catch (const std::exception& e) {
      failed(run, plain_message(e.what()));
    }
  }
}

Eigen::Isometry3d map_to_scene(const DatasetSpec& dataset, const Trajectory& estimate) {
  const Sequence seq = open_dataset(dataset.path, dataset.options);
  const AteResult ate = compute_ate(seq.groundtruth, estimate);  // associates the stamps as the TUM tools do
  if (ate.matches.empty()) throw InputError(dataset.name + ": no estimated pose matches a ground-truth stamp");
  const auto [gt_stamp, est_stamp] = ate.matches.front();
  auto pose_at = [](const Trajectory& t, double stamp) {
    for (const auto& p : t)
      if (p.stamp == stamp) return p.pose;
    throw InputError("no pose at stamp " + std::to_string(stamp));
  };
  return pose_at(seq.groundtruth, gt_stamp) * pose_at(estimate, est_stamp).inverse();
}

}  // namespace rgbd
