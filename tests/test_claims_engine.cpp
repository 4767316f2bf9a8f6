// The claims engine (harness/report/claims_*.hpp; docs/claims.md): the registry and its sources, the
// decisions of rule I, the verdicts of rule V, failed pairs that change only the failure counts, a measure
// that uses exactly its units, and the post-hoc check of rule P on a planted git history.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "harness/core/error.hpp"
#include "harness/io/command.hpp"
#include "harness/report/claims_decide.hpp"
#include "harness/report/claims_history.hpp"
#include "harness/report/claims_measures.hpp"
#include "harness/report/claims_registry.hpp"
#include "test_support.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

/// A results folder whose config names one synthetic dataset per seed (synthetic_sN, unit synthetic:N).
void planted_config(const fs::path& dir, const std::vector<int>& seeds) {
  std::string yaml = "name: planted\ndatasets:\n";
  for (int s : seeds)
    yaml += "  - {name: synthetic_s" + std::to_string(s) +
            ", synthetic: {scene: room-4x5, frames: 10, seed: " + std::to_string(s) + "}}\n";
  yaml += "methods: [{method: a}, {method: b}]\n";
  write(dir / "config.yaml", yaml);
}

const char* kPairsHeader =
    "method,dataset,threads,repeat,target,source,method_ok,has_gt,trans_err_cm,gt_ok,matches,gt_outliers\n";

std::string pair_line(const std::string& method, int seed, int pair, bool ok, double err, bool in_bounds) {
  return method + ",synthetic_s" + std::to_string(seed) + ",1,0," + std::to_string(pair) + "," +
         std::to_string(pair + 1) + "," + (ok ? "1" : "0") + ",1," + (ok ? std::to_string(err) : "") + "," +
         (in_bounds ? "1" : "0") + ",10,1\n";
}

/// Five seeds, four pairs each: arm a's error 1 cm below b's on every pair both estimated; a in bounds, b not.
std::string planted_pairs() {
  std::string csv = kPairsHeader;
  for (int seed = 105; seed < 110; ++seed)
    for (int k = 0; k < 4; ++k) {
      csv += pair_line("a", seed, k, true, 2.0 + k, true);
      csv += pair_line("b", seed, k, true, 3.0 + k, false);
    }
  return csv;
}

ClaimsRegistry registry_with(const std::string& claims) {
  return parse_claims_registry("paper: \"009\"\nmethod: a\ntext: t.txt\nclaims:\n" + claims, "planted/009.yaml");
}

const char* kCentral = R"(  - id: c
    central: true
    where: "sec. 1"
    source: {line: 1, sentence: 1, digest: ""}
    claim: a beats b
    shape: paired_difference
    quantity: error a minus b
    measure: {kind: pair_value_difference, folder: f, a: a, b: b, value: trans_err_cm}
    failures: both_estimated
    criterion: {op: "<", value: 0, basis: sign, note: "no number"}
    units: "synthetic:105:110"
)";

TEST(ClaimsRegistry, SentencesDigestsAndAPlantedWrongLine) {
  const auto s = split_sentences("Fig. 4 shows it. See Sec. 3 and eq. 2 by J. Smith et al. here. Then 3 more? Yes!");
  ASSERT_EQ(s.size(), 4u) << s.at(0);
  EXPECT_EQ(s[0], "Fig. 4 shows it.");
  EXPECT_EQ(s[1], "See Sec. 3 and eq. 2 by J. Smith et al. here.");
  EXPECT_EQ(s[3], "Yes!");
  EXPECT_EQ(text_digest("  A  b\nC "), text_digest("a b c"));
  EXPECT_NE(text_digest("a b c"), text_digest("a b d"));

  const std::string dir = test::scratch_dir("papers");
  write(fs::path(dir) / "t.txt", "Title\nThe method is fast. It is also accurate.\n");
  auto r = registry_with(kCentral);
  r.claims[0].source = {2, 2, 2, text_digest("It is also accurate.")};
  EXPECT_TRUE(check_claim_sources({r}, dir).empty());
  write(fs::path(dir) / "t.txt", "Title\nThe method is fast. It is also slow.\n");  // the planted wrong line
  const auto problems = check_claim_sources({r}, dir);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("claim c"), std::string::npos) << problems[0];
}

