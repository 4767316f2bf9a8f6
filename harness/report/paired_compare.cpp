#include "harness/report/paired_compare.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "harness/core/error.hpp"
#include "harness/core/seed.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"

namespace rgbd {

std::string paired_verdict(const std::string& a, const std::string& b, const PairedComparison& c) {
  const std::string ci = "median difference " + format_fixed(c.median_difference, 3) + " " + c.unit +
                         ", 95% interval [" + format_fixed(c.difference_ci.lo, 3) + ", " +
                         format_fixed(c.difference_ci.hi, 3) + "], p = " + format_fixed(c.test.p_two_sided, 4);
  if (!std::isfinite(c.difference_ci.lo)) return "too few pairs to compare (" + std::to_string(c.pairs) + ")";
  if (c.difference_ci.hi < 0) return a + "'s " + c.error + " error is lower than " + b + "'s (" + ci + ")";
  if (c.difference_ci.lo > 0) return b + "'s " + c.error + " error is lower than " + a + "'s (" + ci + ")";
  return "no difference in " + c.error + " error shown: the interval holds 0 (" + ci + ")";
}

std::vector<PairedComparison> compare_methods(const std::string& results_dir, const std::string& a,
                                              const std::string& b, const std::string& dataset, uint64_t seed) {
  const CsvTable t = read_csv((std::filesystem::path(results_dir) / "pairs.csv").string());
  auto col = [&](const char* name) {
    const int c = t.column(name);
    if (c < 0) throw InputError(results_dir + "/pairs.csv: no column '" + name + "'");
    return c;
  };
  const int c_m = col("method"), c_d = col("dataset"), c_th = col("threads"), c_rep = col("repeat"),
            c_tg = col("target"), c_src = col("source"), c_stamp = col("source_stamp"), c_ok = col("method_ok"),
            c_gt = col("has_gt"), c_te = col("trans_err_cm"), c_re = col("rot_err_deg");
  // The serial (lowest thread count) first repeat of each method and dataset: accuracy does not depend on
  // the thread count (Determinism), so one set of pairs per method.
  std::map<std::pair<std::string, std::string>, int> lowest;
  for (const auto& r : t.rows)
    if (r[c_rep] == "0") {
      auto& l = lowest.try_emplace({r[c_m], r[c_d]}, 1 << 30).first->second;
      l = std::min(l, std::stoi(r[c_th]));
    }
  struct Pair {
    bool ok;
    double trans, rot, stamp;
  };
  std::map<std::tuple<std::string, long, long>, Pair> pa, pb;
  std::set<std::string> datasets_a, datasets_b;
  for (const auto& r : t.rows) {
    if (r[c_rep] != "0" || r[c_gt] != "1" || (r[c_m] != a && r[c_m] != b)) continue;
    if (std::stoi(r[c_th]) != lowest[{r[c_m], r[c_d]}] || (!dataset.empty() && r[c_d] != dataset)) continue;
    const Pair p{r[c_ok] == "1", parse_number(r[c_te]), parse_number(r[c_re]), parse_number(r[c_stamp])};
    const auto key = std::make_tuple(r[c_d], std::stol(r[c_tg]), std::stol(r[c_src]));
    (r[c_m] == a ? pa : pb)[key] = p;
    (r[c_m] == a ? datasets_a : datasets_b).insert(r[c_d]);
  }
  const std::string where = dataset.empty() ? "" : " on dataset " + dataset;
  if (pa.empty()) throw InputError(results_dir + ": no pairs of method '" + a + "'" + where + " in pairs.csv");
  if (pb.empty()) throw InputError(results_dir + ": no pairs of method '" + b + "'" + where + " in pairs.csv");
  std::vector<PairedComparison> out;
  uint64_t salt = 0;
  for (const std::string& d : datasets_a) {
    if (!datasets_b.count(d)) continue;
    for (const std::string error : {"translation", "rotation"}) {
      PairedComparison c;
      c.dataset = d;
      c.error = error;
      c.unit = error == "translation" ? "cm" : "deg";
      std::vector<double> ea, eb, diff, stamps;
      for (const auto& [key, x] : pa) {
        if (std::get<0>(key) != d) continue;
        const auto it = pb.find(key);
        if (it == pb.end()) continue;
        const Pair& y = it->second;
        if (!x.ok || !y.ok) {
          (!x.ok && !y.ok ? c.both_failed : !x.ok ? c.only_a_failed : c.only_b_failed) += 1;
          continue;
        }
        const double va = error == "translation" ? x.trans : x.rot, vb = error == "translation" ? y.trans : y.rot;
        if (!std::isfinite(va) || !std::isfinite(vb)) continue;
        ea.push_back(va), eb.push_back(vb), diff.push_back(va - vb), stamps.push_back(x.stamp);
      }
      c.pairs = diff.size();
      c.median_a = median(ea);
      c.median_b = median(eb);
      c.median_difference = median(diff);
      // Pairs in the order of the sequence (the map's key order is by target index): blocks of ~1 s.
      c.difference_ci = block_bootstrap(diff, block_for(stamps), mix_seed(seed, 0xC0 + salt++),
                                        [](const std::vector<double>& v) { return median(v); });
      c.test = wilcoxon_signed_rank(diff);
      c.verdict = paired_verdict(a, b, c);
      out.push_back(c);
    }
  }
  if (out.empty()) throw InputError(results_dir + ": '" + a + "' and '" + b + "' share no dataset" + where);
  return out;
}

std::string paired_markdown(const std::string& a, const std::string& b, const std::vector<PairedComparison>& cs) {
  std::string md = "# " + a + " vs " + b +
                   ": paired per-pair errors\n\n"
                   "The same frame pairs of both methods (serial run, first repeat), judged against ground truth. "
                   "Difference = " +
                   a + " - " + b +
                   " per pair; its median's 95% interval is a moving-block "
                   "bootstrap over the sequence (blocks of about 1 s of pairs); p is the two-sided Wilcoxon "
                   "signed-rank test (exact below 26 pairs without ties). Pairs that one method failed are "
                   "counted, not compared.\n\n";
  MarkdownTable t({"dataset", "error", "pairs", "median " + a, "median " + b, "median difference", "95% interval",
                   "W+ / W-", "p", "failed: only " + a + " / only " + b + " / both"},
                  "llrrrrllrl");
  for (const auto& c : cs)
    t.row({c.dataset, c.error + " [" + c.unit + "]", std::to_string(c.pairs), format_fixed(c.median_a, 3, "–"),
           format_fixed(c.median_b, 3, "–"), format_fixed(c.median_difference, 3, "–"),
           "[" + format_fixed(c.difference_ci.lo, 3, "–") + ", " + format_fixed(c.difference_ci.hi, 3, "–") + "]",
           format_fixed(c.test.w_plus, 1) + " / " + format_fixed(c.test.w_minus, 1),
           format_fixed(c.test.p_two_sided, 4) + (c.test.exact ? " (exact)" : ""),
           std::to_string(c.only_a_failed) + " / " + std::to_string(c.only_b_failed) + " / " +
               std::to_string(c.both_failed)});
  md += t.str() + "\n";
  for (const auto& c : cs) md += "- " + c.dataset + ": " + c.verdict + ".\n";
  return md;
}

}  // namespace rgbd
