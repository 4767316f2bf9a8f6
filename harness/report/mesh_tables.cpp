#include "harness/report/mesh_tables.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "harness/io/markdown_table.hpp"
#include "harness/metrics/reconstruction.hpp"
#include "harness/metrics/stats.hpp"

namespace rgbd::mesh_tables {
namespace {

namespace fs = std::filesystem;
using Row = std::vector<std::string>;

double number(const MeshFiles& f, const Row& r, const std::string& c) { return parse_number(f.cell(r, c)); }
double number_at(const CsvTable& t, const Row& r, const std::string& c) { return parse_number(at(t, r, c)); }

std::string share_with_interval(const MeshFiles& f, const Row& r, const std::string& name) {
  const double v = number(f, r, name), lo = number(f, r, name + "_lo"), hi = number(f, r, name + "_hi");
  if (!std::isfinite(v)) return "–";
  std::string s = format_fixed(v, 3);
  if (std::isfinite(lo) && std::isfinite(hi)) s += " [" + format_fixed(lo, 3) + ", " + format_fixed(hi, 3) + "]";
  return s;
}

std::string cm(double metres) { return std::isfinite(metres) ? format_fixed(metres * 100, 2) : "–"; }
std::string share(double v) { return std::isfinite(v) ? format_fixed(v, 3) : "–"; }

std::string label(const MeshFiles& f, const Row& r) {
  return f.cell(r, "method") +
         (f.cell(r, "poses") == "true" && f.cell(r, "method") != "reference" ? " (true poses)" : "");
}

bool ok(const MeshFiles& f, const Row& r) { return f.cell(r, "status") == "ok"; }

}  // namespace

std::string MeshFiles::cell(const Row& row, const std::string& column) const { return at(stats, row, column); }

std::vector<const Row*> MeshFiles::rows_of(const std::string& dataset) const {
  std::vector<const Row*> out;
  for (const auto& r : stats.rows)
    if (cell(r, "dataset") == dataset) out.push_back(&r);
  return out;
}

MeshFiles read_mesh_files(const std::string& dir) {
  MeshFiles f;
  const fs::path meshes = fs::path(dir) / "meshes";
  f.stats = read_csv((meshes / "mesh_stats.csv").string());
  if (fs::exists(meshes / "mesher_comparison.csv"))
    f.comparisons = read_csv((meshes / "mesher_comparison.csv").string());
  if (fs::exists(fs::path(dir) / "runs.csv")) f.runs = read_csv((fs::path(dir) / "runs.csv").string());
  if (std::ifstream in(meshes / "index.json"); in) {
    try {
      f.index = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      f.index = nullptr;  // the tables do without it
    }
  }
  return f;
}

std::vector<std::string> datasets_of(const MeshFiles& f) {
  std::vector<std::string> out;
  for (const auto& r : f.stats.rows)
    if (std::find(out.begin(), out.end(), f.cell(r, "dataset")) == out.end()) out.push_back(f.cell(r, "dataset"));
  return out;
}

std::string cm_with_interval(const MeshFiles& f, const Row& r, const std::string& name) {
  const double v = number(f, r, name + "_m"), lo = number(f, r, name + "_lo_m"), hi = number(f, r, name + "_hi_m");
  if (!std::isfinite(v)) return "–";
  std::string s = cm(v);
  if (std::isfinite(lo) && std::isfinite(hi)) s += " [" + cm(lo) + ", " + cm(hi) + "]";
  return s;
}

std::string scores_table(const MeshFiles& f, const std::string& dataset, const std::string& p) {
  std::vector<std::string> header = {
      "map", "mesher", "accuracy mean [cm]", "acc. median", "completion mean [cm]", "comp. median"};
  for (double tau : reconstruction_thresholds_m()) {
    const std::string t = format_fixed(tau * 100, 0) + " cm";
    header.insert(header.end(), {"P " + t, "R " + t, "F " + t});
  }
  MarkdownTable table(header, "ll" + std::string(header.size() - 2, 'r'));
  for (const Row* r : f.rows_of(dataset)) {
    if (!ok(f, *r) || f.cell(*r, p + "_acc_mean_m").empty()) continue;
    std::vector<std::string> cells = {label(f, *r),
                                      f.cell(*r, "algorithm"),
                                      cm_with_interval(f, *r, p + "_acc_mean"),
                                      cm(number(f, *r, p + "_acc_median_m")),
                                      cm_with_interval(f, *r, p + "_comp_mean"),
                                      cm(number(f, *r, p + "_comp_median_m"))};
    for (double tau : reconstruction_thresholds_m()) {
      const std::string t = threshold_name(tau);
      cells.push_back(share(number(f, *r, p + "_precision_" + t)));
      cells.push_back(share(number(f, *r, p + "_recall_" + t)));
      cells.push_back(share_with_interval(f, *r, p + "_fscore_" + t));
    }
    table.row(cells);
  }
  return table.rows() ? table.str() : "";
}

std::string completion_table(const MeshFiles& f, const std::string& dataset) {
  std::vector<std::string> header = {"map", "mesher", "completion mean [cm]", "comp. median"};
  for (double tau : reconstruction_thresholds_m()) header.push_back("R " + format_fixed(tau * 100, 0) + " cm");
  MarkdownTable table(header, "ll" + std::string(header.size() - 2, 'r'));
  for (const Row* r : f.rows_of(dataset)) {
    if (!ok(f, *r) || f.cell(*r, "all_comp_mean_m").empty()) continue;
    std::vector<std::string> cells = {label(f, *r), f.cell(*r, "algorithm"), cm_with_interval(f, *r, "all_comp_mean"),
                                      cm(number(f, *r, "all_comp_median_m"))};
    for (double tau : reconstruction_thresholds_m())
      cells.push_back(share_with_interval(f, *r, "all_recall_" + threshold_name(tau)));
    table.row(cells);
  }
  return table.rows() ? table.str() : "";
}

}  // namespace rgbd::mesh_tables

