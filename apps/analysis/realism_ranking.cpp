#include "apps/analysis/realism_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/metrics/uncertainty.hpp"

namespace rgbd {
namespace {

std::string met(bool ok) { return ok ? std::string("yes") : std::string("**no**"); }

/// "a,b,c" -> {a, b, c} (empty names dropped).
std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t end = std::min(list.find(',', start), list.size());
    if (end > start) out.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

double spearman_rho(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 3) return NAN;
  auto ranks = [](const std::vector<double>& x) {
    std::vector<size_t> idx(x.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](size_t i, size_t j) { return x[i] < x[j]; });
    std::vector<double> r(x.size());
    for (size_t i = 0; i < idx.size();) {
      size_t j = i;
      while (j + 1 < idx.size() && x[idx[j + 1]] == x[idx[i]]) ++j;
      for (size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * double(i + j) + 1.0;  // average rank of the tie
      i = j + 1;
    }
    return r;
  };
  const auto ra = ranks(a), rb = ranks(b);
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / double(ra.size());
  const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / double(rb.size());
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < ra.size(); ++i)
    sab += (ra[i] - ma) * (rb[i] - mb), saa += (ra[i] - ma) * (ra[i] - ma), sbb += (rb[i] - mb) * (rb[i] - mb);
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : NAN;
}

std::array<double, 2> spearman_interval(double rho, size_t n) {
  if (n < 5 || !std::isfinite(rho)) return {NAN, NAN};
  const double z = std::atanh(std::clamp(rho, -0.999999, 0.999999)), se = std::sqrt(1.06 / double(n - 3));
  return {std::tanh(z - 1.96 * se), std::tanh(z + 1.96 * se)};
}

LevelAgreement compare_levels(const std::vector<double>& success_a, const std::vector<double>& success_b,
                              const std::vector<double>& ate_a, const std::vector<double>& ate_b) {
  LevelAgreement out;
  const size_t n = std::min({success_a.size(), success_b.size(), ate_a.size(), ate_b.size()});
  out.methods = n;
  if (n == 0) return out;
  std::vector<double> diff(n), ratio;
  for (size_t i = 0; i < n; ++i) {
    diff[i] = success_a[i] - success_b[i];
    out.perfect_a += success_a[i] == 1.0, out.perfect_b += success_b[i] == 1.0;
    if (std::isfinite(ate_a[i]) && std::isfinite(ate_b[i]) && ate_b[i] > 0) ratio.push_back(ate_a[i] / ate_b[i]);
  }
  const auto mean = [](const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return sum / double(v.size());
  };
  const auto as_array = [](const Interval& i) { return std::array<double, 2>{i.lo, i.hi}; };
  // Methods are independent of each other: a plain (block 1) bootstrap over them, seeded.
  out.mean_success_difference = mean(diff);
  out.success_difference_interval = as_array(block_bootstrap(diff, 1, 1, mean, 2000));
  if (!ratio.empty()) {
    out.median_ate_ratio = median(ratio);
    out.ate_ratio_interval = as_array(block_bootstrap(
        ratio, 1, 1, [](const std::vector<double>& v) { return median(v); }, 2000));
  }
  return out;
}

