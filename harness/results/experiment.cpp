#include "harness/results/experiment.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "harness/core/error.hpp"
#include "harness/method/method_key.hpp"
#include "harness/results/yaml_fields.hpp"

namespace rgbd {
namespace {

/// The registry key of a methods[] entry: `method: KEY`, or a method from outside the tree,
/// `{method: plugin, path: LIB.so, isolate: true|false}` or `{method: exec, command: [PROGRAM, ARG...]}`
/// (harness/registry/plugin_method.hpp). A relative plug-in path is taken from the working directory and
/// kept relative in the key, so results name no machine's folders.
std::string external_method_key(const YAML::Node& m, const std::string& w);

using yaml_fields::check_keys;
using yaml_fields::get;

DatasetSpec parse_dataset(const YAML::Node& d, const std::string& where, const std::string& data_root,
                          const std::string& synthetic_dir) {
  check_keys(d, where, {"name", "data", "path", "synthetic", "stride", "frames", "intrinsics"});
  DatasetSpec spec;
  const int sources = int(bool(d["data"])) + int(bool(d["path"])) + int(bool(d["synthetic"]));
  if (sources != 1) throw ConfigError(where + ": give exactly one of 'data', 'path' or 'synthetic'");
  if (d["data"]) {
    const auto rel = get<std::string>(d, "data", where, "");
    spec.path = (std::filesystem::path(data_root) / rel).string();
    spec.name = get<std::string>(d, "name", where, std::filesystem::path(rel).filename().string());
  } else if (d["path"]) {
    spec.path = get<std::string>(d, "path", where, "");
    spec.name = get<std::string>(d, "name", where, std::filesystem::path(spec.path).filename().string());
  } else {
    const YAML::Node s = d["synthetic"];
    const std::string sw = where + ".synthetic";
    check_keys(s, sw,
               {"scene", "sensor", "kinect", "trajectory", "frames", "fps", "seed", "lighting", "noise", "boxes",
                "free_boxes", "landmarks", "landmark_height", "render_every"});
    synth::SequenceConfig c;
    c.scene = get<std::string>(s, "scene", sw, c.scene);
    c.sensor = get<std::string>(s, "sensor", sw, c.sensor);
    if (const YAML::Node k = s["kinect"]) {  // {option: value}: kinect_model.hpp's options by name
      if (!k.IsMap()) throw ConfigError(sw + ".kinect: expected a map of option: value");
      for (const auto& kv : k) {
        try {
          synth::set_kinect_option(c.kinect, kv.first.as<std::string>(), kv.second.as<std::string>());
        } catch (const ConfigError& e) {
          throw ConfigError(sw + ".kinect: " + e.what());
        }
      }
      try {
        synth::validate_kinect(c.kinect);
      } catch (const ConfigError& e) {
        throw ConfigError(sw + ".kinect: " + e.what());
      }
    }
    c.trajectory = get<std::string>(s, "trajectory", sw, c.trajectory);
    c.frames = get<size_t>(s, "frames", sw, c.frames);
    c.fps = get<double>(s, "fps", sw, c.fps);
    c.seed = get<uint64_t>(s, "seed", sw, c.seed);
    c.lighting = get<double>(s, "lighting", sw, c.lighting);
    c.noise = get<bool>(s, "noise", sw, c.noise);
    c.boxes = get<int>(s, "boxes", sw, c.boxes);
    c.free_boxes = get<int>(s, "free_boxes", sw, c.free_boxes);
    c.landmarks = get<int>(s, "landmarks", sw, c.landmarks);
    c.landmark_height = get<double>(s, "landmark_height", sw, c.landmark_height);
    c.render_every = get<size_t>(s, "render_every", sw, c.render_every);
    if (c.render_every == 0) throw ConfigError(sw + ": 'render_every' must be >= 1");
    spec.synthetic = c;
    spec.name = get<std::string>(d, "name", where, "synthetic_" + c.trajectory);
    spec.path = (std::filesystem::path(synthetic_dir) / synth::synthetic_folder_name(c)).string();
  }
  spec.options.stride = get<size_t>(d, "stride", where, 1);
  if (spec.options.stride == 0) throw ConfigError(where + ": 'stride' must be >= 1");
  if (d["frames"]) parse_frame_range(get<std::string>(d, "frames", where, ""), spec.options);
  if (spec.synthetic && spec.synthetic->render_every > 1) {
    const size_t every = spec.synthetic->render_every;
    if (spec.options.stride % every != 0 || spec.options.first % every != 0)
      throw ConfigError(where + ": reads frames that synthetic.render_every " + std::to_string(every) +
                        " leaves unrendered (its stride and first frame must be multiples of " + std::to_string(every) +
                        ")");
  }
  if (d["intrinsics"]) {
    const auto name = get<std::string>(d, "intrinsics", where, "");
    spec.options.intrinsics = intrinsics_preset(name);
    if (!spec.options.intrinsics)
      throw ConfigError(where + ": unknown intrinsics '" + name + "'; accepted: fr1, fr2, fr3, primesense, 7scenes");
  }
  return spec;
}

}  // namespace

void parse_frame_range(const std::string& text, DatasetOptions& options) {
  const auto colon = text.find(':');
  auto parse = [&](const std::string& s, size_t fallback) -> size_t {
    if (s.empty()) return fallback;
    size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(s, &used);
    } catch (const std::exception&) {
    }
    if (used != s.size() || v < 0) throw ConfigError("frame range '" + text + "': expected A:B with A, B >= 0");
    return size_t(v);
  };
  if (colon == std::string::npos) throw ConfigError("frame range '" + text + "': expected A:B");
  options.first = parse(text.substr(0, colon), 0);
  options.last = parse(text.substr(colon + 1), static_cast<size_t>(-1));
  if (options.last <= options.first) throw ConfigError("frame range '" + text + "' is empty");
}

