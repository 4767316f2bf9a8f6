#include "apps/analysis/realism_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>

#include "apps/analysis/realism_ranking.hpp"
#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/metrics/stats.hpp"

namespace rgbd {
namespace {

bool name_matches(const std::string& name, const std::string& list) {
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty() && item.back() == '*' ? name.rfind(item.substr(0, item.size() - 1), 0) == 0 : name == item)
      return true;
  }
  return false;
}

/// pairs.csv, or its gzipped copy (committed realism folders keep only that).
CsvTable read_pairs(const std::string& runs_dir) {
  return read_csv_or_gz((std::filesystem::path(runs_dir) / "pairs.csv").string());
}

int need(const CsvTable& t, const char* column, const std::string& where) {
  const int c = t.column(column);
  if (c < 0) throw InputError(where + ": no column '" + column + "'");
  return c;
}

/// The median of the multiset in which each (value, block) of `sorted` (ascending) appears weight[block]
/// times: numpy's rule (the middle one, or the mean of the two middle ones), in one pass.
double median_weighted(const std::vector<std::pair<double, int>>& sorted, const std::vector<int>& weight) {
  long total = 0;
  for (const auto& [v, b] : sorted) total += weight[size_t(b)];
  if (total == 0) return NAN;
  const long lo = (total - 1) / 2, hi = total / 2;  // 0-based ranks of the middle element(s)
  long seen = 0;
  double at_lo = NAN;
  for (const auto& [v, b] : sorted) {
    seen += weight[size_t(b)];
    if (std::isnan(at_lo) && seen > lo) at_lo = v;
    if (seen > hi) return 0.5 * (at_lo + v);
  }
  return at_lo;
}

const std::vector<std::pair<double, int>>& sorted_values(const SequenceSample& s, size_t method, bool rotation) {
  auto& cache = rotation ? s.sorted_rot : s.sorted_trans;
  if (cache.size() != s.pairs.size()) {
    cache.assign(s.pairs.size(), {});
    for (size_t m = 0; m < s.pairs.size(); ++m) {
      for (const auto& p : s.pairs[m]) cache[m].emplace_back(rotation ? p.rot_deg : p.trans_cm, p.block);
      std::sort(cache[m].begin(), cache[m].end());
    }
  }
  return cache[method];
}

Interval percentile(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.size() < 20) return {NAN, NAN};
  return {quantile(v, 0.025), quantile(v, 0.975)};
}

std::string cell(const AgreementValue& a) {
  return format_cell(a.value, 3) + " [" + format_cell(a.interval.lo, 3) + ", " + format_cell(a.interval.hi, 3) + "]";
}

std::vector<double> ranks_of(const std::vector<double>& x) {
  std::vector<double> r(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    double less = 0, equal = 0;
    for (size_t j = 0; j < x.size(); ++j) less += x[j] < x[i], equal += x[j] == x[i];
    r[i] = less + (equal + 1) / 2;
  }
  return r;
}

}  // namespace

double kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n != b.size() || n < 2) return NAN;
  double concordant = 0, discordant = 0, ties_a = 0, ties_b = 0, pairs = 0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const double da = a[i] - a[j], db = b[i] - b[j];
      pairs += 1;
      if (da == 0) ties_a += 1;
      if (db == 0) ties_b += 1;
      if (da * db > 0)
        concordant += 1;
      else if (da * db < 0)
        discordant += 1;
    }
  const double denominator = std::sqrt((pairs - ties_a) * (pairs - ties_b));
  return denominator > 0 ? (concordant - discordant) / denominator : NAN;
}

const char* statistic_name(AgreementStatistic s) {
  switch (s) {
    case AgreementStatistic::MedianRotation:
      return "median per-pair rotation error";
    case AgreementStatistic::MedianTranslation:
      return "median per-pair translation error";
    case AgreementStatistic::Success:
      return "success at the bounds";
  }
  return "?";
}

