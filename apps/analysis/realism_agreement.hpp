#pragma once
// Does the synthetic Kinect rank methods as a second real recording does? The statistic, its uncertainty
// and the decision rule, declared before any test-split number is computed with them
// (docs/realism-agreement.md states the rule and why):
//
//   statistic  Kendall's tau-b (ties handled) between two sequences' rankings of the same methods by their
//              median per-pair rotation error (primary); beside it the median per-pair translation error and
//              the success rate at the bounds, and Spearman's rho for each.
//   agreements synthetic-vs-real: the mean of tau(S, R1) and tau(S, R2); real-vs-real: tau(R1, R2), two
//              disjoint real chunks of the same sensor; synthetic-vs-synthetic: tau(S, S2), two seeds of the
//              same scene and path (the ceiling on the synthetic side); difference = the first minus the second.
//   uncertainty a joint moving-block bootstrap over the pairs: each sequence's pairs fall into blocks of
//              block_s of time (1 s = 30 frames at 30 Hz; the stride offsets of one sequence together), each
//              resample draws every sequence's blocks with replacement, the same blocks for every method of
//              a sequence; methods fixed; 95% percentile intervals over 2000 resamples.
//   decision   on the primary statistic, in this order: underpowered when real-vs-real is below 0.85 or its
//              interval is wider than 0.2; indistinguishable when the difference's interval lies above -0.1;
//              worse than a second real recording when it lies below -0.1; inconclusive when it straddles it.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "harness/metrics/uncertainty.hpp"

namespace rgbd {

/// Kendall's tau-b: (C - D) / sqrt((n0 - ta)(n0 - tb)) over all pairs of items, ties in either ranking
/// counted in ta / tb (scipy.stats.kendalltau's default). NaN for fewer than 2 items or a constant side.
double kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b);

/// One sequence's per-pair outcomes, per method (methods in a fixed order shared by every sequence).
struct SequenceSample {
  std::string name;
  struct Pair {
    int block = 0;
    double rot_deg = 0, trans_cm = 0;
    bool success = false;
  };
  std::vector<std::vector<Pair>> pairs;  ///< per method
  int blocks = 0;                        ///< blocks are 0 .. blocks - 1
  /// Per method, (value, block) sorted by value, for rotation and translation: built on first use, so a
  /// resample's weighted median is one pass instead of a sort.
  mutable std::vector<std::vector<std::pair<double, int>>> sorted_rot, sorted_trans;
};

enum class AgreementStatistic { MedianRotation, MedianTranslation, Success };
inline constexpr AgreementStatistic kAgreementStatistics[] = {
    AgreementStatistic::MedianRotation, AgreementStatistic::MedianTranslation, AgreementStatistic::Success};
const char* statistic_name(AgreementStatistic s);

/// Per method: the statistic over the pairs of the blocks, each counted `weight[block]` times. Success is
/// negated so that, like the errors, smaller ranks better.
std::vector<double> per_method(const SequenceSample& s, AgreementStatistic stat, const std::vector<int>& weight);

struct AgreementSetting {
  double block_s = 1.0;
  int resamples = 2000;
  uint64_t seed = 1;
  double reference_min = 0.85, reference_max_width = 0.2, margin = -0.1;  ///< the decision rule's constants
};

struct AgreementValue {
  double value = 0;
  Interval interval;
};

/// The agreements of one statistic, Kendall and Spearman.
struct StatisticAgreement {
  AgreementStatistic statistic{};
  std::array<AgreementValue, 2> synthetic_real, real_real, difference, synthetic_synthetic;  ///< [0] tau-b, [1] rho
};

/// The decision on the primary statistic (see the file comment).
enum class AgreementDecision { Underpowered, Indistinguishable, Worse, Inconclusive };
const char* decision_text(AgreementDecision d);
AgreementDecision decide(const AgreementValue& real_real, const AgreementValue& difference, const AgreementSetting& s);

/// The agreements of every statistic between synthetic S (and its second seed S2, optional: empty
/// `pairs`) and the real chunks R1, R2.
std::vector<StatisticAgreement> agreements(const SequenceSample& S, const SequenceSample& S2, const SequenceSample& R1,
                                           const SequenceSample& R2, const AgreementSetting& setting);

/// From a results folder's pairs.csv (or pairs.csv.gz): the pairs of the datasets `names` matches (a
/// comma-separated list; a name ending in '*' is a prefix), blocked by target stamp, for `methods` (in
/// that order). InputError naming what is missing.
SequenceSample read_sequence_sample(const std::string& runs_dir, const std::string& names,
                                    const std::vector<std::string>& methods, double block_s);
/// The datasets of pairs.csv (or pairs.csv.gz) the name list matches, in the order they first appear.
std::vector<std::string> datasets_matching(const std::string& runs_dir, const std::string& names);
/// Methods with pairs on every one of the name lists, in pairs.csv order.
std::vector<std::string> common_methods(const std::string& runs_dir, const std::vector<std::string>& name_lists);

struct AgreementInputs {
  std::string runs_dir;
  std::string synthetic, synthetic_repeat, real_a, real_b;  ///< dataset name lists in pairs.csv
};
/// The markdown section: each statistic's agreements with intervals, the difference, the decision, the
/// per-method ranks side by side and each method's median rotation error (its floor) per sequence.
std::string agreement_report(const AgreementInputs& in, const AgreementSetting& setting);

}  // namespace rgbd
