#include "harness/report/claims_registry.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "harness/core/error.hpp"
#include "harness/report/claims_measures.hpp"
#include "harness/results/yaml_fields.hpp"

namespace rgbd {

namespace claims_registry_detail {

namespace yf = yaml_fields;

const std::vector<std::pair<std::string, CriterionBasis>>& bases() {
  static const std::vector<std::pair<std::string, CriterionBasis>> b = {{"sign", CriterionBasis::Sign},
                                                                        {"published", CriterionBasis::Published},
                                                                        {"harness", CriterionBasis::Harness},
                                                                        {"zero", CriterionBasis::Zero}};
  return b;
}

const std::vector<std::pair<std::string, FailureRule>>& failure_rules() {
  static const std::vector<std::pair<std::string, FailureRule>> f = {
      {"timed", FailureRule::Timed},
      {"not_in_bounds", FailureRule::NotInBounds},
      {"both_estimated", FailureRule::BothEstimated},
      {"chained", FailureRule::Chained},
      {"unmeasured_leave", FailureRule::UnmeasuredLeave}};
  return f;
}

template <class E>
E named(const std::vector<std::pair<std::string, E>>& names, const std::string& word, const std::string& where) {
  std::string list;
  for (const auto& [n, e] : names) {
    if (n == word) return e;
    list += (list.empty() ? "" : ", ") + n;
  }
  throw ConfigError(where + ": '" + word + "' is not one of " + list);
}

template <class E>
const char* name_of(const std::vector<std::pair<std::string, E>>& names, E e) {
  for (const auto& [n, v] : names)
    if (v == e) return n.c_str();
  return "?";
}

ClaimSource parse_source(const YAML::Node& node, const std::string& where) {
  yf::check_keys(node, where + ".source", {"line", "last_line", "sentence", "digest"});
  ClaimSource s;
  s.line = yf::get<int>(node, "line", where, 0);
  s.last_line = yf::get<int>(node, "last_line", where, s.line);
  s.sentence = yf::get<int>(node, "sentence", where, 0);
  s.digest = yf::get<std::string>(node, "digest", where, "");
  if (s.line < 1 || s.last_line < s.line) throw ConfigError(where + ".source: needs line >= 1 (and last_line >= line)");
  if (s.sentence != 0 && s.last_line != s.line) throw ConfigError(where + ".source: a sentence is of one line");
  return s;
}

Criterion parse_criterion(const YAML::Node& node, const std::string& where) {
  yf::check_keys(node, where, {"op", "value", "lower", "upper", "reference", "basis", "unit", "note"});
  Criterion c;
  c.op = yf::get<std::string>(node, "op", where, "");
  static const std::set<std::string> ops = {"<", "<=", ">", ">=", "within"};
  if (!ops.count(c.op)) throw ConfigError(where + ": op must be one of <, <=, >, >=, within");
  c.basis = named(bases(), yf::get<std::string>(node, "basis", where, ""), where + ".basis");
  if (c.op == "within") {
    if (!node["lower"] || !node["upper"]) throw ConfigError(where + ": 'within' needs lower and upper");
    c.lower = node["lower"].as<double>();
    c.upper = node["upper"].as<double>();
    c.reference = yf::get<double>(node, "reference", where, 0.5 * (c.lower + c.upper));
  } else {
    if (!node["value"]) throw ConfigError(where + ": needs a value");
    c.value = node["value"].as<double>();
    c.reference = yf::get<double>(node, "reference", where, 0.0);
  }
  c.unit = yf::get<std::string>(node, "unit", where, "");
  c.note = yf::get<std::string>(node, "note", where, "");
  if (c.note.empty()) throw ConfigError(where + ": needs a note saying what the number rests on");
  return c;
}

MeasureSpec parse_measure(const YAML::Node& node, const std::string& where) {
  if (!node.IsMap()) throw ConfigError(where + ": expected a mapping");
  MeasureSpec m;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    std::vector<std::string> words;
    if (kv.second.IsSequence())
      for (const auto& w : kv.second) words.push_back(w.as<std::string>());
    else
      words.push_back(kv.second.as<std::string>());
    if (key == "kind")
      m.kind = words.at(0);
    else if (key == "folder")
      m.folder = words.at(0);
    else
      m.params[key] = words;
  }
  if (m.kind.empty() || m.folder.empty()) throw ConfigError(where + ": needs a kind and a folder");
  return m;
}

std::vector<std::string> parse_units(const YAML::Node& node, const std::string& where) {
  std::vector<std::string> out;
  auto add = [&](const std::string& spec) {
    for (auto& u : expand_units(spec)) out.push_back(u);
  };
  if (node.IsSequence())
    for (const auto& u : node) add(u.as<std::string>());
  else if (node.IsScalar())
    add(node.as<std::string>());
  else
    throw ConfigError(where + ": units must be a list or a range such as synthetic:105:115");
  std::set<std::string> seen;
  for (const auto& u : out)
    if (!seen.insert(u).second) throw ConfigError(where + ": unit " + u + " listed twice");
  return out;
}

std::string fixed(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string content_digest(const Claim& c) {
  std::ostringstream s;
  s << c.id << '|' << c.central << '|' << c.untestable << '|' << c.shape << '|' << c.measure.kind << '|'
    << c.measure.folder;
  for (const auto& [k, v] : c.measure.params) {
    s << '|' << k;
    for (const auto& w : v) s << ',' << w;
  }
  const auto& k = c.criterion;
  s << '|' << failure_rule_name(c.failures) << '|' << k.op << '|' << fixed(k.value) << '|' << fixed(k.lower) << '|'
    << fixed(k.upper) << '|' << fixed(k.reference) << '|' << basis_name(k.basis);
  for (const auto& u : c.units) s << '|' << u;
  return text_digest(s.str());
}

Claim parse_claim(const YAML::Node& node, const std::string& where_file) {
  const std::string id = yf::get<std::string>(node, "id", where_file, "?");
  const std::string where = where_file + ": claim " + id;
  yf::check_keys(node, where,
                 {"id", "central", "where", "source", "claim", "quantity", "untestable", "shape", "measure", "failures",
                  "criterion", "units", "protocol"});
  Claim c;
  c.id = id;
  c.central = yf::get<bool>(node, "central", where, false);
  c.where = yf::get<std::string>(node, "where", where, "");
  c.claim = yf::get<std::string>(node, "claim", where, "");
  if (c.where.empty() || c.claim.empty() || !node["central"])
    throw ConfigError(where + ": needs where, claim, central");
  if (!node["source"]) throw ConfigError(where + ": needs a source (line and sentence of the paper's text)");
  c.source = parse_source(node["source"], where);
  c.untestable = yf::get<std::string>(node, "untestable", where, "");
  if (!c.untestable.empty()) {
    c.content_digest = content_digest(c);
    return c;
  }
  for (const char* key : {"quantity", "shape", "measure", "failures", "criterion", "units"})
    if (!node[key]) throw ConfigError(where + ": needs '" + key + "' (or say why it is untestable)");
  c.quantity = node["quantity"].as<std::string>();
  c.shape = node["shape"].as<std::string>();
  const auto& shapes = claim_shapes();
  if (std::find(shapes.begin(), shapes.end(), c.shape) == shapes.end())
    throw ConfigError(where + ": shape '" + c.shape + "' is not one the coverage simulation covers");
  c.measure = parse_measure(node["measure"], where + ".measure");
  c.failures = named(failure_rules(), node["failures"].as<std::string>(), where + ".failures");
  c.criterion = parse_criterion(node["criterion"], where + ".criterion");
  c.units = parse_units(node["units"], where + ".units");
  if (node["protocol"])
    for (const auto& f : node["protocol"]) c.protocol.push_back(f.as<std::string>());
  c.content_digest = content_digest(c);
  return c;
}

}  // namespace claims_registry_detail

const std::string& MeasureSpec::param(const std::string& key) const {
  using namespace claims_registry_detail;
  const auto it = params.find(key);
  if (it == params.end() || it->second.empty()) throw ConfigError("measure " + kind + ": needs '" + key + "'");
  return it->second.front();
}

const std::vector<std::string>& claim_shapes() {
  using namespace claims_registry_detail;
  static const std::vector<std::string> s = {"mean",       "paired_difference", "rate", "rate_difference",
                                             "count_rate", "timing_ratio"};
  return s;
}

const char* basis_name(CriterionBasis b) { return claims_registry_detail::name_of(claims_registry_detail::bases(), b); }
const char* failure_rule_name(FailureRule f) {
  return claims_registry_detail::name_of(claims_registry_detail::failure_rules(), f);
}

const char* failure_rule_text(FailureRule f) {
  using namespace claims_registry_detail;
  switch (f) {
    case FailureRule::Timed:
      return "a timing: every pair is timed, estimated or not";
    case FailureRule::NotInBounds:
      return "a pair the method did not estimate counts as not within the success bounds";
    case FailureRule::BothEstimated:
      return "values on the pairs both arms estimated; each arm's failures are counted beside, and their difference "
             "is decided as a claim of its own";
    case FailureRule::Chained:
      return "a trajectory statistic: a failed pair is chained as no motion, by the statistic's definition";
    case FailureRule::UnmeasuredLeave:
      return "an item without a measurement leaves the denominator and is counted";
  }
  return "?";
}

std::vector<std::string> expand_units(const std::string& spec) {
  using namespace claims_registry_detail;
  const std::string prefix = "synthetic:";
  if (spec.rfind(prefix, 0) == 0 && std::count(spec.begin(), spec.end(), ':') == 2) {
    const auto rest = spec.substr(prefix.size());
    const auto colon = rest.find(':');
    const unsigned long from = std::stoul(rest.substr(0, colon)), to = std::stoul(rest.substr(colon + 1));
    if (to <= from) throw ConfigError("units " + spec + ": an empty range");
    std::vector<std::string> out;
    for (unsigned long s = from; s < to; ++s) out.push_back(prefix + std::to_string(s));
    return out;
  }
  return {spec};
}

ClaimsRegistry parse_claims_registry(const std::string& yaml_text, const std::string& path) {
  using namespace claims_registry_detail;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not YAML (" + e.what() + ")");
  }
  yf::check_keys(root, path, {"paper", "method", "text", "claims"});
  ClaimsRegistry r;
  r.path = path;
  r.paper = yf::get<std::string>(root, "paper", path, "");
  r.method = yf::get<std::string>(root, "method", path, "");
  r.text = yf::get<std::string>(root, "text", path, "");
  if (r.paper.empty() || r.method.empty() || r.text.empty() || !root["claims"].IsSequence())
    throw ConfigError(path + ": needs paper, method, text (the paper's file) and a list of claims");
  std::set<std::string> ids;
  for (const auto& node : root["claims"]) {
    r.claims.push_back(parse_claim(node, path));
    if (!ids.insert(r.claims.back().id).second) throw ConfigError(path + ": claim " + r.claims.back().id + " twice");
  }
  return r;
}