std::vector<double> per_method(const SequenceSample& s, AgreementStatistic stat, const std::vector<int>& weight) {
  std::vector<double> out;
  for (size_t m = 0; m < s.pairs.size(); ++m) {
    if (stat == AgreementStatistic::Success) {
      double ok = 0, n = 0;
      for (const auto& p : s.pairs[m]) ok += p.success * weight[size_t(p.block)], n += weight[size_t(p.block)];
      out.push_back(n > 0 ? -ok / n : NAN);
    } else {
      out.push_back(median_weighted(sorted_values(s, m, stat == AgreementStatistic::MedianRotation), weight));
    }
  }
  return out;
}

const char* decision_text(AgreementDecision d) {
  switch (d) {
    case AgreementDecision::Underpowered:
      return "underpowered";
    case AgreementDecision::Indistinguishable:
      return "indistinguishable from a second real recording";
    case AgreementDecision::Worse:
      return "worse than a second real recording";
    case AgreementDecision::Inconclusive:
      return "inconclusive";
  }
  return "?";
}

AgreementDecision decide(const AgreementValue& real_real, const AgreementValue& difference, const AgreementSetting& s) {
  const double width = real_real.interval.hi - real_real.interval.lo;
  if (!(real_real.value >= s.reference_min) || !(width <= s.reference_max_width))
    return AgreementDecision::Underpowered;
  if (difference.interval.lo > s.margin) return AgreementDecision::Indistinguishable;
  if (difference.interval.hi < s.margin) return AgreementDecision::Worse;
  return AgreementDecision::Inconclusive;
}

std::vector<StatisticAgreement> agreements(const SequenceSample& S, const SequenceSample& S2, const SequenceSample& R1,
                                           const SequenceSample& R2, const AgreementSetting& setting) {
  const bool has_s2 = !S2.pairs.empty();
  using Corr = double (*)(const std::vector<double>&, const std::vector<double>&);
  const Corr corr[2] = {&kendall_tau_b, &spearman_rho};
  // [correlation][quantity]: quantity 0 syn-real, 1 real-real, 2 difference, 3 syn-syn.
  auto compute = [&](const std::vector<int>& ws, const std::vector<int>& ws2, const std::vector<int>& w1,
                     const std::vector<int>& w2, AgreementStatistic stat) {
    const auto s = per_method(S, stat, ws), r1 = per_method(R1, stat, w1), r2 = per_method(R2, stat, w2);
    const auto s2 = has_s2 ? per_method(S2, stat, ws2) : std::vector<double>{};
    std::array<std::array<double, 4>, 2> out{};
    for (int c = 0; c < 2; ++c) {
      const double sr = 0.5 * (corr[c](s, r1) + corr[c](s, r2)), rr = corr[c](r1, r2);
      out[size_t(c)] = {sr, rr, sr - rr, has_s2 ? corr[c](s, s2) : NAN};
    }
    return out;
  };
  auto ones = [](const SequenceSample& x) { return std::vector<int>(size_t(std::max(x.blocks, 1)), 1); };
  std::mt19937_64 rng(setting.seed);
  auto resample = [&](const SequenceSample& x) {
    std::vector<int> w(size_t(std::max(x.blocks, 1)), 0);
    std::uniform_int_distribution<int> pick(0, std::max(x.blocks, 1) - 1);
    for (int i = 0; i < x.blocks; ++i) ++w[size_t(pick(rng))];
    return w;
  };
  std::vector<StatisticAgreement> out;
  std::vector<std::array<std::array<std::vector<double>, 4>, 2>> draws(std::size(kAgreementStatistics));
  for (int r = 0; r < setting.resamples; ++r) {
    const auto ws = resample(S), ws2 = has_s2 ? resample(S2) : ones(S2), w1 = resample(R1), w2 = resample(R2);
    for (size_t k = 0; k < std::size(kAgreementStatistics); ++k) {
      const auto v = compute(ws, ws2, w1, w2, kAgreementStatistics[k]);
      for (int c = 0; c < 2; ++c)
        for (int q = 0; q < 4; ++q) draws[k][size_t(c)][size_t(q)].push_back(v[size_t(c)][size_t(q)]);
    }
  }
  for (size_t k = 0; k < std::size(kAgreementStatistics); ++k) {
    StatisticAgreement a;
    a.statistic = kAgreementStatistics[k];
    const auto points = compute(ones(S), ones(S2), ones(R1), ones(R2), a.statistic);
    for (int c = 0; c < 2; ++c) {
      const auto& point = points[size_t(c)];
      std::array<AgreementValue*, 4> q = {&a.synthetic_real[size_t(c)], &a.real_real[size_t(c)],
                                          &a.difference[size_t(c)], &a.synthetic_synthetic[size_t(c)]};
      for (int i = 0; i < 4; ++i)
        q[size_t(i)]->value = point[size_t(i)], q[size_t(i)]->interval = percentile(draws[k][size_t(c)][size_t(i)]);
    }
    out.push_back(a);
  }
  return out;
}

