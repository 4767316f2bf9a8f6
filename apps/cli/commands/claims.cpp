// rgbd-bench claims: the registered claims of the five papers decided on the results folders
// (docs/claims.md), or, with --check, the registry validated and its sources checked against the papers.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "apps/cli/command.hpp"
#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/report/claims_report.hpp"
#include "harness/results/splits.hpp"

namespace rgbd::cli {

namespace {

struct ClaimsOptions {
  std::string results = "results", registry = "paper/claims", papers = "../shared/papers", output;
  bool check = false, cut_down = false;
};

bool on_test_split(const std::string& unit) { return unit_on_test_split(unit); }

int check_registry(const ClaimsOptions& o) {
  const auto registries = load_claims_registries(o.registry);
  auto problems = validate_claims(registries, on_test_split);
  size_t claims = 0;
  for (const auto& r : registries) claims += r.claims.size();
  const bool papers = std::filesystem::is_directory(o.papers);
  if (papers) {
    for (auto& p : check_claim_sources(registries, o.papers)) problems.push_back(std::move(p));
  } else if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true") {
    problems.push_back(o.papers + ": not a folder, and CI=true needs the papers' texts to check the sources");
  } else {
    std::cout << "SKIPPED the sources: " << o.papers << " is not a folder (the papers' texts are not here)\n";
  }
  for (const auto& p : problems) std::cout << p << "\n";
  std::cout << registries.size() << " registries, " << claims << " claims, " << problems.size() << " problems"
            << (papers ? ", every source checked against " + o.papers : "") << "\n";
  return problems.empty() ? int(kOk) : int(kInputOrConfig);
}

int decide(const ClaimsOptions& o) {
  const auto registries = load_claims_registries(o.registry);
  for (const auto& p : validate_claims(registries, on_test_split)) throw ConfigError(p);
  const RegistrationHistory history = registration_history(o.registry, o.results, registries);
  if (!history.known) std::cerr << "warning: " << history.note << "; no claim is counted\n";
  std::vector<PaperOutcome> papers;
  std::vector<std::vector<Finding>> findings;
  for (const auto& r : registries) {
    papers.push_back(decide_paper(r, o.results, history, o.cut_down));
    findings.push_back(protocol_findings(r, o.results));
  }
  const std::filesystem::path out =
      o.output.empty() ? std::filesystem::path(o.results) / "claims" : std::filesystem::path(o.output);
  std::filesystem::create_directories(out);
  for (size_t i = 0; i < papers.size(); ++i) {
    const std::string& n = registries[i].paper;
    write_file_atomic((out / ("claims_" + n + ".md")).string(), claims_markdown(papers[i]));
    write_file_atomic((out / ("findings_" + n + ".md")).string(), findings_markdown(findings[i]));
    std::cout << "paper " << n << ": " << papers[i].verdict << " (" << papers[i].why << ")\n";
  }
  write_file_atomic((out / "claims.json").string(), claims_json(papers, findings).dump(1) + "\n");
  std::cout << "wrote " << (out / "claims.json").string() << " and the claims and findings of each paper\n";
  return int(kOk);
}

}  // namespace

Command add_claims(CLI::App& app, Context&) {
  auto o = std::make_shared<ClaimsOptions>();
  auto* c = app.add_subcommand("claims",
                               "decide the registered claims of the papers (paper/claims/*.yaml) on the "
                               "results folders, or --check the registry");
  c->add_option("results", o->results, "the results root holding the claims' folders (default: results)");
  c->add_option("--registry", o->registry, "the registry folder (default: paper/claims)");
  c->add_option("--papers", o->papers, "the papers' texts, for --check (default: ../shared/papers)");
  c->add_option("--output", o->output, "where the tables go (default: RESULTS/claims)");
  c->add_flag("--check", o->check, "validate the registry and check every source's digest against the papers");
  c->add_flag("--cut-down", o->cut_down, "the folders come from a quick profile: every verdict says so");
  return {c, [o] { return o->check ? check_registry(*o) : decide(*o); }};
}

}  // namespace rgbd::cli
