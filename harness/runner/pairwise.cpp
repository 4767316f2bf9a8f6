#include "harness/runner/pairwise.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/metrics/pair_error.hpp"
#include "harness/metrics/stats.hpp"
#include "harness/results/metadata.hpp"
#include "harness/results/results_schema.hpp"
#include "harness/results/results_summary.hpp"
#include "harness/results/splits.hpp"
#include "harness/runner/execution.hpp"
#include "harness/runner/runner.hpp"
#include "harness/synth/generator.hpp"

namespace rgbd {
namespace {

/// Uniform double in [0, 1) from the top 53 bits: the same on every standard library (std::
/// uniform_real_distribution is implementation-defined).
double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

Eigen::Vector3d random_direction(std::mt19937_64& rng) {
  for (;;) {  // rejection sampling in the unit ball: uniform on the sphere after normalising
    const Eigen::Vector3d v(2 * unit(rng) - 1, 2 * unit(rng) - 1, 2 * unit(rng) - 1);
    const double n = v.norm();
    if (n > 1e-6 && n <= 1.0) return v / n;
  }
}

/// `count` target indices i with ground truth at i and i + gap, drawn without replacement, sorted.
std::vector<size_t> draw_pairs(const Sequence& seq, size_t count, size_t gap, uint64_t seed) {
  std::vector<size_t> candidates;
  for (size_t i = 0; i + gap < seq.frames.size(); ++i)
    if (seq.frames[i].gt_pose && seq.frames[i + gap].gt_pose) candidates.push_back(i);
  std::mt19937_64 rng(seed);
  const size_t k = std::min(count, candidates.size());
  for (size_t j = 0; j < k; ++j) std::swap(candidates[j], candidates[j + rng() % (candidates.size() - j)]);
  candidates.resize(k);
  std::sort(candidates.begin(), candidates.end());
  return candidates;
}

std::string cell_or_fail(double v, int digits) {
  if (std::isinf(v)) return "fail";
  return format_cell(v, digits);
}

using PairRow = std::map<std::string, std::string>;

/// The frames the drawn pairs need, prepared once per method (in parallel), with why each failed.
struct PreparedFrames {
  std::map<size_t, std::unique_ptr<PreparedFrame>> frame;
  std::map<size_t, std::string> failure;
};

PreparedFrames prepare_needed(const RegistrationMethod& method, const Sequence& seq, const std::vector<size_t>& needed,
                              int threads) {
  PreparedFrames out;
  for (size_t i : needed) out.frame[i], out.failure[i];  // fixed map shape before the parallel loop
  parallel_for(needed.size(), threads, [&](size_t j) {
    const size_t i = needed[j];
    StageTimes times;
    auto p = prepare_frame(method, seq, i, times);
    out.frame.at(i) = std::move(p.frame);
    out.failure.at(i) = std::move(p.failure);
  });
  return out;
}

/// One task: a pair, a perturbation magnitude and a draw; its start depends only on the seed and the task.
struct PairTask {
  size_t target, magnitude;
  int draw;
};

/// pairwise.csv's row of one task: the method started from the perturbed ground truth, judged against it.
PairRow pairwise_row(const Experiment& ex, size_t mi, const DatasetSpec& ds, const std::string& split,
                     const Sequence& seq, const RegistrationMethod& method, const PreparedFrames& prepared,
                     const PairTask& task) {
  const PairwiseSettings& pw = *ex.pairwise;
  const size_t s = task.target + pw.gap;
  const auto& mag = pw.magnitudes[task.magnitude];
  const Pose truth = seq.frames[task.target].gt_pose->inverse() * *seq.frames[s].gt_pose;
  const uint64_t task_seed = pair_seed(ex.seed, (s * 64 + task.magnitude) * 1024 + size_t(task.draw));
  PairContext ctx = pair_context(seq, task.target, s, task_seed);
  ctx.initial_guess = perturbation(mag.trans_m, mag.rot_deg, task_seed) * truth;
  PairRow row = entry_columns(ex.methods[mi], ds.name, split);
  row.insert({{"target", std::to_string(task.target)},
              {"source", std::to_string(s)},
              {"magnitude", std::to_string(task.magnitude)},
              {"trans_m", format_fixed(mag.trans_m, 3)},
              {"rot_deg", format_fixed(mag.rot_deg, 2)},
              {"draw", std::to_string(task.draw)}});
  const PairError start = pair_error(*ctx.initial_guess, truth);
  row["start_trans_cm"] = format_fixed(start.trans_cm, 4);
  row["start_rot_deg"] = format_fixed(start.rot_deg, 4);
  PairResult r;
  if (!prepared.frame.at(task.target) || !prepared.frame.at(s)) {
    r.failure = "frame failed: " + prepared.failure.at(prepared.frame.at(task.target) ? s : task.target);
  } else {
    Stopwatch watch;
    r = register_pair(method, *prepared.frame.at(task.target), *prepared.frame.at(s), ctx);
    row["ms"] = format_fixed(watch.elapsed_ms(), 3);
  }
  row["ok"] = r.ok ? "1" : "0";
  row["failure"] = r.ok ? "" : r.failure;
  if (!r.ok) {
    row["success"] = "0";
    return row;
  }
  const PairError e = pair_error(r.T_target_source, truth);
  row["trans_err_cm"] = format_fixed(e.trans_cm, 4);
  row["rot_err_deg"] = format_fixed(e.rot_deg, 4);
  row["success"] = pair_succeeded(e, ex.success) ? "1" : "0";
  row["inliers"] = std::to_string(r.inliers);
  if (const int outliers = count_gt_outliers(r, truth, ex.success.outlier_cm); outliers >= 0) {
    row["kept"] = std::to_string(r.correspondences.size());  // of those, wrong under the true motion:
    row["gt_outliers"] = std::to_string(outliers);
  }
  for (const auto& [name, value] : r.counts) row["count." + name] = format_fixed(value, 3);
  return row;
}

/// The drawn pairs of one dataset: `targets` with ground truth at target and target + gap, or a row
/// saying why the dataset gave none. Returns false after adding that row.
bool draw_dataset_pairs(const Experiment& ex, size_t di, const Sequence& seq, std::vector<size_t>& targets,
                        std::vector<PairRow>& rows) {
  const PairwiseSettings& pw = *ex.pairwise;
  targets = draw_pairs(seq, pw.pairs, pw.gap, pair_seed(ex.seed, 1000003 * (di + 1)));
  if (!targets.empty()) return true;
  // No ground truth, or fewer frames than the gap: say so instead of an empty table.
  const std::string why = "no frame pair " + std::to_string(pw.gap) + " frames apart has ground truth at both ends";
  std::cerr << "error: dataset " << ex.datasets[di].name << ": " << why << " (skipped)\n";
  rows.push_back({{"dataset", ex.datasets[di].name}, {"failure", why}, {"ok", "0"}});
  return false;
}

/// pairwise_summary.csv and pairwise.md: per method, dataset and magnitude the success rate and the
/// error quantiles, a failed estimate counting as an infinite error.
void write_pairwise_summary(const Experiment& ex, const std::vector<PairRow>& rows, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const PairwiseSettings& pw = *ex.pairwise;
  struct Key {
    std::string method, dataset;
    size_t magnitude;
    bool operator<(const Key& o) const {
      return std::tie(method, dataset, magnitude) < std::tie(o.method, o.dataset, o.magnitude);
    }
  };
  std::map<Key, std::vector<const PairRow*>> groups;
  std::vector<Key> order;
  std::map<std::string, std::string>
      split;  // dataset -> its split (experiments/splits.yaml): tune and mixed are marked
  std::set<std::string> marked;
  for (const auto& r : rows) {
    if (!r.count("magnitude")) continue;
    if (r.count("split")) marked.insert(split[r.at("dataset")] = r.at("split"));
    const Key k{r.at("method"), r.at("dataset"), size_t(std::stoul(r.at("magnitude")))};
    if (!groups.count(k)) order.push_back(k);
    groups[k].push_back(&r);
  }
  std::vector<PairRow> summary;
  std::string md =
      "# Pairwise perturbation benchmark: " + ex.name + "\n\n" + std::to_string(pw.pairs) +
      " pairs per dataset (source = target + " + std::to_string(pw.gap) + " frames), " + std::to_string(pw.draws) +
      " random perturbation directions per pair and magnitude, seed " + std::to_string(ex.seed) +
      ". Error of the estimate against ground truth; a failed estimate "
      "counts as an infinite error (\"fail\"). Success: within " +
      format_fixed(ex.success.max_trans_cm, 1) + " cm and " + format_fixed(ex.success.max_rot_deg, 1) + " deg.\n\n";
  MarkdownTable t({"method", "dataset", "start: trans [cm] / rot [deg]", "n", "success [%]",
                   "trans err 50 / 75 / 95% [cm]", "rot err 50 / 75 / 95% [deg]", "ms median"},
                  "lllrrllr");
  for (const Key& k : order) {
    const auto& g = groups[k];
    std::vector<double> te, re, ms;
    size_t ok = 0;
    for (auto* r : g) {
      const bool estimated = r->at("ok") == "1";
      te.push_back(estimated ? parse_number(r->at("trans_err_cm")) : std::numeric_limits<double>::infinity());
      re.push_back(estimated ? parse_number(r->at("rot_err_deg")) : std::numeric_limits<double>::infinity());
      ok += r->at("success") == "1";
      if (r->count("ms")) ms.push_back(parse_number(r->at("ms")));
    }
    const auto& mag = pw.magnitudes[k.magnitude];
    PairRow s{{"method", k.method},
              {"dataset", k.dataset},
              {"trans_m", format_fixed(mag.trans_m, 3)},
              {"rot_deg", format_fixed(mag.rot_deg, 2)},
              {"n", std::to_string(g.size())},
              {"success_rate", format_fixed(double(ok) / double(g.size()), 4)},
              {"ms_median", format_fixed(quantile(ms, 0.5), 3)}};
    for (const MethodSpec& m : ex.methods)  // a sweep's rows say which entry and value, as in pairwise.csv
      if (m.label == k.method) s.merge(sweep_columns(m.sweep));
    std::string tq, rq;
    for (double q : {0.5, 0.75, 0.95}) {
      const std::string tag = std::to_string(int(q * 100));
      const double tv = quantile(te, q), rv = quantile(re, q);
      s["trans_err_p" + tag + "_cm"] = std::isinf(tv) ? "inf" : format_fixed(tv, 4);
      s["rot_err_p" + tag + "_deg"] = std::isinf(rv) ? "inf" : format_fixed(rv, 4);
      tq += (tq.empty() ? "" : " / ") + cell_or_fail(tv, 2);
      rq += (rq.empty() ? "" : " / ") + cell_or_fail(rv, 2);
    }
    summary.push_back(s);
    t.row({k.method, marked_dataset(k.dataset, split.count(k.dataset) ? split.at(k.dataset) : ""),
           format_fixed(100 * mag.trans_m, 0) + " / " + format_fixed(mag.rot_deg, 0), std::to_string(g.size()),
           format_fixed(100.0 * double(ok) / double(g.size()), 1), tq, rq, format_fixed(quantile(ms, 0.5), 1, "–")});
  }
  md += t.str();
  md += split_notes(marked);
  for (const auto& r : rows)  // datasets that gave no pairs at all
    if (!r.count("magnitude")) md += "\n- " + r.at("dataset") + ": not run: " + r.at("failure") + "\n";
  write_file_atomic((fs::path(out_dir) / "pairwise_summary.csv").string(),
                    to_csv(table_from_rows(summary, {"method", "dataset", "trans_m", "rot_deg", "n", "success_rate"})));
  write_file_atomic((fs::path(out_dir) / "pairwise.md").string(), md);
}

}  // namespace

Pose perturbation(double trans_m, double rot_deg, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Pose delta = Pose::Identity();
  delta.linear() = Eigen::AngleAxisd(rot_deg * M_PI / 180.0, random_direction(rng)).toRotationMatrix();
  delta.translation() = trans_m * random_direction(rng);
  return delta;
}

size_t run_pairwise(const Experiment& ex, const Registry& registry, const std::string& out_dir,
                    const ExperimentFlags& flags) {
  namespace fs = std::filesystem;
  if (!ex.pairwise) throw ConfigError(ex.name + ": no 'pairwise' section; `rgbd-bench pairwise` needs one");
  // The cell steps (a fused map, ...) follow a sequence's registrations; pairwise registers single pairs.
  for (const StepSection& s : ex.step_sections)
    throw ConfigError(ex.where() + "." + s.name +
                      ": `rgbd-bench pairwise` runs no cell step; remove the section or use `rgbd-bench run`");
  const PairwiseSettings& pw = *ex.pairwise;
  std::vector<std::unique_ptr<RegistrationMethod>> methods;
  for (const auto& m : ex.methods) methods.push_back(registry.create(m.key, m.params));
  const int threads = flags.threads ? *flags.threads : ex.threads.back();
  const auto allocator = apply_allocator_settings(ex.allocator);
  Experiment effective = ex;
  effective.threads = {threads};
  fs::create_directories(out_dir);
  write_file_atomic((fs::path(out_dir) / "config.yaml").string(), ex.source_text);
  write_file_atomic((fs::path(out_dir) / "meta.json").string(),
                    run_metadata(effective, allocator, flags).dump(2) + "\n");

  std::vector<PairRow> rows;
  size_t failed = 0;
  for (size_t di = 0; di < ex.datasets.size(); ++di) {
    const DatasetSpec& ds = ex.datasets[di];
    Sequence seq;
    if (const std::string failure = open_experiment_dataset(ex, ds, flags, seq); !failure.empty()) {
      rows.push_back({{"dataset", ds.name}, {"failure", "dataset: " + failure}, {"ok", "0"}});
      ++failed;
      continue;
    }
    const std::string split = dataset_split(ds);  // experiments/splits.yaml: tune data is marked
    std::vector<size_t> targets;
    if (!draw_dataset_pairs(ex, di, seq, targets, rows)) {
      ++failed;
      continue;
    }
    std::vector<size_t> needed;
    for (size_t t : targets) needed.push_back(t), needed.push_back(t + pw.gap);
    std::sort(needed.begin(), needed.end());
    needed.erase(std::unique(needed.begin(), needed.end()), needed.end());
    std::vector<PairTask> tasks;
    for (size_t t : targets)
      for (size_t m = 0; m < pw.magnitudes.size(); ++m)
        for (int d = 0; d < pw.draws; ++d) tasks.push_back({t, m, d});

    for (size_t mi = 0; mi < methods.size(); ++mi) {
      RegistrationMethod& method = *methods[mi];
      begin_sequence(method, seq, threads);  // the execution policy of run_cell (harness/runner/execution.hpp)
      const PreparedFrames prepared = prepare_needed(method, seq, needed, threads);
      std::vector<PairRow> out(tasks.size());
      parallel_for(tasks.size(), method.sequential() ? 1 : threads,
                   [&](size_t k) { out[k] = pairwise_row(ex, mi, ds, split, seq, method, prepared, tasks[k]); });
      for (auto& row : out) failed += row["ok"] != "1", rows.push_back(std::move(row));
      std::cerr << ex.methods[mi].label << " @ " << ds.name << ": " << tasks.size() << " perturbed pairs\n";
      write_file_atomic((fs::path(out_dir) / "pairwise.csv").string(),
                        to_csv(table_from_rows(rows, {"method", "method_key", "dataset", "split", "target", "source",
                                                      "magnitude", "trans_m", "rot_deg", "draw", "ok", "success"})));
    }
  }
  write_pairwise_summary(ex, rows, out_dir);
  write_results_summary(out_dir);  // summary.json: the per-method figures over every drawn pair
  return failed;
}

}  // namespace rgbd