ClaimsRegistry load_claims_registry(const std::string& path) {
  using namespace claims_registry_detail;
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the claims registry");
  std::stringstream text;
  text << in.rdbuf();
  return parse_claims_registry(text.str(), path);
}

std::vector<ClaimsRegistry> load_claims_registries(const std::string& dir) {
  using namespace claims_registry_detail;
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw InputError(dir + ": no claims registry folder");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<ClaimsRegistry> out;
  for (const auto& f : files) out.push_back(load_claims_registry(f));
  return out;
}

std::vector<std::string> validate_claims(const std::vector<ClaimsRegistry>& registries,
                                         bool (*on_test_split)(const std::string& unit)) {
  using namespace claims_registry_detail;
  std::vector<std::string> problems;
  for (const auto& r : registries) {
    if (std::none_of(r.claims.begin(), r.claims.end(), [](const Claim& c) { return c.central; }))
      problems.push_back(r.path + ": no central claim");
    for (const auto& c : r.claims) {
      const std::string where = r.path + ": claim " + c.id;
      if (!c.untestable.empty()) continue;
      for (const auto& p : measure_problems(c.measure)) problems.push_back(where + ": " + p);
      for (const auto& u : c.units)
        if (!on_test_split(u))
          problems.push_back(where + ": unit " + u + " is not on the test split (experiments/splits.yaml)");
      if (c.units.empty()) problems.push_back(where + ": no units");
    }
  }
  return problems;
}

