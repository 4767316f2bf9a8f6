#include "harness/report/claims_history.hpp"

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "harness/io/command.hpp"
#include "harness/results/experiment.hpp"
#include "harness/results/splits.hpp"

namespace rgbd {

namespace claims_history_detail {

namespace fs = std::filesystem;

std::string now_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string git(const std::string& repo, const std::string& args) {
  return run_command("TZ=UTC git -C " + shell_quoted(repo) + " " + args + " 2>/dev/null").out;
}

/// A path (absolute, or relative to the current folder) as git names it: relative to the work tree.
std::string tree_path(const std::string& repo, const std::string& path) {
  const fs::path p = fs::absolute(path);
  return fs::relative(fs::weakly_canonical(p), fs::weakly_canonical(repo)).generic_string();
}

/// The objects `names` (REV:PATH) read through one `git cat-file --batch`, in order ("" for a missing one).
std::vector<std::string> git_objects(const std::string& repo, const std::vector<std::string>& names) {
  const fs::path list = fs::temp_directory_path() / ("rgbd-claims-" + std::to_string(::getpid()) + ".txt");
  {
    std::ofstream out(list);
    for (const auto& n : names) out << n << "\n";
  }
  const std::string all = git(repo, "cat-file --batch < " + shell_quoted(list.string()));
  fs::remove(list);
  std::vector<std::string> out;
  size_t at = 0;
  for (size_t i = 0; i < names.size() && at < all.size(); ++i) {
    const size_t eol = all.find('\n', at);
    if (eol == std::string::npos) break;
    std::istringstream header(all.substr(at, eol - at));
    std::string sha, type;
    size_t size = 0;
    header >> sha >> type >> size;
    at = eol + 1;
    if (type != "blob") {  // "<name> missing"
      out.emplace_back();
      continue;
    }
    out.push_back(all.substr(at, size));
    at += size + 1;
  }
  out.resize(names.size());
  return out;
}

/// When each claim of one registry file took its current content: the oldest commit of the unbroken run of
/// versions, newest first, whose claim has the current digest (now, when the work tree's differs from
/// HEAD's).
void registration_times(const std::string& repo, const ClaimsRegistry& current, RegistrationHistory& h) {
  const std::string path = tree_path(repo, current.path);
  std::vector<std::pair<std::string, std::string>> commits;  // (revision, commit time), newest first
  std::istringstream log(
      git(repo, "log --format='%H %cd' --date=format-local:%Y-%m-%dT%H:%M:%SZ -- " + shell_quoted(path)));
  for (std::string rev, when; log >> rev >> when;) commits.emplace_back(rev, when);
  std::vector<std::string> names;
  for (const auto& [rev, _] : commits) names.push_back(rev + ":" + path);
  const auto texts = git_objects(repo, names);
  std::vector<std::map<std::string, std::string>> digests;  // per version: claim id -> content digest
  for (const auto& text : texts) {
    std::map<std::string, std::string> d;
    try {
      for (const auto& c : parse_claims_registry(text, path).claims) d[c.id] = c.content_digest;
    } catch (const std::exception&) {  // an older format: none of its claims is the current one
    }
    digests.push_back(std::move(d));
  }
  for (const auto& c : current.claims) {
    std::string when = now_utc();  // uncommitted, or changed since HEAD
    for (size_t v = 0; v < commits.size(); ++v) {
      const auto it = digests[v].find(c.id);
      if (it == digests[v].end() || it->second != c.content_digest) break;
      when = commits[v].second;
    }
    h.registered_utc[current.paper + "/" + c.id] = when;
  }
}

void note_run(RegistrationHistory& h, const std::string& meta_text, const std::string& where) {
  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(meta_text);
  } catch (const std::exception&) {
    return;
  }
  if (!meta.is_object() || !meta.contains("started_utc") || !meta.contains("config") || !meta["config"].is_string())
    return;
  const std::string started = meta["started_utc"].get<std::string>();
  for (const auto& unit : test_units_of_config(meta["config"].get<std::string>())) {
    auto it = h.first_run.find(unit);
    if (it == h.first_run.end() || started < it->second.started_utc) h.first_run[unit] = {started, where};
  }
}

/// Every committed version of every meta.json under `results` and every meta.json on disk there.
void first_runs(const std::string& repo, const std::string& results_root, RegistrationHistory& h) {
  const std::string results = tree_path(repo, results_root);
  std::istringstream log(git(repo, "log --format=commit:%H --name-only -- " + shell_quoted(results)));
  std::vector<std::string> names;
  std::string rev;
  for (std::string line; std::getline(log, line);) {
    if (line.rfind("commit:", 0) == 0)
      rev = line.substr(7);
    else if (fs::path(line).filename() == "meta.json")
      names.push_back(rev + ":" + line);
  }
  const auto texts = git_objects(repo, names);
  for (size_t i = 0; i < names.size(); ++i) note_run(h, texts[i], names[i]);
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(fs::path(repo) / results, ec); !ec && it != fs::end(it); ++it) {
    if (it->path().filename() != "meta.json") continue;
    std::ifstream in(it->path());
    std::stringstream text;
    text << in.rdbuf();
    note_run(h, text.str(), it->path().string());
  }
}

}  // namespace claims_history_detail

std::vector<std::string> test_units_of_config(const std::string& config_yaml) {
  using namespace claims_history_detail;
  std::vector<std::string> units;
  try {
    const YAML::Node root = YAML::Load(config_yaml);
    if (!root["datasets"] || !root["datasets"].IsSequence()) return units;
    for (const auto& d : root["datasets"]) {
      // Only what decides the unit and the split: older configs may hold keys today's parser refuses.
      DatasetSpec spec;
      if (d["synthetic"]) {
        spec.synthetic.emplace();
        spec.synthetic->seed = d["synthetic"]["seed"] ? d["synthetic"]["seed"].as<uint64_t>() : 1;
      } else if (d["data"]) {
        spec.path = d["data"].as<std::string>();
      } else {
        continue;
      }
      if (d["frames"]) parse_frame_range(d["frames"].as<std::string>(), spec.options);
      const std::string split = dataset_split(spec);
      if (split == "test" || split == "mixed") units.push_back(dataset_unit(spec));
    }
  } catch (const std::exception&) {
  }
  return units;
}

RegistrationHistory registration_history(const std::string& repo, const std::string& results_root,
                                         const std::vector<ClaimsRegistry>& registries) {
  using namespace claims_history_detail;
  RegistrationHistory h;
  std::string top = git(repo, "rev-parse --show-toplevel");
  while (!top.empty() && top.back() == '\n') top.pop_back();
  if (top.empty()) {
    h.note = repo + " is not in a git work tree: when each claim was registered cannot be shown";
    return h;
  }
  h.known = true;
  for (const auto& r : registries) registration_times(top, r, h);
  first_runs(top, results_root, h);
  return h;
}

std::vector<std::string> post_hoc_units(const RegistrationHistory& h, const ClaimsRegistry& r, const Claim& c) {
  using namespace claims_history_detail;
  std::vector<std::string> out;
  const auto reg = h.registered_utc.find(r.paper + "/" + c.id);
  if (reg == h.registered_utc.end()) return out;
  for (const auto& u : c.units) {
    const auto run = h.first_run.find(u);
    if (run != h.first_run.end() && run->second.started_utc < reg->second)
      out.push_back(u + " (first run " + run->second.started_utc + " in " + run->second.where + "; registered " +
                    reg->second + ")");
  }
  return out;
}

}  // namespace rgbd