namespace rgbd::mesh_tables {

std::string at(const CsvTable& table, const std::vector<std::string>& row, const std::string& column) {
  const int i = table.column(column);
  return i < 0 || size_t(i) >= row.size() ? std::string() : row[size_t(i)];
}

namespace {

using ComparisonRows = std::map<std::pair<std::string, std::string>, const Row*>;  ///< (reference, metric) -> row

/// "difference [lo, hi]" of a comparison row, scaled (100: metres as cm).
std::string difference(const CsvTable& c, const Row* r, double scale, int digits) {
  if (!r) return "–";
  return format_fixed(number_at(c, *r, "difference") * scale, digits) + " [" +
         format_fixed(number_at(c, *r, "lo") * scale, digits) + ", " +
         format_fixed(number_at(c, *r, "hi") * scale, digits) + "]";
}

/// Which of a and b the row's interval favours, "neither" when it holds 0, "–" without a row.
std::string favoured(const CsvTable& c, const Row* r, const std::string& a, const std::string& b) {
  if (!r) return "–";
  const std::string closer = at(c, *r, "closer");
  return closer == "a" ? a : closer == "b" ? b : "neither";
}

/// The count sentence of one reference and metric over every map: who the intervals favour, for which maps.
std::string tally_sentence(const std::string& what, const std::map<std::string, std::vector<std::string>>& by) {
  size_t n = 0;
  for (const auto& [who, maps] : by) n += maps.size();
  std::string md = "- " + what + ", over " + std::to_string(n) + " maps:";
  for (const auto& [who, maps] : by) {
    md += " " + (who == "neither" ? std::string("neither (the interval holds 0)") : who) + " for " +
          std::to_string(maps.size()) + " (";
    for (size_t i = 0; i < maps.size(); ++i) md += (i ? ", " : "") + maps[i];
    md += ");";
  }
  md.back() = '.';
  return md + "\n";
}

}  // namespace

std::string mesher_comparison_text(const MeshFiles& f, const std::string& dataset) {
  const CsvTable& c = f.comparisons;
  std::map<std::tuple<std::string, std::string, std::string>, ComparisonRows> pairs;  // (map, a, b)
  for (const auto& r : c.rows)
    if (at(c, r, "dataset") == dataset && (at(c, r, "poses") == "estimated" || at(c, r, "method") == "reference"))
      pairs[{at(c, r, "method"), at(c, r, "a"), at(c, r, "b")}][{at(c, r, "reference"), at(c, r, "metric")}] = &r;
  if (pairs.empty()) return "";
  const bool truth = std::any_of(c.rows.begin(), c.rows.end(), [&](const Row& r) {
    return at(c, r, "dataset") == dataset && at(c, r, "reference") == "true";
  });
  std::vector<std::string> header = {
      "map", "a", "b", "accuracy mean, a - b [cm, 95%]", "closer", "F 2 cm, a - b [95%]", "higher F"};
  if (truth)
    header.insert(header.end(), {"true surface: accuracy mean, a - b [cm]", "closer", "F 2 cm, a - b", "higher F"});
  MarkdownTable table(header, "lllrlrl" + std::string(truth ? "rlrl" : ""));
  std::map<std::string, std::map<std::string, std::vector<std::string>>> tally;  // sentence -> who -> maps
  for (const auto& [key, rows] : pairs) {
    const auto& [method, a, b] = key;
    std::vector<std::string> cells = {method, a, b};
    for (const std::string reference : {"ref", "true"}) {
      if (reference == "true" && !truth) continue;
      const auto& of_map = rows;  // C++17 lambdas cannot capture a structured binding (clang refuses it)
      auto get = [&](const char* m) { return of_map.count({reference, m}) ? of_map.at({reference, m}) : nullptr; };
      const Row *acc = get("acc_mean_m"), *f2 = get("fscore_2cm");
      cells.insert(cells.end(), {difference(c, acc, 100, 2), favoured(c, acc, a, b), difference(c, f2, 1, 3),
                                 favoured(c, f2, a, b)});
      const std::string against = reference == "ref" ? "each map's own reference" : "the true surface";
      if (acc)
        tally[a + " vs " + b + ": closer (accuracy mean) to " + against][favoured(c, acc, a, b)].push_back(method);
      if (f2)
        tally[a + " vs " + b + ": the higher F-score at 2 cm against " + against][favoured(c, f2, a, b)].push_back(
            method);
    }
    table.row(cells);
  }
  std::string md = table.str() + "\n";
  for (const auto& [what, by] : tally) md += tally_sentence(what, by);
  return md;
}

}  // namespace rgbd::mesh_tables