namespace {

/// One methods[] entry; a `sweep: {parameter: P, values: [V...]}` expands it into one entry per value,
/// labelled LABEL@P=V, with params[P] = V and the point recorded for the results' sweep columns.
std::vector<MethodSpec> parse_method_entry(const YAML::Node& m, const std::string& w) {
  check_keys(m, w, {"method", "label", "params", "sweep", "path", "command", "isolate"});
  MethodSpec spec;
  spec.key = external_method_key(m, w);
  spec.label = get<std::string>(m, "label", w, default_method_label(spec.key));
  if (m["params"]) {
    if (!m["params"].IsMap()) throw ConfigError(w + ".params: expected a mapping");
    for (const auto& kv : m["params"]) {
      if (!kv.second.IsScalar()) throw ConfigError(w + ".params." + kv.first.as<std::string>() + ": expected a scalar");
      spec.params[kv.first.as<std::string>()] = kv.second.as<std::string>();
    }
  }
  if (!m["sweep"]) return {spec};
  const YAML::Node sweep = m["sweep"];
  const std::string sw = w + ".sweep";
  if (!sweep.IsMap()) throw ConfigError(sw + ": expected {parameter: NAME, values: [...]}");
  check_keys(sweep, sw, {"parameter", "values"});
  const std::string parameter = get<std::string>(sweep, "parameter", sw, "");
  if (parameter.empty()) throw ConfigError(sw + ": 'parameter' (the swept parameter's name) is required");
  if (spec.params.count(parameter))
    throw ConfigError(sw + ": '" + parameter + "' is swept and also set in params; set it in one place");
  if (!sweep["values"] || !sweep["values"].IsSequence() || sweep["values"].size() == 0)
    throw ConfigError(sw + ".values: expected a non-empty list of scalars");
  std::vector<MethodSpec> points;
  for (const auto& v : sweep["values"]) {
    if (!v.IsScalar()) throw ConfigError(sw + ".values: expected scalars");
    MethodSpec point = spec;
    point.sweep = {spec.label, parameter, v.as<std::string>()};
    point.params[parameter] = point.sweep.value;
    point.label = spec.label + "@" + parameter + "=" + point.sweep.value;
    points.push_back(std::move(point));
  }
  return points;
}

/// The report prints them (harness/results/published.hpp).
std::vector<PublishedFigure> parse_published(const YAML::Node& pub, const std::string& origin) {
  if (!pub.IsSequence()) throw ConfigError(origin + ".published: expected a list");
  std::vector<PublishedFigure> out;
  for (size_t i = 0; i < pub.size(); ++i) {
    const std::string w = origin + ".published[" + std::to_string(i) + "]";
    check_keys(pub[i], w, {"method", "dataset", "metric", "value", "source"});
    for (const char* k : {"method", "dataset", "metric", "value", "source"})
      if (!pub[i][k]) throw ConfigError(w + ": '" + k + "' is required");
    out.push_back({get<std::string>(pub[i], "method", w, ""), get<std::string>(pub[i], "dataset", w, ""),
                   get<std::string>(pub[i], "metric", w, ""), get<double>(pub[i], "value", w, 0.0),
                   get<std::string>(pub[i], "source", w, "")});
  }
  return out;
}

PairwiseSettings parse_pairwise(const YAML::Node& pw, const std::string& w) {
  check_keys(pw, w, {"pairs", "gap", "draws", "magnitudes"});
  PairwiseSettings s;
  s.pairs = get<size_t>(pw, "pairs", w, s.pairs);
  s.gap = get<size_t>(pw, "gap", w, s.gap);
  s.draws = get<int>(pw, "draws", w, s.draws);
  if (pw["magnitudes"]) {
    if (!pw["magnitudes"].IsSequence() || pw["magnitudes"].size() == 0)
      throw ConfigError(w + ".magnitudes: expected a non-empty list of {trans_m, rot_deg}");
    s.magnitudes.clear();
    for (size_t i = 0; i < pw["magnitudes"].size(); ++i) {
      const std::string mw = w + ".magnitudes[" + std::to_string(i) + "]";
      check_keys(pw["magnitudes"][i], mw, {"trans_m", "rot_deg"});
      s.magnitudes.push_back(
          {get<double>(pw["magnitudes"][i], "trans_m", mw, 0.0), get<double>(pw["magnitudes"][i], "rot_deg", mw, 0.0)});
      if (s.magnitudes.back().trans_m < 0 || s.magnitudes.back().rot_deg < 0)
        throw ConfigError(mw + ": magnitudes must be >= 0");
    }
  }
  if (s.pairs < 1 || s.gap < 1 || s.draws < 1) throw ConfigError(w + ": pairs, gap and draws must be >= 1");
  return s;
}

std::map<std::string, Profile> parse_profiles(const YAML::Node& profiles, const std::string& origin) {
  if (!profiles.IsMap()) throw ConfigError(origin + ".profiles: expected a mapping of profile names");
  std::map<std::string, Profile> out;
  for (const auto& kv : profiles) {
    const std::string name = kv.first.as<std::string>(), w = origin + ".profiles." + name;
    const YAML::Node node = kv.second;
    check_keys(node, w, {"repeats", "threads", "datasets", "methods", "max_frames"});
    Profile q;
    q.repeats = get<int>(node, "repeats", w, 0);
    q.threads = get<std::vector<int>>(node, "threads", w, {});
    q.datasets = get<std::vector<std::string>>(node, "datasets", w, {});
    q.methods = get<std::vector<std::string>>(node, "methods", w, {});
    q.max_frames = get<size_t>(node, "max_frames", w, 0);
    if (q.repeats < 0) throw ConfigError(w + ".repeats must be >= 1");
    for (int t : q.threads)
      if (t < 1) throw ConfigError(w + ": thread counts must be >= 1");
    out[name] = q;
  }
  return out;
}

/// Labels and dataset names become file names and table keys: they must be unique.
void check_unique_names(const Experiment& ex, const std::string& origin) {
  for (size_t i = 0; i < ex.methods.size(); ++i)
    for (size_t j = i + 1; j < ex.methods.size(); ++j)
      if (ex.methods[i].label == ex.methods[j].label)
        throw ConfigError(origin + ": two methods are labelled '" + ex.methods[i].label + "'; give each a 'label'");
  for (size_t i = 0; i < ex.datasets.size(); ++i)
    for (size_t j = i + 1; j < ex.datasets.size(); ++j)
      if (ex.datasets[i].name == ex.datasets[j].name)
        throw ConfigError(origin + ": two datasets are named '" + ex.datasets[i].name + "'; give each a 'name'");
}

Experiment parse_experiment_node(const std::string& yaml_text, const std::string& origin, const std::string& data_root,
                                 const std::string& synthetic_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ": not valid YAML: " + e.what());
  }
  std::vector<std::string> sections = {"name",     "seed",     "cell_timeout_s", "frame_cache", "threads",
                                       "repeats",  "success",  "allocator",      "pairwise",    "published",
                                       "profiles", "datasets", "methods"};
  sections.insert(sections.end(), cell_step_sections().begin(), cell_step_sections().end());
  check_keys(root, origin, sections);
  Experiment ex;
  ex.source_text = yaml_text;
  ex.name = get<std::string>(root, "name", origin, std::filesystem::path(origin).stem().string());
  ex.origin = origin;
  ex.seed = get<uint64_t>(root, "seed", origin, 1);
  ex.cell_timeout_s = get<double>(root, "cell_timeout_s", origin, 0.0);
  if (ex.cell_timeout_s < 0) throw ConfigError(origin + ": 'cell_timeout_s' must be >= 0 (0: no limit)");
  ex.frame_cache = get<bool>(root, "frame_cache", origin, true);
  ex.repeats = get<int>(root, "repeats", origin, 1);
  if (ex.repeats < 1) throw ConfigError(origin + ": 'repeats' must be >= 1");
  if (root["threads"]) {
    ex.threads = root["threads"].IsSequence() ? get<std::vector<int>>(root, "threads", origin, {})
                                              : std::vector<int>{get<int>(root, "threads", origin, 1)};
    for (int t : ex.threads)
      if (t < 1) throw ConfigError(origin + ": thread counts must be >= 1");
  }
  if (root["success"]) {
    const std::string w = origin + ".success";
    check_keys(root["success"], w, {"max_trans_cm", "max_rot_deg", "outlier_cm"});
    ex.success.max_trans_cm = get<double>(root["success"], "max_trans_cm", w, ex.success.max_trans_cm);
    ex.success.max_rot_deg = get<double>(root["success"], "max_rot_deg", w, ex.success.max_rot_deg);
    ex.success.outlier_cm = get<double>(root["success"], "outlier_cm", w, ex.success.outlier_cm);
  }
  if (root["allocator"]) {
    const std::string w = origin + ".allocator";
    check_keys(root["allocator"], w, {"trim_threshold", "mmap_threshold"});
    if (root["allocator"]["trim_threshold"])
      ex.allocator.trim_threshold = get<long>(root["allocator"], "trim_threshold", w, 0);
    if (root["allocator"]["mmap_threshold"])
      ex.allocator.mmap_threshold = get<long>(root["allocator"], "mmap_threshold", w, 0);
  }
  for (const std::string& step : cell_step_sections())  // the step parses its section (cell_step.hpp)
    if (root[step]) ex.step_sections.push_back({step, YAML::Dump(root[step])});
  if (root["published"]) ex.published = parse_published(root["published"], origin);
  if (root["pairwise"]) ex.pairwise = parse_pairwise(root["pairwise"], origin + ".pairwise");
  if (root["profiles"]) ex.profiles = parse_profiles(root["profiles"], origin);
  if (!root["datasets"] || !root["datasets"].IsSequence() || root["datasets"].size() == 0)
    throw ConfigError(origin + ": 'datasets' must be a non-empty list");
  if (!root["methods"] || !root["methods"].IsSequence() || root["methods"].size() == 0)
    throw ConfigError(origin + ": 'methods' must be a non-empty list");
  for (size_t i = 0; i < root["datasets"].size(); ++i)
    ex.datasets.push_back(
        parse_dataset(root["datasets"][i], origin + ".datasets[" + std::to_string(i) + "]", data_root, synthetic_dir));
  for (size_t i = 0; i < root["methods"].size(); ++i)
    for (MethodSpec& spec : parse_method_entry(root["methods"][i], origin + ".methods[" + std::to_string(i) + "]"))
      ex.methods.push_back(std::move(spec));
  check_unique_names(ex, origin);
  return ex;
}