std::vector<std::string> datasets_matching(const std::string& runs_dir, const std::string& names) {
  const CsvTable t = read_pairs(runs_dir);
  const int c_dataset = need(t, "dataset", runs_dir);
  std::vector<std::string> out;
  for (const auto& row : t.rows)
    if (name_matches(row[size_t(c_dataset)], names) &&
        std::find(out.begin(), out.end(), row[size_t(c_dataset)]) == out.end())
      out.push_back(row[size_t(c_dataset)]);
  return out;
}

std::vector<std::string> common_methods(const std::string& runs_dir, const std::vector<std::string>& name_lists) {
  const CsvTable t = read_pairs(runs_dir);
  const int c_method = need(t, "method", runs_dir), c_dataset = need(t, "dataset", runs_dir);
  std::vector<std::string> order;
  std::map<std::string, std::vector<bool>> seen;
  for (const auto& row : t.rows) {
    auto& s = seen[row[size_t(c_method)]];
    if (s.empty()) order.push_back(row[size_t(c_method)]), s.assign(name_lists.size(), false);
    for (size_t i = 0; i < name_lists.size(); ++i)
      if (!name_lists[i].empty() && name_matches(row[size_t(c_dataset)], name_lists[i])) s[i] = true;
  }
  std::vector<std::string> out;
  for (const auto& m : order) {
    bool all = true;
    for (size_t i = 0; i < name_lists.size(); ++i) all = all && (name_lists[i].empty() || seen[m][i]);
    if (all) out.push_back(m);
  }
  return out;
}

SequenceSample read_sequence_sample(const std::string& runs_dir, const std::string& names,
                                    const std::vector<std::string>& methods, double block_s) {
  const CsvTable t = read_pairs(runs_dir);
  const int c_method = need(t, "method", runs_dir), c_dataset = need(t, "dataset", runs_dir),
            c_repeat = need(t, "repeat", runs_dir), c_stamp = need(t, "target_stamp", runs_dir),
            c_rot = need(t, "rot_err_deg", runs_dir), c_trans = need(t, "trans_err_cm", runs_dir),
            c_ok = need(t, "gt_ok", runs_dir);
  SequenceSample s;
  s.name = names;
  s.pairs.resize(methods.size());
  double t0 = INFINITY;
  for (const auto& row : t.rows)
    if (name_matches(row[size_t(c_dataset)], names)) t0 = std::min(t0, parse_number(row[size_t(c_stamp)]));
  for (const auto& row : t.rows) {
    if (!name_matches(row[size_t(c_dataset)], names) || row[size_t(c_repeat)] != "0") continue;
    const auto m = std::find(methods.begin(), methods.end(), row[size_t(c_method)]);
    const double rot = parse_number(row[size_t(c_rot)]), trans = parse_number(row[size_t(c_trans)]);
    if (m == methods.end() || !std::isfinite(rot) || !std::isfinite(trans)) continue;  // no ground truth for the pair
    SequenceSample::Pair p;
    p.block = int(std::floor((parse_number(row[size_t(c_stamp)]) - t0) / block_s));
    p.rot_deg = rot, p.trans_cm = trans, p.success = row[size_t(c_ok)] == "1";
    s.blocks = std::max(s.blocks, p.block + 1);
    s.pairs[size_t(m - methods.begin())].push_back(p);
  }
  for (size_t i = 0; i < methods.size(); ++i)
    if (s.pairs[i].empty())
      throw InputError(runs_dir + ": method '" + methods[i] + "' has no pairs on '" + names + "'");
  return s;
}

