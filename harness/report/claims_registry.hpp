#pragma once
// The claims registry (paper/claims/NNN.yaml; docs/claims.md states the rules): every claim of a paper,
// where the paper makes it (section, and the line and sentence of its text file, with a digest of that
// sentence), the quantity measured for it, how failed pairs count, the criterion and what it rests on, and
// the independent units that judge it. Loaded and validated here; measured by claims_measures.hpp and decided
// by claims_decide.hpp.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rgbd {

/// Where in the paper's text file (../shared/papers/<text>) a claim stands: a line (a paragraph), a
/// sentence of it (1-based, split by split_sentences; 0: the whole line), or lines [line, last_line].
struct ClaimSource {
  int line = 0, last_line = 0, sentence = 0;
  std::string digest;  ///< text_digest of the normalised text cited
};

/// What the criterion's number rests on.
enum class CriterionBasis {
  Sign,       ///< the paper gives no number: the sign (or 1 for a ratio) is the claim
  Published,  ///< a figure the paper prints, or one its printed table gives by arithmetic
  Harness,    ///< a band or threshold the harness chose: decided also at half and at twice it
  Zero,       ///< "none left" over the paper's N cases: the rule of three, 3 / N
};

struct Criterion {
  std::string op;  ///< <, <=, >, >=, within
  double value = 0, lower = 0, upper = 0;
  double reference = 0;  ///< Harness basis: the paper's own figure the band is taken around
  CriterionBasis basis = CriterionBasis::Sign;
  std::string unit, note;
};

/// How a pair (or place, or frame) a method did not estimate enters the claim's statistic.
enum class FailureRule {
  Timed,            ///< a timing: every pair is timed, estimated or not
  NotInBounds,      ///< a pair without an estimate is a pair not within the success bounds
  BothEstimated,    ///< values on the pairs both arms estimated; the failure difference is a claim of its own
  Chained,          ///< a trajectory statistic: a failed pair is chained as no motion, by its definition
  UnmeasuredLeave,  ///< an item without a measurement leaves the denominator, and is counted
};

/// A named measure (claims_measures.hpp) and its parameters, each a list of words (a scalar: one).
struct MeasureSpec {
  std::string kind, folder;
  std::map<std::string, std::vector<std::string>> params;
  const std::string& param(const std::string& key) const;  ///< the first word; ConfigError if absent
};

struct Claim {
  std::string id, where, claim, quantity;
  bool central = false;
  ClaimSource source;
  std::string untestable;  ///< why, for a claim no measurement here can address ("" otherwise)
  std::string shape;       ///< the coverage simulation's shape: mean, paired_difference, rate_difference, ...
  MeasureSpec measure;
  FailureRule failures = FailureRule::Timed;
  Criterion criterion;
  std::vector<std::string> units;  ///< unit ids (synthetic:105, recording:tum_fr1_xyz), expanded
  /// The paper's protocol runs (results folders) the same measure is shown on, per dataset, never counted.
  std::vector<std::string> protocol;
  /// Digest of what decides the claim (centrality, shape, measure, failure rule, criterion, units): a change
  /// to any of them after a run on a unit makes that run a post-hoc one (claims_history.hpp).
  std::string content_digest;
};

struct ClaimsRegistry {
  std::string paper, method, text, path;
  std::vector<Claim> claims;
};

/// The shapes the coverage simulation covers (tests/test_claim_coverage.cpp).
const std::vector<std::string>& claim_shapes();

/// Parses one registry file; ConfigError naming the file and claim for anything malformed.
ClaimsRegistry load_claims_registry(const std::string& path);
ClaimsRegistry parse_claims_registry(const std::string& yaml_text, const std::string& path);
/// Every NNN.yaml of `dir`, in paper order.
std::vector<ClaimsRegistry> load_claims_registries(const std::string& dir);

/// "synthetic:105:115" -> synthetic:105 ... synthetic:114; any other id is kept as it is.
std::vector<std::string> expand_units(const std::string& spec);

/// Problems of the registries as sentences (empty: valid): missing fields, unknown measure kinds or
/// parameters, units off the test split (`test_units`: whether a unit id lies on it).
std::vector<std::string> validate_claims(const std::vector<ClaimsRegistry>& registries,
                                         bool (*on_test_split)(const std::string& unit));

/// The sentences of a paragraph: split after '.', '?' or '!' followed by a space and an upper-case letter,
/// a digit or an opening bracket, except after an abbreviation (Fig., Figs., Eq., Eqs., Sec., et al., i.e.,
/// e.g., No., vs.) or a single capital letter (an initial).
std::vector<std::string> split_sentences(const std::string& paragraph);
/// The cited text normalised (lower case, every run of white space one space, trimmed) and its digest:
/// FNV-1a 64 (Fowler, Noll and Vo) as 16 hex digits.
std::string normalise_text(const std::string& text);
std::string text_digest(const std::string& text);

/// "line 233, sentence 2", "lines 228-237".
std::string source_text(const ClaimSource& source);
/// The text a source cites from the paper's lines (lines[0] is line 1); InputError when it is not there.
std::string cited_text(const std::vector<std::string>& lines, const ClaimSource& source, const std::string& where);

/// Problems of every claim's source against the paper texts in `papers_dir` (empty: every digest matches).
std::vector<std::string> check_claim_sources(const std::vector<ClaimsRegistry>& registries,
                                             const std::string& papers_dir);

const char* basis_name(CriterionBasis b);
const char* failure_rule_name(FailureRule f);
/// What a failure rule means, as the report prints it.
const char* failure_rule_text(FailureRule f);

}  // namespace rgbd