std::string external_method_key(const YAML::Node& m, const std::string& w) {
  const std::string method = get<std::string>(m, "method", w, "");
  if (method.empty()) throw ConfigError(w + ": 'method' (the registry key) is required");
  const bool isolate = get<bool>(m, "isolate", w, false);
  if (method == "plugin") {
    const std::string path = get<std::string>(m, "path", w, "");
    if (path.empty()) throw ConfigError(w + ": a plugin method needs 'path' (the shared library)");
    return isolate ? isolated_plugin_key(path) : plugin_key(path);
  }
  if (m["path"] || isolate) throw ConfigError(w + ": 'path' and 'isolate' belong to 'method: plugin'");
  if (method == "exec") {
    if (!m["command"]) throw ConfigError(w + ": an exec method needs 'command' (a list: program and arguments)");
    const std::vector<std::string> words = m["command"].IsSequence()
                                               ? get<std::vector<std::string>>(m, "command", w, {})
                                               : split_command(get<std::string>(m, "command", w, ""));
    if (words.empty()) throw ConfigError(w + ".command: empty");
    return kExecPrefix + join_command(words);
  }
  if (m["command"]) throw ConfigError(w + ": 'command' belongs to 'method: exec'");
  return method;
}

}  // namespace

Experiment parse_experiment(const std::string& yaml_text, const std::string& origin, const std::string& data_root,
                            const std::string& synthetic_dir) {
  // Any yaml-cpp exception left (a key that is a list, a value of the wrong shape where a get<> is not
  // involved) becomes a ConfigError naming the file; found by fuzz/fuzz_experiment.cpp.
  try {
    return parse_experiment_node(yaml_text, origin, data_root, synthetic_dir);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ": " + e.what());
  }
}

