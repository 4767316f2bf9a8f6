#pragma once
// Deciding the registered claims and the papers' verdicts (docs/claims.md, "Claims and decision rules").
// Each claim: its measurement (claims_measures.hpp) on its units, the declared interval of the median unit
// value (harness/metrics/unit_interval.hpp), a three-valued decision against the criterion, the same at half
// and twice a band the harness chose, and whether it was registered before its units were first run
// (claims_history.hpp). Each paper: one verdict from its central claims.
#include <string>
#include <vector>

#include "harness/metrics/unit_interval.hpp"
#include "harness/report/claims_history.hpp"
#include "harness/report/claims_measures.hpp"
#include "harness/report/claims_registry.hpp"

namespace rgbd {

enum class Decision { Holds, Fails, Inconclusive, Untestable };
const char* decision_name(Decision d);

struct ClaimOutcome {
  std::string id;                ///< the claim's id; a derived failure claim's is "<id>__failures"
  const Claim* claim = nullptr;  ///< its registry entry (a derived claim's: its parent's)
  bool derived = false;          ///< the failure difference of a BothEstimated claim (secondary)
  bool central = false;
  Measurement measurement;
  UnitInterval interval;
  Decision decision = Decision::Untestable;
  std::string reason;
  std::vector<std::string> sensitivity;  ///< Harness basis: the decision at half and at twice the band
  std::vector<std::string> post_hoc;     ///< units first run before the claim was registered
  bool counted = false;                  ///< enters the paper's verdict
};

struct PaperOutcome {
  const ClaimsRegistry* registry = nullptr;
  std::vector<ClaimOutcome> claims;
  std::string verdict, why;
};

/// Rule I: the decision an interval gives against a criterion (holds only when the whole interval lies
/// strictly on the paper's side; an interval touching the bound is inconclusive), with the reason.
std::pair<Decision, std::string> decide_interval(const Criterion& c, const Interval& interval);

/// A criterion's band (its distance from the paper's reference figure) scaled by `factor`.
Criterion scaled_band(const Criterion& c, double factor);

/// Every claim of a paper measured on `results_root` and decided; `cut_down` marks a quick profile's run.
PaperOutcome decide_paper(const ClaimsRegistry& r, const std::string& results_root, const RegistrationHistory& h,
                          bool cut_down);

/// Rule V: reproduced only when every central claim was tested, counted and holds; not reproduced when a
/// counted central claim fails; not testable here when no central claim was tested; reproduced in part
/// otherwise, naming every central claim that is inconclusive, untestable, post hoc or without data.
std::pair<std::string, std::string> paper_verdict(const std::vector<ClaimOutcome>& claims, bool cut_down);

}  // namespace rgbd
