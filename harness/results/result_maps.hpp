#pragma once
// The fused maps of a results folder (maps/*.ply, written by experiments with a `map:` section) and what
// places them in a synthetic scene: shared by `rgbd-bench mesh` and `rgbd-bench room-width`.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "harness/core/trajectory.hpp"
#include "harness/io/dataset.hpp"
#include "harness/results/experiment.hpp"

namespace rgbd {

struct MapFile {
  std::string method, dataset, map, trajectory;
};

/// The serial first repeat of each method and dataset among maps/*.ply, by dataset then method.
std::vector<MapFile> find_maps(const std::string& results_dir);

/// The same among trajectories/*.txt (every run has one; `map` stays empty).
std::vector<MapFile> find_trajectories(const std::string& results_dir);

/// The experiment a results folder ran: its config.yaml, with synthetic datasets under the folder's data/;
/// nullopt when there is none, or (with a warning unless `quiet`) when it no longer loads.
std::optional<Experiment> folder_experiment(const std::string& results_dir, const std::string& data_root,
                                            bool quiet = false);

/// The folder's datasets by name, from its config.yaml (synthetic ones are regenerated on demand); empty,
/// with a warning, when the config is missing or no longer loads.
std::map<std::string, DatasetSpec> results_datasets(const std::string& results_dir, const std::string& data_root);
/// An experiment's datasets by name (none without one).
std::map<std::string, DatasetSpec> datasets_by_name(const std::optional<Experiment>& experiment);

/// For each run of find_trajectories whose dataset (from the folder's config) has ground truth: opens the
/// dataset and reads the estimate, then calls `measure`. An error in one run (unreadable trajectory,
/// missing data, no common stamps) goes to `failed` with its message, and the other runs go on.
void for_each_run_with_truth(const std::string& results_dir, const std::string& data_root,
                             const std::function<void(const MapFile&, const Sequence&, const Trajectory&)>& measure,
                             const std::function<void(const MapFile&, const std::string&)>& failed);
/// The same with the folder's datasets given (its experiment already read).
void for_each_run_with_truth(const std::string& results_dir, const std::map<std::string, DatasetSpec>& datasets,
                             const std::function<void(const MapFile&, const Sequence&, const Trajectory&)>& measure,
                             const std::function<void(const MapFile&, const std::string&)>& failed);

/// Map (estimate) frame -> scene frame: the first frame's true pose times its estimated pose inverse
/// (GT_0 EST_0^-1), so every error the registration accumulated after the first frame stays visible.
/// Not the ATE's alignment: Horn's fit of camera positions leaves the rotation about a short, nearly
/// straight trajectory ill-determined, which tilted whole maps by degrees. InputError if no stamp matches.
Eigen::Isometry3d map_to_scene(const DatasetSpec& dataset, const Trajectory& estimate);

}  // namespace rgbd