void apply_profile(Experiment& ex, const std::string& name) {
  const auto found = ex.profiles.find(name);
  if (found == ex.profiles.end()) throw ConfigError(ex.name + ": no profile '" + name + "' in its 'profiles:' section");
  const Profile& q = found->second;
  auto keep = [&](auto& items, const std::vector<std::string>& names, auto name_of, const char* what) {
    if (names.empty()) return;
    for (const auto& n : names)
      if (std::none_of(items.begin(), items.end(), [&](const auto& i) { return name_of(i) == n; }))
        throw ConfigError(ex.name + ".profiles." + name + ": no " + what + " named '" + n + "'");
    items.erase(
        std::remove_if(items.begin(), items.end(),
                       [&](const auto& i) { return std::find(names.begin(), names.end(), name_of(i)) == names.end(); }),
        items.end());
  };
  keep(
      ex.datasets, q.datasets, [](const DatasetSpec& d) { return d.name; }, "dataset");
  keep(
      ex.methods, q.methods, [](const MethodSpec& m) { return m.label; }, "method (label)");
  if (q.repeats > 0) ex.repeats = q.repeats;
  if (!q.threads.empty()) ex.threads = q.threads;
  if (q.max_frames > 0)
    for (auto& d : ex.datasets)
      d.options.last = std::min(d.options.last, d.options.first + q.max_frames * d.options.stride);
}