// --- Sources -----------------------------------------------------------------------------------------------

std::vector<std::string> split_sentences(const std::string& p) {
  using namespace claims_registry_detail;
  static const std::set<std::string> abbreviations = {"fig", "figs", "eq", "eqs", "sec", "al",  "i.e",
                                                      "e.g", "no",   "vs", "etc", "ref", "refs"};
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t i = 0; i + 2 < p.size(); ++i) {
    const char c = p[i];
    if ((c != '.' && c != '?' && c != '!') || p[i + 1] != ' ') continue;
    const unsigned char next = static_cast<unsigned char>(p[i + 2]);
    if (!(std::isupper(next) || std::isdigit(next) || next == '(' || next == '[')) continue;
    size_t w = i;
    while (w > start && p[w - 1] != ' ') --w;
    std::string word = p.substr(w, i - w);
    std::transform(word.begin(), word.end(), word.begin(), [](unsigned char ch) { return std::tolower(ch); });
    if (c == '.' &&
        (abbreviations.count(word) || (word.size() == 1 && std::isalpha(static_cast<unsigned char>(word[0])))))
      continue;
    out.push_back(p.substr(start, i + 1 - start));
    start = i + 2;
  }
  if (start < p.size()) out.push_back(p.substr(start));
  return out;
}

