#include "harness/report/claims_report.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "harness/io/markdown_table.hpp"

namespace rgbd {

namespace claims_report_detail {

std::string g4(double v) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string cell(std::string text) {  // a literal bar (|dx|) would end a Markdown cell
  for (size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2) text.replace(at, 1, "\\|");
  return text;
}

std::string criterion_text(const Claim& c) {
  const auto& k = c.criterion;
  const std::string unit = k.unit.empty() ? "" : " " + k.unit;
  const std::string bound =
      k.op == "within" ? "in [" + g4(k.lower) + ", " + g4(k.upper) + "]" + unit : k.op + " " + g4(k.value) + unit;
  static const char* basis[] = {"the sign is the claim", "the paper's figure", "the harness's band", "rule Z, zero"};
  return c.quantity + " " + bound + " (" + basis[int(k.basis)] + ": " + k.note + ")";
}

/// A unit's value and what went into it: "synthetic:105 0.25 (n = 20; failed a 3, b 1; 2 unmeasured)", n
/// the pairs, frames, places or repeats the value was computed over.
std::string unit_text(const UnitValue& v) {
  std::string s = v.unit + " " + g4(v.value) + " (n = " + std::to_string(v.items);
  if (v.failed_a || v.failed_b) s += "; failed a " + std::to_string(v.failed_a) + ", b " + std::to_string(v.failed_b);
  if (v.unmeasured) s += "; " + std::to_string(v.unmeasured) + " unmeasured";
  return s + ")";
}

std::string ours_text(const ClaimOutcome& o) {
  if (o.decision == Decision::Untestable && o.measurement.values.empty()) return "n/a";
  const auto& i = o.interval;
  std::string s = g4(i.median);
  if (std::isfinite(i.interval.lo))
    s += " [" + g4(i.interval.lo) + ", " + g4(i.interval.hi) + "] (order statistics " + std::to_string(i.rank) +
         " and " + std::to_string(i.units + 1 - i.rank) + " of " + std::to_string(i.units) + ", coverage " +
         g4(100 * i.coverage) + "%)";
  return s;
}

std::string decision_text(const ClaimOutcome& o) {
  std::string d = std::string("**") + decision_name(o.decision) + "**";
  if (o.decision != Decision::Untestable && !o.counted) d += " (not counted)";
  return d + ": " + o.reason;
}

nlohmann::json outcome_json(const ClaimOutcome& o) {
  nlohmann::json j = {{"id", o.id},
                      {"central", o.central},
                      {"derived", o.derived},
                      {"decision", decision_name(o.decision)},
                      {"reason", o.reason},
                      {"counted", o.counted},
                      {"post_hoc", o.post_hoc},
                      {"sensitivity", o.sensitivity},
                      {"source", o.measurement.source},
                      {"missing_units", o.measurement.missing}};
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  j["median"] = num(o.interval.median);
  j["lo"] = num(o.interval.interval.lo);
  j["hi"] = num(o.interval.interval.hi);
  j["coverage"] = num(o.interval.coverage);
  j["units"] = nlohmann::json::array();
  for (const auto& v : o.measurement.values)
    j["units"].push_back({{"unit", v.unit},
                          {"value", v.value},
                          {"items", v.items},
                          {"unmeasured", v.unmeasured},
                          {"failed_a", v.failed_a},
                          {"failed_b", v.failed_b}});
  if (o.claim && !o.derived) j["failures"] = failure_rule_name(o.claim->failures);
  return j;
}

}  // namespace claims_report_detail

std::vector<Finding> protocol_findings(const ClaimsRegistry& r, const std::string& root) {
  using namespace claims_report_detail;
  std::vector<Finding> out;
  RegistrationHistory none;  // protocol runs are shown, never counted
  for (const auto& c : r.claims) {
    for (const auto& folder : c.protocol) {
      Finding f;
      f.claim = &c;
      f.folder = folder;
      Claim shown = c;
      shown.measure.folder = folder;
      shown.units = {};
      try {
        ClaimsRegistry one = r;
        one.claims = {shown};
        f.outcome = decide_paper(one, root, none, false).claims.front();
        f.outcome.claim = &c;
        f.outcome.counted = false;
      } catch (const std::exception& e) {
        f.error = e.what();
      }
      out.push_back(std::move(f));
    }
  }
  return out;
}

std::string finding_sentence(const Finding& f) {
  using namespace claims_report_detail;
  const ClaimOutcome& o = f.outcome;
  std::string s = "`" + f.claim->id + "` on `" + f.folder + "`";
  if (!f.error.empty()) return s + ": not measured (" + f.error + ").";
  if (o.measurement.values.empty()) return s + ": " + o.reason + ".";
  s += " (" + o.measurement.source + "): ";
  for (size_t i = 0; i < o.measurement.values.size(); ++i) s += (i ? "; " : "") + unit_text(o.measurement.values[i]);
  s += ". The claim wants " + criterion_text(*f.claim) + "; by the same rules these datasets give **" +
       decision_name(o.decision) + "** (" + o.reason + "), shown and never counted";
  return s + (o.measurement.values.size() < kMinClaimUnits ? ": they are not independent test units." : ".");
}

std::string claims_markdown(const PaperOutcome& p) {
  using namespace claims_report_detail;
  const auto& r = *p.registry;
  std::string md = "**Verdict (registered claims, test split): " + p.verdict + "** - " + p.why + " (`paper/claims/" +
                   r.paper + ".yaml`, decided by `rgbd-bench claims`).\n\n";
  MarkdownTable t(
      {"claim", "where", "central", "criterion", "failures", "ours: median [95% interval]", "units", "decision"},
      "llllllrl");
  std::string notes;
  for (const auto& o : p.claims) {
    const Claim& c = *o.claim;
    const std::string where = c.where + " (" + source_text(c.source) + ")";
    const std::string what = o.derived
                                 ? "the failures of `" + c.id + "`: share of pairs arm a failed minus arm b's <= 0"
                                 : (c.untestable.empty() ? criterion_text(c) : "untestable here");
    t.row({cell("`" + o.id + "`: " + (o.derived ? "the favoured arm fails no more often" : c.claim)), cell(where),
           o.central ? "yes" : "no", cell(what), c.untestable.empty() ? failure_rule_name(c.failures) : "",
           cell(ours_text(o)), std::to_string(o.measurement.values.size()), cell(decision_text(o))});
    if (!o.measurement.values.empty()) {
      notes += "- `" + o.id + "` (" + o.measurement.source + "): ";
      for (size_t i = 0; i < o.measurement.values.size(); ++i)
        notes += (i ? "; " : "") + unit_text(o.measurement.values[i]);
      notes += ".";
      for (const auto& line : o.sensitivity) notes += " " + line + ".";
      notes += "\n";
    }
  }
  md += t.str() + "\nPer unit (a = the arm the claim favours, b = the other):\n\n" + notes;
  md += "\nFailures: `not_in_bounds`: " + std::string(failure_rule_text(FailureRule::NotInBounds)) +
        "; `both_estimated`: " + failure_rule_text(FailureRule::BothEstimated) +
        "; `chained`: " + failure_rule_text(FailureRule::Chained) +
        "; `unmeasured_leave`: " + failure_rule_text(FailureRule::UnmeasuredLeave) +
        "; `timed`: " + failure_rule_text(FailureRule::Timed) + ".\n";
  return md;
}

std::string findings_markdown(const std::vector<Finding>& findings) {
  using namespace claims_report_detail;
  std::string md;
  for (const auto& f : findings) md += "- " + finding_sentence(f) + "\n";
  return md;
}

nlohmann::json claims_json(const std::vector<PaperOutcome>& papers, const std::vector<std::vector<Finding>>& findings) {
  using namespace claims_report_detail;
  nlohmann::json j = {{"papers", nlohmann::json::array()}};
  for (size_t i = 0; i < papers.size(); ++i) {
    const auto& p = papers[i];
    nlohmann::json pj = {{"paper", p.registry->paper},
                         {"method", p.registry->method},
                         {"verdict", p.verdict},
                         {"why", p.why},
                         {"claims", nlohmann::json::array()},
                         {"findings", nlohmann::json::array()}};
    for (const auto& o : p.claims) pj["claims"].push_back(outcome_json(o));
    for (const auto& f : findings[i]) {
      nlohmann::json fj = f.error.empty() ? outcome_json(f.outcome) : nlohmann::json{{"error", f.error}};
      fj["claim"] = f.claim->id;
      fj["folder"] = f.folder;
      fj["sentence"] = finding_sentence(f);
      pj["findings"].push_back(fj);
    }
    j["papers"].push_back(pj);
  }
  return j;
}

}  // namespace rgbd
