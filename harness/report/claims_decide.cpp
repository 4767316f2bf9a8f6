#include "harness/report/claims_decide.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "harness/core/error.hpp"

namespace rgbd {

namespace claims_decide_detail {

std::string g4(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string bound_text(const Criterion& c) {
  return c.op == "within" ? "[" + g4(c.lower) + ", " + g4(c.upper) + "]" : c.op + " " + g4(c.value);
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// Rule U, I and the Harness bands for one measured claim.
void decide_measured(const Claim& c, ClaimOutcome& o) {
  std::vector<double> values;
  for (const auto& v : o.measurement.values) values.push_back(v.value);
  o.interval = claim_interval(values);
  const std::string missing = o.measurement.missing.empty() ? "" : "; no data for " + joined(o.measurement.missing);
  const std::string counted = c.units.empty()
                                  ? std::to_string(values.size()) + " datasets"
                                  : std::to_string(values.size()) + " of " + std::to_string(c.units.size()) + " units";
  if (values.empty()) {  // rule M: no data is untestable, never inconclusive or failed
    o.decision = Decision::Untestable;
    o.reason = "no measurement: " + counted + " measured" + missing;
    return;
  }
  if (values.size() < kMinClaimUnits) {
    o.decision = Decision::Inconclusive;
    o.reason = counted + " measured: rule U needs " + std::to_string(kMinClaimUnits) + " independent units (" +
               std::to_string(kMinClaimUnits - values.size()) + " more)" + missing;
    return;
  }
  std::tie(o.decision, o.reason) = decide_interval(c.criterion, o.interval.interval);
  o.reason += missing;
  if (c.criterion.basis != CriterionBasis::Harness) return;
  for (const auto& [factor, name] : {std::pair<double, const char*>{0.5, "half"}, {2.0, "twice"}}) {
    const Criterion k = scaled_band(c.criterion, factor);
    o.sensitivity.push_back(std::string("at ") + name + " the harness's band (" + bound_text(k) +
                            "): " + decision_name(decide_interval(k, o.interval.interval).first));
  }
}

/// The derived claim of a BothEstimated claim: arm a (the one the claim favours) fails no more often.
ClaimOutcome failure_claim(const Claim& c, const ClaimOutcome& parent) {
  ClaimOutcome o;
  o.id = c.id + "__failures";
  o.claim = &c;
  o.derived = true;
  o.measurement.values = parent.measurement.failure_difference;
  o.measurement.source = parent.measurement.source + " (method_ok: share failed, a minus b)";
  Claim k = c;
  k.criterion = {"<=", 0, 0, 0, 0, CriterionBasis::Sign, "", "the arm the claim favours fails no more often"};
  decide_measured(k, o);
  o.post_hoc = parent.post_hoc;
  o.counted = parent.counted && o.decision != Decision::Untestable;
  return o;
}

ClaimOutcome judge(const ClaimsRegistry& r, const Claim& c, const std::string& root, const RegistrationHistory& h) {
  ClaimOutcome o;
  o.id = c.id;
  o.claim = &c;
  o.central = c.central;
  if (!c.untestable.empty()) {
    o.reason = c.untestable;
    return o;
  }
  try {
    o.measurement = measure(c.measure, (std::filesystem::path(root) / c.measure.folder).string(), c.units);
  } catch (const std::exception& e) {  // rule M: no measurement is untestable, never failed
    o.reason = std::string("no measurement: ") + e.what();
    return o;
  }
  decide_measured(c, o);
  o.post_hoc = post_hoc_units(h, r, c);
  o.counted = h.known && o.post_hoc.empty();
  if (!h.known && !h.note.empty()) o.reason += "; not counted: " + h.note;
  if (!o.post_hoc.empty()) o.reason += "; post hoc, not counted: " + joined(o.post_hoc);
  return o;
}

}  // namespace claims_decide_detail

const char* decision_name(Decision d) {
  using namespace claims_decide_detail;
  switch (d) {
    case Decision::Holds:
      return "holds";
    case Decision::Fails:
      return "fails";
    case Decision::Inconclusive:
      return "inconclusive";
    case Decision::Untestable:
      return "untestable";
  }
  return "?";
}

std::pair<Decision, std::string> decide_interval(const Criterion& c, const Interval& iv) {
  using namespace claims_decide_detail;
  const std::string span = "[" + g4(iv.lo) + ", " + g4(iv.hi) + "]";
  if (!std::isfinite(iv.lo) || !std::isfinite(iv.hi)) return {Decision::Inconclusive, "no interval"};
  if (c.op == "within") {
    if (c.lower < iv.lo && iv.hi < c.upper) return {Decision::Holds, span + " inside " + bound_text(c)};
    if (iv.hi < c.lower || iv.lo > c.upper) return {Decision::Fails, span + " outside " + bound_text(c)};
    return {Decision::Inconclusive, span + " touches or straddles a bound of " + bound_text(c)};
  }
  const bool below = c.op == "<" || c.op == "<=";
  if (below ? iv.hi < c.value : iv.lo > c.value)
    return {Decision::Holds, span + " lies wholly " + (below ? "below " : "above ") + g4(c.value)};
  if (below ? iv.lo > c.value : iv.hi < c.value)
    return {Decision::Fails, span + " lies wholly " + (below ? "above " : "below ") + g4(c.value)};
  return {Decision::Inconclusive, span + " touches or straddles " + g4(c.value)};
}

Criterion scaled_band(const Criterion& c, double factor) {
  using namespace claims_decide_detail;
  Criterion k = c;
  if (c.op == "within") {
    k.lower = c.reference - factor * (c.reference - c.lower);
    k.upper = c.reference + factor * (c.upper - c.reference);
  } else {
    k.value = c.reference + factor * (c.value - c.reference);
  }
  return k;
}

PaperOutcome decide_paper(const ClaimsRegistry& r, const std::string& root, const RegistrationHistory& h,
                          bool cut_down) {
  using namespace claims_decide_detail;
  PaperOutcome p;
  p.registry = &r;
  for (const auto& c : r.claims) {
    p.claims.push_back(judge(r, c, root, h));
    if (c.failures == FailureRule::BothEstimated && c.untestable.empty() && !p.claims.back().measurement.values.empty())
      p.claims.push_back(failure_claim(c, p.claims.back()));
  }
  std::tie(p.verdict, p.why) = paper_verdict(p.claims, cut_down);
  return p;
}

std::pair<std::string, std::string> paper_verdict(const std::vector<ClaimOutcome>& claims, bool cut_down) {
  using namespace claims_decide_detail;
  std::vector<std::string> fails, open, untested;
  size_t holds = 0, central = 0;
  for (const auto& o : claims) {
    if (!o.central) continue;
    ++central;
    if (!o.counted || o.decision == Decision::Untestable) {
      untested.push_back(o.id + (o.decision == Decision::Untestable ? " (untestable)" : " (not counted)"));
    } else if (o.decision == Decision::Fails) {
      fails.push_back(o.id);
    } else if (o.decision == Decision::Inconclusive) {
      open.push_back(o.id);
    } else {
      ++holds;
    }
  }
  const std::string prefix = cut_down ? "cut-down run (a quick profile), " : "";
  std::string why;
  if (!fails.empty()) why = "fails: " + joined(fails);
  if (!open.empty()) why += (why.empty() ? "" : "; ") + std::string("inconclusive: ") + joined(open);
  if (!untested.empty()) why += (why.empty() ? "" : "; ") + std::string("not tested: ") + joined(untested);
  if (!fails.empty()) return {prefix + "not reproduced", why};
  if (untested.size() == central) return {prefix + "not testable here", why};
  if (holds == central) return {prefix + "reproduced", "all " + std::to_string(central) + " central claims hold"};
  return {prefix + "reproduced in part",
          std::to_string(holds) + " of " + std::to_string(central) + " central claims hold; " + why};
}

}  // namespace rgbd