std::string agreement_report(const AgreementInputs& in, const AgreementSetting& setting) {
  const auto methods = common_methods(in.runs_dir, {in.synthetic, in.synthetic_repeat, in.real_a, in.real_b});
  if (methods.size() < 3) throw InputError(in.runs_dir + ": fewer than 3 methods ran on every sequence");
  const SequenceSample S = read_sequence_sample(in.runs_dir, in.synthetic, methods, setting.block_s);
  const SequenceSample S2 = in.synthetic_repeat.empty()
                                ? SequenceSample{}
                                : read_sequence_sample(in.runs_dir, in.synthetic_repeat, methods, setting.block_s);
  const SequenceSample R1 = read_sequence_sample(in.runs_dir, in.real_a, methods, setting.block_s);
  const SequenceSample R2 = read_sequence_sample(in.runs_dir, in.real_b, methods, setting.block_s);
  const auto all = agreements(S, S2, R1, R2, setting);
  std::ostringstream md;
  md << "## Ranking agreement (the declared statistic: docs/realism-agreement.md)\n\n"
     << methods.size() << " methods; sequences: synthetic S = `" << in.synthetic << "` (" << S.blocks << " blocks)"
     << (in.synthetic_repeat.empty()
             ? ""
             : ", its second seed S2 = `" + in.synthetic_repeat + "` (" + std::to_string(S2.blocks) + " blocks)")
     << ", real R1 = `" << in.real_a << "` (" << R1.blocks << " blocks), real R2 = `" << in.real_b << "` (" << R2.blocks
     << " blocks). Blocks of " << format_fixed(setting.block_s, 1)
     << " s of target time; 95% percentile intervals of a joint "
     << "moving-block bootstrap over the pairs (" << setting.resamples << " resamples, seed " << setting.seed
     << ").\n\n";
  MarkdownTable agreement({"statistic", "correlation", "synthetic-vs-real (S with R1, R2)", "real-vs-real (R1, R2)",
                           "difference", "synthetic-vs-synthetic (S, S2)"},
                          "llrrrr");
  for (const auto& a : all)
    for (int c = 0; c < 2; ++c)
      agreement.row({statistic_name(a.statistic), c == 0 ? "Kendall tau-b" : "Spearman rho",
                     cell(a.synthetic_real[size_t(c)]), cell(a.real_real[size_t(c)]), cell(a.difference[size_t(c)]),
                     in.synthetic_repeat.empty() ? std::string("–") : cell(a.synthetic_synthetic[size_t(c)])});
  MarkdownTable decisions({"statistic", "decision"}, "ll");
  for (const auto& a : all)
    decisions.row({std::string(statistic_name(a.statistic)) +
                       (a.statistic == AgreementStatistic::MedianRotation ? " (primary)" : ""),
                   decision_text(decide(a.real_real[0], a.difference[0], setting))});
  md << agreement.str()
     << "\n**Decision** (Kendall tau-b; rule checked in order: underpowered, indistinguishable, worse, "
        "inconclusive):\n\n"
     << decisions.str();
  // Ranks side by side, and the rotation-error floor per method.
  const std::vector<int> w_s(size_t(S.blocks), 1), w_1(size_t(R1.blocks), 1), w_2(size_t(R2.blocks), 1);
  const auto rs = per_method(S, AgreementStatistic::MedianRotation, w_s),
             r1 = per_method(R1, AgreementStatistic::MedianRotation, w_1),
             r2 = per_method(R2, AgreementStatistic::MedianRotation, w_2);
  const auto ks = ranks_of(rs), k1 = ranks_of(r1), k2 = ranks_of(r2);
  md << "\nPer method: median per-pair rotation error [deg] (its rank among the " << methods.size()
     << " methods), the floor each sequence sets:\n\n";
  MarkdownTable floors({"method", "S", "R1", "R2"}, "lrrr");
  for (size_t i = 0; i < methods.size(); ++i)
    floors.row({methods[i], format_cell(rs[i], 3) + " (" + format_fixed(ks[i], 1) + ")",
                format_cell(r1[i], 3) + " (" + format_fixed(k1[i], 1) + ")",
                format_cell(r2[i], 3) + " (" + format_fixed(k2[i], 1) + ")"});
  md << floors.str();
  return md.str();
}

}  // namespace rgbd
