#pragma once
// What `rgbd-bench claims` writes (docs/claims.md): per paper the verdict, the claims table and its notes
// (claims_NNN.md), the same measures applied to the paper's protocol runs as findings that are shown and
// never counted (findings_NNN.md), and every number of both in claims.json. scripts/reproduction_report.py
// lays these files out in paper/REPRODUCTION.md; it decides nothing.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "harness/report/claims_decide.hpp"

namespace rgbd {

/// One claim measured on one of its paper's protocol runs (registry `protocol:`), per dataset.
struct Finding {
  const Claim* claim = nullptr;
  std::string folder;
  ClaimOutcome outcome;  ///< decided by the same rules; never counted
  std::string error;     ///< why the folder could not be measured ("" when it was)
};

/// Every protocol finding of a paper measured on `results_root`.
std::vector<Finding> protocol_findings(const ClaimsRegistry& r, const std::string& results_root);

/// The verdict line, the claims table and the notes under it.
std::string claims_markdown(const PaperOutcome& p);
/// One paragraph per finding.
std::string findings_markdown(const std::vector<Finding>& findings);
nlohmann::json claims_json(const std::vector<PaperOutcome>& papers, const std::vector<std::vector<Finding>>& findings);

/// The sentence that states a finding, from its outcome (the decision code's words).
std::string finding_sentence(const Finding& f);

}  // namespace rgbd