TEST(ClaimsRegistry, MalformedEntriesAreRefusedWithTheirName) {
  EXPECT_THROW(registry_with("  - {id: x, central: true, where: w, claim: c}\n"), ConfigError);  // no source
  std::string unknown = kCentral;
  unknown.replace(unknown.find("pair_value_difference"), 21, "no_such_measure");
  const auto problems = validate_claims({registry_with(unknown)}, [](const std::string&) { return true; });
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("no_such_measure"), std::string::npos);
  const auto off_split =
      validate_claims({registry_with(kCentral)}, [](const std::string& u) { return u != "synthetic:107"; });
  ASSERT_EQ(off_split.size(), 1u);
  EXPECT_NE(off_split[0].find("synthetic:107"), std::string::npos);
  EXPECT_EQ(expand_units("synthetic:105:108"),
            (std::vector<std::string>{"synthetic:105", "synthetic:106", "synthetic:107"}));
}

TEST(ClaimsDecide, AnIntervalTouchingTheBoundIsInconclusive) {
  Criterion below{"<=", 0.5, 0, 0, 0, CriterionBasis::Published, "", "n"};
  EXPECT_EQ(decide_interval(below, {0.1, 0.4}).first, Decision::Holds);
  EXPECT_EQ(decide_interval(below, {0.1, 0.5}).first, Decision::Inconclusive);  // touches: rule I
  EXPECT_EQ(decide_interval(below, {0.5, 0.9}).first, Decision::Inconclusive);
  EXPECT_EQ(decide_interval(below, {0.51, 0.9}).first, Decision::Fails);
  Criterion band{"within", 0, -0.1, 0.1, 0, CriterionBasis::Harness, "", "n"};
  EXPECT_EQ(decide_interval(band, {-0.05, 0.05}).first, Decision::Holds);
  EXPECT_EQ(decide_interval(scaled_band(band, 0.5), {-0.07, 0.07}).first, Decision::Inconclusive);
  EXPECT_DOUBLE_EQ(scaled_band(band, 2).upper, 0.2);
  Criterion rate{">", 0.95, 0, 0, 1.0, CriterionBasis::Harness, "", "n"};
  EXPECT_DOUBLE_EQ(scaled_band(rate, 2).value, 0.9);
}

ClaimOutcome outcome(const std::string& id, bool central, Decision d, bool counted = true) {
  ClaimOutcome o;
  o.id = id;
  o.central = central;
  o.decision = d;
  o.counted = counted;
  return o;
}

TEST(ClaimsDecide, AVerdictCannotGainFromMissingData) {
  EXPECT_EQ(paper_verdict({outcome("a", true, Decision::Holds), outcome("b", true, Decision::Holds)}, false).first,
            "reproduced");
  // A central claim with no data caps the verdict, and the verdict names it.
  const auto capped =
      paper_verdict({outcome("a", true, Decision::Holds), outcome("b", true, Decision::Untestable)}, false);
  EXPECT_EQ(capped.first, "reproduced in part");
  EXPECT_NE(capped.second.find("b (untestable)"), std::string::npos);
  // Post hoc: decided, not counted, so it caps too.
  EXPECT_EQ(
      paper_verdict({outcome("a", true, Decision::Holds), outcome("b", true, Decision::Holds, false)}, false).first,
      "reproduced in part");
  EXPECT_EQ(paper_verdict({outcome("a", true, Decision::Fails), outcome("b", true, Decision::Untestable)}, false).first,
            "not reproduced");
  EXPECT_EQ(
      paper_verdict({outcome("a", true, Decision::Untestable), outcome("s", false, Decision::Holds)}, false).first,
      "not testable here");
  EXPECT_EQ(paper_verdict({outcome("a", true, Decision::Holds)}, true).first,
            "cut-down run (a quick profile), reproduced");
}