namespace {

/// One method's success rate and ATE on the synthetic (0), the real (1) and the reference (2) role.
struct Ranked {
  std::array<double, 3> success{0, 0, 0}, ate{0, 0, 0};
  std::array<size_t, 3> runs{0, 0, 0};
};
using ByMethod = std::map<std::string, Ranked>;

/// Per method: success rate and ATE on each role, each the mean over that role's datasets (NaN: not run on
/// all of them; an ATE of a failed run is infinite and ranks last). A name ending in '*' stands for every
/// dataset that starts with the rest (synthetic_kinect* = the sequence at each of its offsets).
ByMethod aggregate_roles(const CsvTable& runs, const RankingSetting& s,
                         const std::array<std::vector<std::string>, 3>& roles) {
  const int cm = runs.column("method"), cd = runs.column("dataset"), cs = runs.column("success_rate"),
            ca = runs.column("ate_rmse_m");
  const int cr = runs.column("repeat");
  if (cm < 0 || cd < 0 || cs < 0 || ca < 0)
    throw InputError(s.runs_dir + "/runs.csv: missing method, dataset, success_rate or ate_rmse_m");
  const auto matches = [](const std::string& name, const std::string& dataset) {
    return !name.empty() && name.back() == '*' ? dataset.compare(0, name.size() - 1, name, 0, name.size() - 1) == 0
                                               : dataset == name;
  };
  ByMethod by_method;
  std::array<std::set<std::string>, 3> found;  // the datasets of runs.csv each role stands for
  for (const auto& r : runs.rows) {
    if (cr >= 0 && r[cr] != "0") continue;
    int k = -1;
    for (int role = 0; role < 3 && k < 0; ++role)
      for (const std::string& name : roles[size_t(role)])
        if (matches(name, r[cd])) k = role;
    if (k < 0) continue;
    found[size_t(k)].insert(r[cd]);
    Ranked& m = by_method[r[cm]];
    const double ate = parse_number(r[ca]);
    m.success[size_t(k)] += parse_number(r[cs]);
    m.ate[size_t(k)] += std::isfinite(ate) ? ate : INFINITY;
    m.runs[size_t(k)] += 1;
  }
  for (size_t k = 0; k < 3; ++k)
    for (const std::string& name : roles[k])
      if (name.back() != '*' && !found[k].count(name))
        throw InputError(s.runs_dir + "/runs.csv: no runs (repeat 0) on dataset '" + name + "'");
  for (auto& [name, m] : by_method)
    for (size_t k = 0; k < 3; ++k) {
      const bool all = !found[k].empty() && m.runs[k] == found[k].size();
      m.success[k] = all ? m.success[k] / double(m.runs[k]) : NAN;
      m.ate[k] = all ? m.ate[k] / double(m.runs[k]) : NAN;
    }
  return by_method;
}

bool ran(const Ranked& m, size_t a, size_t b) { return std::isfinite(m.success[a]) && std::isfinite(m.success[b]); }

/// The success rates and ATEs of the methods that ran on both roles a and b, in the same method order.
struct Paired {
  std::vector<double> sa, sb, aa, ab;
};

Paired paired(const ByMethod& by_method, size_t a, size_t b) {
  Paired p;
  for (const auto& [name, m] : by_method)
    if (ran(m, a, b))
      p.sa.push_back(m.success[a]), p.sb.push_back(m.success[b]), p.aa.push_back(m.ate[a]), p.ab.push_back(m.ate[b]);
  return p;
}

/// Rank correlation (with its interval) of the success rates and of the ATEs between roles a and b, and
/// the sentence that states them.
std::tuple<double, double, std::string> correlate(const ByMethod& by_method, size_t a, size_t b) {
  const auto [sa, sb, aa, ab] = paired(by_method, a, b);
  const double rs = spearman_rho(sa, sb), ra = spearman_rho(aa, ab);
  const auto is = spearman_interval(rs, sa.size()), ia = spearman_interval(ra, aa.size());
  return std::make_tuple(
      rs, ra,
      std::to_string(sa.size()) + " methods (95% interval, Fisher z with variance 1.06 / (n - 3)): success rate " +
          format_cell(rs, 3) + " [" + format_cell(is[0], 2) + ", " + format_cell(is[1], 2) + "], ATE " +
          format_cell(ra, 3) + " [" + format_cell(ia[0], 2) + ", " + format_cell(ia[1], 2) + "]");
}

std::string ranking_table(const ByMethod& by_method, bool with_ref) {
  std::vector<std::string> header = {"method", "success syn", "success real", "ATE syn [cm]", "ATE real [cm]"};
  if (with_ref) header.insert(header.end(), {"success ref", "ATE ref [cm]"});
  MarkdownTable t(header, "l" + std::string(header.size() - 1, 'r'));
  for (const auto& [name, m] : by_method) {
    if (!ran(m, 0, 1)) continue;
    std::vector<std::string> cells = {name, format_cell(m.success[0], 3), format_cell(m.success[1], 3),
                                      format_cell(m.ate[0] * 100, 2), format_cell(m.ate[1] * 100, 2)};
    if (with_ref) cells.insert(cells.end(), {format_cell(m.success[2], 3), format_cell(m.ate[2] * 100, 2)});
    t.row(cells);
  }
  return t.str();
}

/// The levels beside the ranks: the mean success difference and the median ATE ratio, with intervals.
std::string levels_sentence(const ByMethod& by_method) {
  const Paired p = paired(by_method, 0, 1);
  const LevelAgreement lv = compare_levels(p.sa, p.sb, p.aa, p.ab);
  const double d = lv.mean_success_difference;
  return "\nLevels beside the ranks (95% paired bootstrap over the " + std::to_string(lv.methods) +
         " methods): the synthetic success rate is " +
         (d > 0   ? "higher"
          : d < 0 ? "lower"
                  : "no different") +
         " than the real one by a mean of " + format_cell(std::abs(d), 3) + " [" +
         format_cell(lv.success_difference_interval[0], 3) + ", " + format_cell(lv.success_difference_interval[1], 3) +
         "] (synthetic minus real); " + std::to_string(lv.perfect_a) + " methods succeed on every synthetic pair, " +
         std::to_string(lv.perfect_b) + " on every real pair; the synthetic ATE is a median " +
         format_cell(lv.median_ate_ratio, 2) + " [" + format_cell(lv.ate_ratio_interval[0], 2) + ", " +
         format_cell(lv.ate_ratio_interval[1], 2) + "] times the real one.\n";
}

/// Where the synthetic rho lies against the two real datasets' own agreement; sets `ceiling` to the
/// targets table's row for scale.
std::string reference_sentence(const ByMethod& by_method, size_t with_reference, double rho_s, double rho_a,
                               std::vector<std::string>& ceiling) {
  const auto [ref_s, ref_a, ref_line] = correlate(by_method, 1, 2);
  const auto ci_s = spearman_interval(ref_s, with_reference), ci_a = spearman_interval(ref_a, with_reference);
  const auto where = [](double rho, const std::array<double, 2>& ci) {
    return rho < ci[0] ? std::string("below") : rho > ci[1] ? std::string("above") : std::string("inside");
  };
  const bool comparable =
      std::isfinite(rho_s) && std::isfinite(rho_a) && std::isfinite(ci_s[0]) && std::isfinite(ci_a[0]);
  ceiling = {"(for scale) Spearman rho between the two real datasets: success rate, ATE",
             format_cell(ref_s, 3) + ", " + format_cell(ref_a, 3), "–"};
  return "\nThe same between the two real datasets (the same sensor and room, other frames), over " + ref_line +
         ": how well two real recordings of this length agree with each other. " +
         (comparable ? "The synthetic rho lies " + where(rho_s, ci_s) + " this interval for the success rates and " +
                           where(rho_a, ci_a) + " it for the ATEs.\n"
                     : std::string("Without both intervals (fewer than 5 methods, or a constant ranking) the "
                                   "synthetic rho is not placed against them.\n"));
}

}  // namespace