namespace rgbd::mesh_tables {
namespace {

/// One method's trajectory error (runs.csv: its fewest-threads first repeat) and its F-score at 2 cm.
struct MethodOrder {
  std::string method;
  double ate = NAN, ate_lo = NAN, ate_hi = NAN, pair_cm = NAN, f = NAN, f_lo = NAN, f_hi = NAN;
};

std::vector<MethodOrder> method_orders(const MeshFiles& f, const std::string& dataset, const std::string& mesher) {
  std::vector<MethodOrder> out;
  for (const Row* r : f.rows_of(dataset)) {
    if (f.cell(*r, "method") == "reference" || f.cell(*r, "poses") != "estimated" ||
        f.cell(*r, "algorithm") != mesher || !ok(f, *r))
      continue;
    MethodOrder m{f.cell(*r, "method")};
    m.f = number(f, *r, "ref_fscore_2cm"), m.f_lo = number(f, *r, "ref_fscore_2cm_lo"),
    m.f_hi = number(f, *r, "ref_fscore_2cm_hi");
    int best_threads = 1 << 30;
    for (const auto& run : f.runs.rows) {
      if (at(f.runs, run, "method") != m.method || at(f.runs, run, "dataset") != dataset ||
          at(f.runs, run, "repeat") != "0")
        continue;
      const int threads = std::atoi(at(f.runs, run, "threads").c_str());
      if (threads >= best_threads) continue;
      best_threads = threads;
      m.ate = number_at(f.runs, run, "ate_rmse_m"), m.ate_lo = number_at(f.runs, run, "ate_rmse_lo_m");
      m.ate_hi = number_at(f.runs, run, "ate_rmse_hi_m"),
      m.pair_cm = number_at(f.runs, run, "pair_trans_err_median_cm");
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace

std::string ordering_text(const MeshFiles& f, const std::string& dataset, const std::string& mesher) {
  const auto methods = method_orders(f, dataset, mesher);
  if (methods.size() < 2 || f.runs.rows.empty()) return "";
  MarkdownTable table({"map", "ATE RMSE [cm, 95%]", "per-pair translation error, median [cm]", "F 2 cm [95%]"}, "lrrr");
  for (const auto& m : methods)
    table.row({m.method, cm(m.ate) + " [" + cm(m.ate_lo) + ", " + cm(m.ate_hi) + "]", format_fixed(m.pair_cm, 2),
               share(m.f) + " [" + share(m.f_lo) + ", " + share(m.f_hi) + "]"});
  size_t separated = 0, same_apart = 0, same_overlap = 0;
  std::string reversed;
  for (size_t i = 0; i < methods.size(); ++i)
    for (size_t j = i + 1; j < methods.size(); ++j) {
      const MethodOrder *lo = &methods[i], *hi = &methods[j];  // lo: the smaller trajectory error
      if (!(lo->ate_hi < hi->ate_lo)) std::swap(lo, hi);
      if (!(lo->ate_hi < hi->ate_lo)) continue;  // the trajectories' intervals overlap
      ++separated;
      if (lo->f > hi->f)
        ++(lo->f_lo > hi->f_hi ? same_apart : same_overlap);
      else
        reversed += std::string(reversed.empty() ? "" : ", ") + lo->method + " < " + hi->method +
                    (hi->f_lo > lo->f_hi ? " (intervals separate)" : " (intervals overlap)");
    }
  std::string md = table.str() + "\nOf " + std::to_string(separated) +
                   " pairs of maps whose trajectories' ATE RMSE intervals do not overlap, F-score at 2 cm (" + mesher +
                   ", against each map's own reference) orders " + std::to_string(same_apart) +
                   " the same way with intervals that separate, " + std::to_string(same_overlap) +
                   " the same way with overlapping intervals, and " +
                   std::to_string(separated - same_apart - same_overlap) + " the other way" +
                   (reversed.empty() ? "" : " (smaller ATE first: " + reversed + ")") + ".\n";
  return md;
}

std::string statistics_table(const MeshFiles& f, const std::string& dataset) {
  MarkdownTable table({"map", "mesher", "frames", "points", "vertices", "faces", "boundary edges", "non-manifold edges",
                       "components", "area [m²]", "mesh [s]", "metrics [s]", "peak RSS [MiB]", "note"},
                      "llrrrrrrrrrrrl");
  for (const Row* r : f.rows_of(dataset)) {
    if (!ok(f, *r)) {
      table.row({label(f, *r), f.cell(*r, "algorithm"), "", "", "", "", "", "", "", "", "", "", "",
                 "failed: " + f.cell(*r, "note")});
      continue;
    }
    const double secs = number(f, *r, "normals_s") + number(f, *r, "mesh_s");
    table.row({label(f, *r), f.cell(*r, "algorithm"), f.cell(*r, "frames"), f.cell(*r, "points"),
               f.cell(*r, "vertices"), f.cell(*r, "faces"), f.cell(*r, "boundary_edges"),
               f.cell(*r, "non_manifold_edges"), f.cell(*r, "components"), f.cell(*r, "area_m2"), format_fixed(secs, 2),
               f.cell(*r, "metrics_s"), f.cell(*r, "peak_rss_mib"), f.cell(*r, "note")});
  }
  return table.str();
}

std::string cost_text(const MeshFiles& f) {
  std::map<std::string, std::vector<double>> mesh_s, metrics_s, ratio;
  double faces_spread = 0, f2_spread = 0;
  size_t repeated = 0;
  std::string repeats;
  for (const auto& r : f.stats.rows) {
    if (!ok(f, r) || f.cell(r, "metrics_s").empty()) continue;
    const std::string a = f.cell(r, "algorithm");
    const double m = number(f, r, "normals_s") + number(f, r, "mesh_s"), q = number(f, r, "metrics_s");
    mesh_s[a].push_back(m), metrics_s[a].push_back(q), ratio[a].push_back(q / m);
    if (number(f, r, "repeats") > 1) {
      ++repeated;
      repeats = f.cell(r, "repeats");
      faces_spread = std::max(faces_spread, number(f, r, "repeat_faces_max") / number(f, r, "repeat_faces_min") - 1);
      f2_spread =
          std::max(f2_spread, number(f, r, "repeat_ref_fscore_2cm_max") - number(f, r, "repeat_ref_fscore_2cm_min"));
    }
  }
  if (mesh_s.empty()) return "";
  MarkdownTable table({"mesher", "meshes", "meshing, median [s]", "metrics, median [s]", "metrics / meshing, median",
                       "metrics / meshing, largest", "metrics / meshing, all meshes"},
                      "lrrrrrr");
  for (const auto& [a, m] : mesh_s) {
    double total_mesh = 0, total_metrics = 0;
    for (size_t k = 0; k < m.size(); ++k) total_mesh += m[k], total_metrics += metrics_s[a][k];
    table.row({a, std::to_string(m.size()), format_fixed(quantile(m, 0.5), 2),
               format_fixed(quantile(metrics_s[a], 0.5), 2), format_fixed(quantile(ratio[a], 0.5), 2),
               format_fixed(*std::max_element(ratio[a].begin(), ratio[a].end()), 2),
               format_fixed(total_metrics / total_mesh, 2)});
  }
  std::string md = table.str();
  if (f.index.is_object() && f.index.contains("datasets") && f.index["datasets"].is_object())
    for (const auto& [name, d] : f.index["datasets"].items())
      if (d.contains("timing"))
        md += "\n" + name + ": the every-frame reference fused in " +
              format_fixed(d["timing"].value("reference_s", 0.0), 2) + " s" +
              (d.value("true_surface", nlohmann::json()).is_null()
                   ? std::string()
                   : ", the seen true surface sampled and ray-cast in " +
                         format_fixed(d["timing"].value("true_surface_s", 0.0), 2) + " s") +
              " (once per dataset).\n";
  if (repeated)
    md += "\nPoisson is not reproducible (algorithms/blocks/meshing/poisson.hpp): each map was meshed " + repeats +
          " times in one process; over " + std::to_string(repeated) + " maps its face count varied by up to " +
          format_fixed(faces_spread * 100, 1) + "% and its F-score at 2 cm by up to " + format_fixed(f2_spread, 4) +
          ". It is left out of the mesher comparison, which takes the deterministic CGAL meshers only.\n";
  return md;
}

}  // namespace rgbd::mesh_tables