TEST(ClaimsMeasures, AFailedPairChangesNoErrorStatisticOnlyTheFailureCounts) {
  const fs::path dir = test::scratch_dir("f");
  planted_config(dir, {105, 106, 107, 108, 109});
  write(dir / "pairs.csv", planted_pairs());
  const auto reg = registry_with(kCentral);
  const auto before = measure(reg.claims[0].measure, dir.string(), reg.claims[0].units);
  // Plant a failure: arm a fails a fifth pair of seed 107, which arm b estimated.
  write(dir / "pairs.csv",
        planted_pairs() + pair_line("a", 107, 4, false, 0, false) + pair_line("b", 107, 4, true, 9, false));
  const auto after = measure(reg.claims[0].measure, dir.string(), reg.claims[0].units);
  ASSERT_EQ(before.values.size(), 5u);
  ASSERT_EQ(after.values.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(after.values[i].value, before.values[i].value) << after.values[i].unit;  // -1 cm throughout
    EXPECT_EQ(after.values[i].failed_a, after.values[i].unit == "synthetic:107" ? 1u : 0u);
  }
  EXPECT_DOUBLE_EQ(after.values[2].value, -1.0);
  ASSERT_EQ(after.failure_difference.size(), 5u);
  EXPECT_DOUBLE_EQ(after.failure_difference[2].value, 0.2);  // 1 of 5 pairs, a minus b
  // Success against failure: the same failure counts as a pair not within the bounds.
  MeasureSpec success{"pair_success_difference", "f", {{"a", {"a"}}, {"b", {"b"}}}};
  EXPECT_DOUBLE_EQ(measure(success, dir.string(), reg.claims[0].units).values[2].value, 4.0 / 5.0);
}

TEST(ClaimsMeasures, AMeasureUsesExactlyTheUnitsItsEntryLists) {
  const fs::path dir = test::scratch_dir("f");
  planted_config(dir, {104, 105, 106, 107, 108, 109});
  std::string csv = planted_pairs();
  for (int k = 0; k < 4; ++k) csv += pair_line("a", 104, k, true, 50, false) + pair_line("b", 104, k, true, 0, true);
  write(dir / "pairs.csv", csv);
  auto reg = registry_with(kCentral);
  reg.claims[0].units.push_back("synthetic:110");  // listed, never run
  const auto m = measure(reg.claims[0].measure, dir.string(), reg.claims[0].units);
  ASSERT_EQ(m.values.size(), 5u);
  for (const auto& v : m.values) EXPECT_NE(v.unit, "synthetic:104");  // in the folder, not listed: not used
  EXPECT_EQ(m.missing, (std::vector<std::string>{"synthetic:110"}));
}

TEST(ClaimsDecide, PlantedPairsDecideTheClaimAndItsFailures) {
  const fs::path root = test::scratch_dir("root");
  planted_config(root / "f", {105, 106, 107, 108, 109});
  write(root / "f" / "pairs.csv", planted_pairs());
  const auto reg = registry_with(kCentral);
  RegistrationHistory known;
  known.known = true;
  const PaperOutcome p = decide_paper(reg, root.string(), known, false);
  ASSERT_EQ(p.claims.size(), 2u);  // the claim and its failure claim
  EXPECT_EQ(p.claims[0].decision, Decision::Holds) << p.claims[0].reason;
  EXPECT_EQ(p.claims[1].id, "c__failures");
  EXPECT_EQ(p.claims[1].decision, Decision::Inconclusive);  // neither arm failed: 0 touches the bound
  EXPECT_EQ(p.verdict, "reproduced");
  // A second central claim whose folder was never run: untestable (rule M), and it caps the verdict.
  std::string two = kCentral;
  std::string missing = kCentral;
  missing.replace(missing.find("id: c"), 5, "id: d");
  missing.replace(missing.find("folder: f"), 9, "folder: g");
  const PaperOutcome capped = decide_paper(registry_with(two + missing), root.string(), known, false);
  EXPECT_EQ(capped.claims.back().decision, Decision::Untestable);
  EXPECT_EQ(capped.verdict, "reproduced in part");
  EXPECT_NE(capped.why.find("d (untestable)"), std::string::npos) << capped.why;
  EXPECT_EQ(decide_paper(registry_with(two + missing), root.string(), known, true).verdict,
            "cut-down run (a quick profile), reproduced in part");
}