void place_synthetic_data(Experiment& ex, const std::string& synthetic_dir) {
  for (auto& d : ex.datasets)
    if (d.synthetic)
      d.path = (std::filesystem::path(synthetic_dir) / synth::synthetic_folder_name(*d.synthetic)).string();
}

namespace {

/// A YAML double-quoted scalar (JSON's string syntax is YAML's).
std::string quoted(const std::string& text) { return nlohmann::json(text).dump(); }

}  // namespace

Experiment single_run_experiment(const SingleRun& run) {
  Experiment ex;
  ex.origin = "command line";
  ex.seed = run.seed;
  MethodSpec m;
  m.key = run.method;
  m.label = default_method_label(run.method);
  ex.name = m.label + "_adhoc";
  for (const auto& p : run.params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos) throw ConfigError("--param '" + p + "': expected NAME=VALUE");
    m.params[p.substr(0, eq)] = p.substr(eq + 1);
  }
  DatasetSpec d;
  d.path = run.dataset;
  d.name = std::filesystem::path(run.dataset).filename().string();
  if (run.stride == 0) throw ConfigError("command line: 'stride' must be >= 1");
  d.options.stride = run.stride;
  if (!run.frames.empty()) parse_frame_range(run.frames, d.options);
  std::string yaml = "name: " + ex.name + "\nseed: " + std::to_string(run.seed) +
                     "\ndatasets:\n  - path: " + quoted(run.dataset) + "\n    stride: " + std::to_string(run.stride) +
                     "\n";
  if (!run.frames.empty()) yaml += "    frames: " + quoted(run.frames) + "\n";
  yaml += "methods:\n  - method: " + quoted(run.method) + "\n";
  if (!m.params.empty()) yaml += "    params:\n";
  for (const auto& [k, v] : m.params) yaml += "      " + k + ": " + quoted(v) + "\n";
  ex.source_text = yaml;
  ex.datasets.push_back(std::move(d));
  ex.methods.push_back(std::move(m));
  return ex;
}

const std::vector<std::string>& cell_step_sections() {
  static const std::vector<std::string> sections = {"map"};
  return sections;
}

Experiment load_experiment(const std::string& path, const std::string& data_root, const std::string& synthetic_dir) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open experiment config");
  std::stringstream text;
  text << in.rdbuf();
  return parse_experiment(text.str(), path, data_root, synthetic_dir);
}

}  // namespace rgbd
