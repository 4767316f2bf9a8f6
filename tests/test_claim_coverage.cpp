// The coverage of the interval every registered claim is decided on (harness/metrics/unit_interval.hpp,
// claim_interval; docs/claims.md, rule I), shown by simulation at the unit counts the registry uses.
//
// Per claim shape, a model draws heterogeneous units with the spreads seen in the committed reference runs,
// simulates the items each unit's value is computed from (pairs, frames, places, repeats) the way the claims
// engine computes it, and asks how often the declared interval over n such units covers the target: the
// median of the unit-level value over the population of units (found once from 100 000 units). 2000
// experiments per shape and unit count give a coverage with a standard error of 0.49 points at 95%. Each
// shape covers at least 93% at kMinClaimUnits and at every count the registry uses, or the test fails. The
// table (with the Student t interval of the mean and the percentile bootstrap of the mean at 3 units beside,
// for contrast: both undercover) must equal docs/claims-coverage.md, so the committed table is this
// simulation's output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "harness/metrics/stats.hpp"
#include "harness/metrics/unit_interval.hpp"
#include "harness/report/claims_registry.hpp"

namespace rgbd {
namespace {

using Rng = std::mt19937_64;

double normal(Rng& r, double mean, double sd) { return std::normal_distribution<double>(mean, sd)(r); }
double uniform(Rng& r) { return std::uniform_real_distribution<double>(0, 1)(r); }
double gamma(Rng& r, double shape, double scale) { return std::gamma_distribution<double>(shape, scale)(r); }
double beta(Rng& r, double mean, double concentration) {
  const double a = gamma(r, mean * concentration, 1), b = gamma(r, (1 - mean) * concentration, 1);
  return a / (a + b);
}

struct Shape {
  std::string name, model;           ///< the registry's shape, and what the model draws
  std::function<double(Rng&)> unit;  ///< one unit's value, computed from its simulated items
};

// The models. Their spreads come from the committed claims runs (results/claims_*, made before this
// registry): unit values of cloud error 0.08-1.97 cm (a log spread of about 1.2), paired per-pair
// differences of a few cm that skew, success-share differences of -0.12 to 0.53 over 19-39 pairs, a gate
// that left 5 of 8 units unchanged, 0.86 outliers per pair, speedups of 1.92-1.97 over 3 repeats.
std::vector<Shape> shapes() {
  return {
      {"mean", "10 places per unit, abs N(0, s_u), s_u log-normal (log sd 1.2)",
       [](Rng& r) {
         const double s = 0.01 * std::exp(normal(r, 0, 1.2));
         double sum = 0;
         for (int i = 0; i < 10; ++i) sum += std::abs(normal(r, 0, s));
         return sum / 10;
       }},
      {"paired_difference",
       "39 pairs, each arm failing 30%, effect skewed (gamma 2) + t(3) noise; median over both estimated",
       [](Rng& r) {
         const double effect = -2 + 3 * (gamma(r, 2, 1) - 2) / std::sqrt(2.0);
         std::vector<double> d;
         for (int i = 0; i < 39; ++i) {
           if (uniform(r) < 0.3 || uniform(r) < 0.3) continue;
           d.push_back(effect + 2 * std::student_t_distribution<double>(3)(r));
         }
         return d.empty() ? 0.0 : median(d);
       }},
      {"paired_difference", "one value per unit: 0 in 60% of units (an idle gate), else N(-3, 8)",
       [](Rng& r) { return uniform(r) < 0.6 ? 0.0 : normal(r, -3, 8); }},
      {"rate", "60 frames, share below a bound, p_u ~ Beta(mean 0.9, concentration 10)",
       [](Rng& r) {
         const double p = beta(r, 0.9, 10);
         int k = 0;
         for (int i = 0; i < 60; ++i) k += uniform(r) < p;
         return k / 60.0;
       }},
      {"rate_difference", "19 pairs, p_b ~ Beta(0.4, 4), p_a = p_b + N(0.15, 0.2) clipped, same pair difficulty",
       [](Rng& r) {
         const double pb = beta(r, 0.4, 4), pa = std::clamp(pb + normal(r, 0.15, 0.2), 0.0, 1.0);
         int d = 0;
         for (int i = 0; i < 19; ++i) {
           const double u = uniform(r);
           d += int(u < pa) - int(u < pb);
         }
         return d / 19.0;
       }},
      {"count_rate", "20 pairs, 20% unmeasured, Poisson(l_u) outliers, l_u ~ Gamma(0.8, mean 0.9)",
       [](Rng& r) {
         const double lambda = gamma(r, 0.8, 0.9 / 0.8);
         double sum = 0;
         int n = 0;
         for (int i = 0; i < 20; ++i) {
           if (uniform(r) < 0.2) continue;
           sum += std::poisson_distribution<int>(lambda)(r);
           ++n;
         }
         return n ? sum / n : 0.0;
       }},
      {"timing_ratio", "3 repeats, r_u ~ N(1.95, 0.03), each repeat x exp(N(0, 0.04)), a 10% burst x 0.7; median",
       [](Rng& r) {
         const double ratio = normal(r, 1.95, 0.03);
         std::vector<double> reps;
         for (int k = 0; k < 3; ++k)
           reps.push_back(ratio * std::exp(normal(r, 0, 0.04)) * (uniform(r) < 0.1 ? 0.7 : 1));
         return median(reps);
       }},
  };
}

constexpr int kExperiments = 2000;

struct Row {
  std::string shape, model;
  size_t n = 0;
  double declared = 0, t_mean = 0, bootstrap3 = NAN;
};

/// The percentile bootstrap of the mean over units (999 resamples): the rule the registry used before.
Interval bootstrap_mean_interval(const std::vector<double>& v, Rng& r) {
  std::uniform_int_distribution<size_t> pick(0, v.size() - 1);
  std::vector<double> means;
  for (int b = 0; b < 999; ++b) {
    double s = 0;
    for (size_t i = 0; i < v.size(); ++i) s += v[pick(r)];
    means.push_back(s / double(v.size()));
  }
  std::sort(means.begin(), means.end());
  return {means[24], means[974]};
}

Row simulate(const Shape& shape, size_t n, uint64_t seed) {
  Rng population(seed);
  std::vector<double> many(100000);
  for (auto& v : many) v = shape.unit(population);
  const double target_median = median(many), target_mean = exact_mean(many);
  Row row{shape.name, shape.model, n};
  Rng r(seed + 1);
  int declared = 0, t = 0, boot = 0;
  for (int e = 0; e < kExperiments; ++e) {
    std::vector<double> units(n);
    for (auto& v : units) v = shape.unit(r);
    const Interval d = claim_interval(units).interval;
    declared += d.lo <= target_median && target_median <= d.hi;
    const Interval ti = t_interval_mean(units);
    t += ti.lo <= target_mean && target_mean <= ti.hi;
    if (n == 3) {
      const Interval b = bootstrap_mean_interval(units, r);
      boot += b.lo <= target_mean && target_mean <= b.hi;
    }
  }
  row.declared = declared / double(kExperiments);
  row.t_mean = t / double(kExperiments);
  if (n == 3) row.bootstrap3 = boot / double(kExperiments);
  return row;
}

/// The unit counts each shape has in the registry (paper/claims), with kMinClaimUnits and, for contrast, 3.
std::map<std::string, std::set<size_t>> unit_counts() {
  std::map<std::string, std::set<size_t>> counts;
  for (const auto& r : load_claims_registries(std::string(RGBD_BENCH_SOURCE_DIR) + "/paper/claims"))
    for (const auto& c : r.claims)
      if (c.untestable.empty()) counts[c.shape].insert(c.units.size());
  for (auto& [shape, ns] : counts) ns.insert({kMinClaimUnits, 3});
  return counts;
}

std::string percent(double x) {
  if (!std::isfinite(x)) return "";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << 100 * x;
  return s.str();
}

TEST(ClaimCoverage, TheDeclaredIntervalCoversAtLeast93PercentAtTheRegistrysUnitCounts) {
  const auto counts = unit_counts();
  ASSERT_FALSE(counts.empty()) << "no testable claim in paper/claims";
  std::string table =
      "| shape | model of a unit | units | declared interval (median) | Student t (mean) | percentile bootstrap "
      "(mean) |\n|---|---|---:|---:|---:|---:|\n";
  uint64_t seed = 20261224;
  std::set<std::string> modelled;
  for (const auto& shape : shapes()) modelled.insert(shape.name);
  for (const auto& [shape, _] : counts) EXPECT_TRUE(modelled.count(shape)) << "no coverage model for shape " << shape;
  for (const auto& shape : shapes()) {
    const auto it = counts.find(shape.name);
    if (it == counts.end()) continue;
    for (size_t n : it->second) {
      const Row row = simulate(shape, n, seed += 10);
      const std::string declared = n >= kMinClaimUnits ? percent(row.declared) : "no interval";
      table += "| " + row.shape + " | " + row.model + " | " + std::to_string(n) + " | " + declared + " | " +
               percent(row.t_mean) + " | " + percent(row.bootstrap3) + " |\n";
      if (n >= kMinClaimUnits)
        EXPECT_GE(row.declared, 0.93) << shape.name << " (" << shape.model << ") at " << n << " units";
      else
        EXPECT_LT(row.declared, 0.93) << "below kMinClaimUnits the declared interval should not be trusted: " << n;
    }
  }
  std::cout << table;
  std::ifstream in(std::string(RGBD_BENCH_SOURCE_DIR) + "/docs/claims-coverage.md");
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_NE(doc.str().find(table), std::string::npos)
      << "docs/claims-coverage.md does not hold this simulation's table; paste the table printed above into it";
}

// The order-statistic bound itself, against the binomial sums it is (Thompson 1936).
TEST(ClaimCoverage, OrderStatisticCoverageIsTheBinomialBound) {
  EXPECT_NEAR(order_statistic_coverage(5, 1), 1 - 2.0 / 32, 1e-12);
  EXPECT_NEAR(order_statistic_coverage(10, 2), 1 - 2 * 11.0 / 1024, 1e-12);
  EXPECT_NEAR(order_statistic_coverage(3, 1), 0.75, 1e-12);
  const UnitInterval ten = claim_interval({5, 1, 9, 3, 7, 2, 8, 4, 10, 6});
  EXPECT_EQ(ten.rank, 2u);  // [x(2), x(9)]: 97.85%; [x(3), x(8)] would be 89.1%
  EXPECT_EQ(ten.interval.lo, 2);
  EXPECT_EQ(ten.interval.hi, 9);
  EXPECT_EQ(ten.median, 5.5);
  const UnitInterval four = claim_interval({1, 2, 3, 4});
  EXPECT_TRUE(std::isnan(four.interval.lo));  // below kMinClaimUnits: no interval
  EXPECT_DOUBLE_EQ(sign_test_min_p(5), 0.0625);
  // Student t: mean 2, s = 1, n = 4: 2 +- 3.182446 / 2.
  const Interval t = t_interval_mean({1, 2, 2, 3} /* s = 0.8165 */);
  EXPECT_NEAR(t.hi - 2, 3.182446305284263 * std::sqrt(2.0 / 3.0) / 2, 1e-9);
}

}  // namespace
}  // namespace rgbd
