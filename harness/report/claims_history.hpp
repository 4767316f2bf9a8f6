#pragma once
// Whether each claim was registered before the data that judge it existed (docs/claims.md, rule P). From
// git: when each claim took its current content (claims_registry.hpp content_digest: centrality, shape,
// measure, failure rule, criterion, units), and when each test-split unit was first run, from every
// committed version of every results folder's meta.json (its start time and its config's datasets) and the
// results folders on disk. A claim whose units include one first run before the claim took its current
// content is post hoc: shown, never counted toward a paper's verdict.
#include <map>
#include <string>
#include <vector>

#include "harness/report/claims_registry.hpp"

namespace rgbd {

struct FirstRun {
  std::string started_utc;  ///< YYYY-MM-DDTHH:MM:SSZ
  std::string where;        ///< the meta.json (revision:path, or the folder on disk) that shows it
};

struct RegistrationHistory {
  bool known = false;                                 ///< false without git history: then no claim is counted (rule P)
  std::string note;                                   ///< why not known
  std::map<std::string, std::string> registered_utc;  ///< "paper/id" -> when it took its current content
  std::map<std::string, FirstRun> first_run;          ///< test-split unit -> its first run
};

/// Reads the history of the git work tree `repo` lies in; `results_root` and each registry's path (absolute,
/// or relative to the current folder) are where the meta.json files and the registry files are. `registries` are the
/// current ones (their content digests are matched against each version).
RegistrationHistory registration_history(const std::string& repo, const std::string& results_root,
                                         const std::vector<ClaimsRegistry>& registries);

/// The units of a claim first run before it was registered, as "unit (first run START in WHERE; registered
/// AT)"; empty when every unit is fresh.
std::vector<std::string> post_hoc_units(const RegistrationHistory& h, const ClaimsRegistry& r, const Claim& c);

/// The units a results folder's experiment config (YAML text) runs on the test split, by dataset_unit.
std::vector<std::string> test_units_of_config(const std::string& config_yaml);

}  // namespace rgbd
