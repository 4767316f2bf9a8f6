#include "harness/results/splits.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include <yaml-cpp/yaml.h>

#include "harness/core/error.hpp"

namespace rgbd {
namespace {

/// "A:B" -> [A, B); "A:" -> [A, end).
std::pair<uint64_t, uint64_t> parse_range(const std::string& text, const std::string& where) {
  const auto colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    const uint64_t a = std::stoull(text.substr(0, colon));
    const uint64_t b = colon + 1 < text.size() ? std::stoull(text.substr(colon + 1)) : uint64_t(-1);
    if (b <= a) throw std::invalid_argument("empty");
    return {a, b};
  } catch (const std::exception&) {
    throw ConfigError(where + ": '" + text + "' is not a range A:B with A < B");
  }
}

std::vector<SplitEntry> parse_entries(const YAML::Node& list, const std::string& where) {
  std::vector<SplitEntry> out;
  if (!list) return out;
  if (!list.IsSequence()) throw ConfigError(where + ": expected a list");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    const YAML::Node e = list[i];
    SplitEntry s;
    if (e["data"]) s.data = e["data"].as<std::string>();
    if (e["recording"]) s.recording = e["recording"].as<std::string>();
    if (e["frames"]) std::tie(s.first, s.last) = parse_range(e["frames"].as<std::string>(), at + ".frames");
    if (e["synthetic_seeds"]) s.seeds = parse_range(e["synthetic_seeds"].as<std::string>(), at + ".synthetic_seeds");
    if (s.data.empty() == !s.seeds) throw ConfigError(at + ": give either data: or synthetic_seeds:");
    out.push_back(s);
  }
  return out;
}

bool ends_with_folder(const std::string& path, const std::string& folder) {
  const auto p = std::filesystem::path(path).lexically_normal().generic_string();
  const auto f = std::filesystem::path(folder).lexically_normal().generic_string();
  std::string tail = p;
  while (!tail.empty() && tail.back() == '/') tail.pop_back();
  return tail == f || (tail.size() > f.size() && tail.compare(tail.size() - f.size(), f.size(), f) == 0 &&
                       tail[tail.size() - f.size() - 1] == '/');
}

bool overlaps(const DatasetSpec& d, const SplitEntry& e) {
  if (e.seeds) return d.synthetic && d.synthetic->seed >= e.seeds->first && d.synthetic->seed < e.seeds->second;
  if (d.synthetic || !ends_with_folder(d.path, e.data)) return false;
  return std::max(d.options.first, e.first) < std::min(d.options.last, e.last);
}

const std::string& recording_of(const SplitEntry& e) { return e.recording.empty() ? e.data : e.recording; }

bool inside(const DatasetSpec& d, const SplitEntry& e) {
  if (!overlaps(d, e)) return false;
  return e.seeds || (d.options.first >= e.first && d.options.last <= e.last);
}

}  // namespace

Splits load_splits(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    throw ConfigError(path + ": " + e.what());
  }
  try {
    return Splits{parse_entries(root["tune"], path + ": tune"), parse_entries(root["test"], path + ": test")};
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

const Splits& project_splits() {
  static const Splits splits = [] {
    const std::string path = std::string(RGBD_BENCH_SOURCE_DIR) + "/experiments/splits.yaml";
    if (!std::filesystem::exists(path)) {
      std::cerr << "warning: " << path << " not found: no dataset is marked as tune or test split\n";
      return Splits{};
    }
    return load_splits(path);
  }();
  return splits;
}

std::string dataset_split(const DatasetSpec& dataset, const Splits& splits) {
  const auto any = [&](const std::vector<SplitEntry>& entries, bool (*test)(const DatasetSpec&, const SplitEntry&)) {
    return std::any_of(entries.begin(), entries.end(), [&](const SplitEntry& e) { return test(dataset, e); });
  };
  if (any(splits.tune, overlaps)) return any(splits.test, overlaps) ? "mixed" : "tune";
  return any(splits.test, inside) ? "test" : "";
}

std::string dataset_unit(const DatasetSpec& dataset, const Splits& splits) {
  if (dataset.synthetic) return "synthetic:" + std::to_string(dataset.synthetic->seed);
  for (const auto* entries : {&splits.test, &splits.tune})
    for (const auto& e : *entries)
      if (!e.seeds && ends_with_folder(dataset.path, e.data)) return "recording:" + recording_of(e);
  return "recording:" + std::filesystem::path(dataset.path).lexically_normal().filename().string();
}

bool unit_on_test_split(const std::string& unit, const Splits& splits) {
  const std::string synthetic = "synthetic:", recording = "recording:";
  for (const auto& e : splits.test) {
    if (e.seeds && unit.rfind(synthetic, 0) == 0) {
      const auto seed = std::stoull(unit.substr(synthetic.size()));
      if (seed >= e.seeds->first && seed < e.seeds->second) return true;
    }
    if (!e.seeds && unit == recording + recording_of(e)) return true;
  }
  return false;
}

std::string split_notes(const std::set<std::string>& splits) {
  std::string notes;
  if (splits.count("tune")) notes += std::string("\n") + tune_split_note() + "\n";
  if (splits.count("mixed")) notes += std::string("\n") + mixed_split_note() + "\n";
  return notes;
}

const char* split_mark(const std::string& split) {
  if (split == "tune") return "\u2020";
  if (split == "mixed") return "\u2021";
  return "";
}

std::string marked_dataset(const std::string& name, const std::string& split) {
  const std::string mark = split_mark(split);
  return mark.empty() ? name : name + " " + mark;
}

}  // namespace rgbd