/// git in `dir` with a fixed author and the given commit time.
void git(const fs::path& dir, const std::string& args, const std::string& when = "2026-12-01T00:00:00Z") {
  const std::string env =
      "GIT_AUTHOR_NAME=t GIT_AUTHOR_EMAIL=t@t GIT_COMMITTER_NAME=t GIT_COMMITTER_EMAIL=t@t "
      "GIT_AUTHOR_DATE=" +
      when + " GIT_COMMITTER_DATE=" + when + " ";
  ASSERT_EQ(run_command(env + "git -C " + shell_quoted(dir.string()) + " " + args + " >/dev/null 2>&1").status, 0)
      << args;
}

std::string meta_json(const std::string& started, int seed) {
  return "{\"started_utc\": \"" + started +
         "\", \"config\": \"datasets:\\n  - {name: s, synthetic: {seed: " + std::to_string(seed) +
         "}}\\nmethods: [{method: a}]\\n\"}";
}

TEST(ClaimsHistory, AClaimRegisteredAfterARunOnItsUnitsIsPostHoc) {
  if (run_command("git --version").status != 0) GTEST_SKIP() << "git is not installed";
  const fs::path repo = test::scratch_dir("repo");
  git(repo, "init -q");
  const std::string claim = std::string("paper: \"009\"\nmethod: a\ntext: t.txt\nclaims:\n") + kCentral;
  // Seed 105 was run on 2026-12-02, before the claim was registered on 2026-12-03; seed 106 after it.
  write(repo / "results" / "x" / "meta.json", meta_json("2026-12-02T10:00:00Z", 105));
  git(repo, "add -A");
  git(repo, "commit -q -m run", "2026-12-02T11:00:00Z");
  write(repo / "paper" / "claims" / "009.yaml", claim);
  git(repo, "add -A");
  git(repo, "commit -q -m register", "2026-12-03T00:00:00Z");
  write(repo / "results" / "y" / "meta.json", meta_json("2026-12-04T10:00:00Z", 106));
  git(repo, "add -A");
  git(repo, "commit -q -m later", "2026-12-04T11:00:00Z");
  const auto reg = load_claims_registry((repo / "paper" / "claims" / "009.yaml").string());
  const auto h = registration_history(repo.string(), (repo / "results").string(), {reg});
  ASSERT_TRUE(h.known) << h.note;
  EXPECT_EQ(h.registered_utc.at("009/c"), "2026-12-03T00:00:00Z");
  EXPECT_EQ(h.first_run.at("synthetic:105").started_utc, "2026-12-02T10:00:00Z");
  const auto late = post_hoc_units(h, reg, reg.claims[0]);
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0].substr(0, 13), "synthetic:105");
  // Changed to units no run used, the claim is registered anew (12-05) and in time; on seed 106, run on
  // 12-04, it would be post hoc again.
  std::string fresh = claim;
  fresh.replace(fresh.find("synthetic:105:110"), 17, "synthetic:107:108");
  write(repo / "paper" / "claims" / "009.yaml", fresh);
  git(repo, "add -A");
  git(repo, "commit -q -m fresh", "2026-12-05T00:00:00Z");
  const auto reg2 = load_claims_registry((repo / "paper" / "claims" / "009.yaml").string());
  const auto h2 = registration_history(repo.string(), (repo / "results").string(), {reg2});
  EXPECT_EQ(h2.registered_utc.at("009/c"), "2026-12-05T00:00:00Z");
  EXPECT_TRUE(post_hoc_units(h2, reg2, reg2.claims[0]).empty());
  auto on_106 = reg2.claims[0];
  on_106.units = {"synthetic:106"};
  EXPECT_EQ(post_hoc_units(h2, reg2, on_106).size(), 1u);
}

}  // namespace
}  // namespace rgbd