RankingSection rank_methods(const RankingSetting& s) {
  RankingSection out;
  const CsvTable runs = read_csv((std::filesystem::path(s.runs_dir) / "runs.csv").string());
  const std::array<std::vector<std::string>, 3> roles = {split_names(s.synthetic_name), split_names(s.real_name),
                                                         split_names(s.reference_name)};
  const ByMethod by_method = aggregate_roles(runs, s, roles);
  const bool with_ref = !roles[2].empty();
  size_t both = 0, with_reference = 0;
  for (const auto& [name, m] : by_method) both += ran(m, 0, 1), with_reference += ran(m, 1, 2);
  const auto none_found = [&](const std::string& what, size_t n) {
    const int cd = runs.column("dataset");
    std::set<std::string> names;
    for (const auto& r : runs.rows) names.insert(r[cd]);
    std::string listed;
    for (const auto& name : names) listed += (listed.empty() ? "" : ", ") + name;
    return InputError(s.runs_dir + "/runs.csv: " + std::to_string(n) + " method(s) ran on both " + what +
                      " (a ranking needs 3); its datasets are: " + listed);
  };
  if (both < 3) throw none_found("'" + s.synthetic_name + "' and '" + s.real_name + "'", both);
  if (with_ref && with_reference < 3)
    throw none_found("'" + s.real_name + "' and '" + s.reference_name + "'", with_reference);
  out.markdown +=
      "\n## Ranking of methods\n\nFrom " + s.runs_dir + "/runs.csv: datasets `" + s.synthetic_name + "` (syn), `" +
      s.real_name + "` (real)" + (with_ref ? ", `" + s.reference_name + "` (ref)" : std::string()) +
      " (repeat 0; where a role names several datasets, each figure is the mean over them). A run without an ATE "
      "ranks last.\n\n" +
      ranking_table(by_method, with_ref);
  const auto [rho_s, rho_a, syn_line] = correlate(by_method, 0, 1);
  std::vector<std::string> ceiling;
  out.markdown += "\nSpearman's rho, synthetic against real, over " + syn_line + ".\n";
  out.markdown += levels_sentence(by_method);
  if (with_ref) out.markdown += reference_sentence(by_method, with_reference, rho_s, rho_a, ceiling);
  out.target_rows.push_back(
      {"Spearman rho of the success-rate rankings >= 0.8", format_cell(rho_s, 3), met(rho_s >= 0.8)});
  out.target_rows.push_back({"Spearman rho of the ATE rankings >= 0.8", format_cell(rho_a, 3), met(rho_a >= 0.8)});
  if (!ceiling.empty()) out.target_rows.push_back(ceiling);
  if (auto it = by_method.find("sift_fpfh_icp"); it != by_method.end())
    out.target_rows.push_back({"sift_fpfh_icp success >= 70% on the synthetic sequence",
                               format_cell(100 * it->second.success[0], 1) + "%", met(it->second.success[0] >= 0.7)});
  return out;
}

}  // namespace rgbd