std::string normalise_text(const std::string& text) {
  using namespace claims_registry_detail;
  std::string out;
  bool space = false;
  for (unsigned char ch : text) {
    if (std::isspace(ch)) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += char(std::tolower(ch));
  }
  return out;
}

std::string text_digest(const std::string& text) {
  using namespace claims_registry_detail;
  uint64_t h = 14695981039346656037ull;  // FNV-1a 64: offset basis and prime
  for (unsigned char ch : normalise_text(text)) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string source_text(const ClaimSource& s) {
  if (s.last_line != s.line) return "lines " + std::to_string(s.line) + "-" + std::to_string(s.last_line);
  return "line " + std::to_string(s.line) + (s.sentence ? ", sentence " + std::to_string(s.sentence) : "");
}

std::string cited_text(const std::vector<std::string>& lines, const ClaimSource& s, const std::string& where) {
  using namespace claims_registry_detail;
  if (s.line < 1 || size_t(s.last_line) > lines.size())
    throw InputError(where + ": line " + std::to_string(s.line) + " is past the text's " +
                     std::to_string(lines.size()));
  if (s.sentence == 0) {
    std::string text;
    for (int l = s.line; l <= s.last_line; ++l) text += lines[size_t(l - 1)] + "\n";
    return text;
  }
  const auto sentences = split_sentences(lines[size_t(s.line - 1)]);
  if (size_t(s.sentence) > sentences.size())
    throw InputError(where + ": line " + std::to_string(s.line) + " has " + std::to_string(sentences.size()) +
                     " sentences, not " + std::to_string(s.sentence));
  return sentences[size_t(s.sentence - 1)];
}

std::vector<std::string> check_claim_sources(const std::vector<ClaimsRegistry>& registries,
                                             const std::string& papers_dir) {
  using namespace claims_registry_detail;
  std::vector<std::string> problems;
  for (const auto& r : registries) {
    const auto path = std::filesystem::path(papers_dir) / r.text;
    std::ifstream in(path);
    if (!in) {
      problems.push_back(r.path + ": cannot read the paper's text " + path.string());
      continue;
    }
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    for (const auto& c : r.claims) {
      const std::string where = r.path + ": claim " + c.id;
      try {
        const std::string found = text_digest(cited_text(lines, c.source, where));
        if (found != c.source.digest)
          problems.push_back(where + ": the source (" + source_text(c.source) + ") has digest " + found +
                             ", the registry says " + (c.source.digest.empty() ? "none" : c.source.digest));
      } catch (const InputError& e) {
        problems.push_back(e.what());
      }
    }
  }
  return problems;
}

}  // namespace rgbd
