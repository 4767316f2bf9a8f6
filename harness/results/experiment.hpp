#pragma once
// Experiment configs (YAML): which methods with which parameters on which datasets, thread counts,
// repeats and the seed. See experiments/*.yaml.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/io/dataset.hpp"
#include "harness/metrics/pair_error.hpp"
#include "harness/synth/config/sequence_config.hpp"

namespace rgbd {

struct DatasetSpec {
  std::string name;
  std::string path;  ///< folder (resolved); for synthetic data, where it is generated
  std::optional<synth::SequenceConfig> synthetic;
  DatasetOptions options;
};

/// One value of a `sweep:` (a methods[] entry `sweep: {parameter: P, values: [...]}` expands to one entry
/// per value, labelled `LABEL@P=VALUE`). The three land as runs/pairs/frames.csv columns `sweep_of`,
/// `sweep_parameter`, `sweep_value`, so a script reads the swept value from a column, not from the label.
struct SweepPoint {
  std::string of;         ///< the entry's label before the expansion
  std::string parameter;  ///< "" for an entry that is not part of a sweep
  std::string value;
};

struct MethodSpec {
  std::string label;  ///< name in results; defaults to the key
  std::string key;    ///< registry key
  std::map<std::string, std::string> params;
  SweepPoint sweep;
};

/// glibc malloc tuning applied with mallopt before any run and recorded in meta.json; both sides of a
/// comparison run in one process, hence under the same settings. Unset = glibc defaults.
struct AllocatorSettings {
  std::optional<long> trim_threshold, mmap_threshold;
};

/// A top-level section that selects a step after each cell (harness/runner/cell_step.hpp), with the
/// step's own settings as YAML text: the step parses them, the parser only keeps them.
struct StepSection {
  std::string name;  ///< the section's key, the step's registered name
  std::string yaml;
};

/// The pairwise perturbation benchmark (libpointmatcher / Pomerleau et al. 2013 style; `rgbd-bench
/// pairwise`): fixed frame pairs drawn with the seed, the ground-truth relative pose perturbed by each
/// magnitude in random directions, every method started from the perturbed pose.
struct PairwiseSettings {
  struct Magnitude {
    double trans_m = 0, rot_deg = 0;
  };
  size_t pairs = 20;  ///< per dataset
  size_t gap = 1;     ///< source = target + gap (dataset frames, after stride)
  int draws = 3;      ///< perturbations per pair and magnitude
  std::vector<Magnitude> magnitudes{{0, 0}, {0.05, 2}, {0.10, 5}, {0.20, 10}};
};

/// One entry of the `profiles:` section: what `--profile NAME` keeps of an experiment, e.g. `quick` (a
/// few minutes, `--quick`) or `reproduce` (the share `scripts/reproduce.py` runs within its 30 minutes).
/// Empty fields keep the full experiment's value.
struct Profile {
  int repeats = 0;  ///< 0: unchanged
  std::vector<int> threads;
  std::vector<std::string> datasets;  ///< names kept
  std::vector<std::string> methods;   ///< labels kept
  size_t max_frames = 0;              ///< per dataset, after stride; 0: unchanged
};
/// One entry of the `published:` list: a figure a paper printed, shown beside ours in report.md.
struct PublishedFigure {
  std::string method, dataset, metric;  ///< a method label, a dataset name, a runs.csv column
  double value = 0;                     ///< in that column's unit
  std::string source;
};

struct Experiment {
  std::string name;
  std::string origin;  ///< where the config was read from (its file), the prefix of every message about it
  uint64_t seed = 1;
  double cell_timeout_s = 0;  ///< wall-time limit per (method, dataset, threads, repeat) cell; 0 = none
  /// Frames read from the command line's frame cache (harness/io/frame_cache.hpp), decoded once for every cell;
  /// false keeps decoding inside each cell's timed work (the runs whose speedup includes the parallel decode).
  bool frame_cache = true;
  std::vector<int> threads{1};
  int repeats = 1;
  SuccessThresholds success;
  AllocatorSettings allocator;
  std::vector<StepSection> step_sections;  ///< in cell_step_sections() order
  std::optional<PairwiseSettings> pairwise;
  std::map<std::string, Profile> profiles;
  std::vector<PublishedFigure> published;
  std::vector<DatasetSpec> datasets;
  std::vector<MethodSpec> methods;
  std::string source_text;  ///< the config as given, copied into the results

  /// What a message about this experiment names: its file, or its name where it was not read from one.
  const std::string& where() const { return origin.empty() ? name : origin; }
};

/// The top-level sections that name a step run after each cell: "map" (the fused map, run by
/// apps/analysis/map_fusion.hpp). The experiment file's grammar names them; the settings are the step's.
const std::vector<std::string>& cell_step_sections();

/// Parses YAML text. `data_root` resolves `data:` paths; synthetic datasets are generated under
/// `synthetic_dir`. ConfigError names the file, the key and the accepted keys for anything unknown.
Experiment parse_experiment(const std::string& yaml_text, const std::string& origin, const std::string& data_root,
                            const std::string& synthetic_dir);
Experiment load_experiment(const std::string& path, const std::string& data_root, const std::string& synthetic_dir);

/// Puts every synthetic dataset's generated folder under `synthetic_dir` (a command that learns its results
/// folder from the experiment's name parses once, then says where the data goes).
void place_synthetic_data(Experiment& ex, const std::string& synthetic_dir);

/// The experiment of `rgbd-bench run --method KEY --dataset DIR`: one method with its parameters (NAME=VALUE
/// each, ConfigError otherwise) on one dataset folder, built in memory. Its source_text is the same
/// experiment as YAML, for the results folder's config.yaml.
struct SingleRun {
  std::string method, dataset, frames;  ///< frames: "A:B" or "" for all
  std::vector<std::string> params;
  size_t stride = 1;
  uint64_t seed = 1;
};
Experiment single_run_experiment(const SingleRun& run);

/// Applies the profile `name` of the experiment's `profiles:` section; ConfigError if it has no such
/// profile or the profile names an unknown dataset or method.
void apply_profile(Experiment& ex, const std::string& name);
/// "A:B" (either side may be empty) -> [A, B).
void parse_frame_range(const std::string& text, DatasetOptions& options);

}  // namespace rgbd
