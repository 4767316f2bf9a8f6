// The field's reconstruction metrics (harness/metrics/reconstruction.hpp) on distances whose answers are
// known by hand: accuracy, completion, precision, recall and F-score at thresholds, the spatial blocks, and
// the block bootstrap's intervals (seeded, paired, honest about too few blocks).
#include <gtest/gtest.h>

#include <cmath>

#include "harness/metrics/reconstruction.hpp"

namespace rgbd {
namespace {

TEST(ReconstructionScores, CountHandMadeDistancesBothWays) {
  // Accuracy: 4 samples at 0, 1, 2, 3 cm; completion: 2 at 0.5 and 4 cm.
  const auto s = reconstruction_scores({0.0, 0.01, 0.02, 0.03}, {0.005, 0.04}, {0.01, 0.02, 0.05});
  EXPECT_DOUBLE_EQ(s.accuracy_mean_m, 0.015);
  EXPECT_DOUBLE_EQ(s.accuracy_median_m, 0.015);
  EXPECT_DOUBLE_EQ(s.completion_mean_m, 0.0225);
  // "Within tau" is d < tau: 1 cm is not within 1 cm.
  EXPECT_DOUBLE_EQ(s.precision[0], 0.25);
  EXPECT_DOUBLE_EQ(s.precision[1], 0.5);
  EXPECT_DOUBLE_EQ(s.precision[2], 1.0);
  EXPECT_DOUBLE_EQ(s.recall[0], 0.5);
  EXPECT_DOUBLE_EQ(s.recall[2], 1.0);
  EXPECT_DOUBLE_EQ(s.fscore[0], 2 * 0.25 * 0.5 / 0.75);
  EXPECT_DOUBLE_EQ(fscore(0, 0), 0.0);
  const auto empty = reconstruction_scores({}, {0.01}, {0.02});
  EXPECT_TRUE(std::isnan(empty.accuracy_mean_m));
  EXPECT_DOUBLE_EQ(empty.precision[0], 0.0);
  EXPECT_EQ(threshold_name(0.02), "2cm");
  EXPECT_EQ(reconstruction_thresholds_m(), (std::vector<double>{0.01, 0.02, 0.05}));
}

TEST(SpatialBlocks, OneDenseIdPerCellSharedAcrossPointSets) {
  SpatialBlocks grid(0.5);
  const auto a = grid.ids({{0.1, 0.1, 0.1}, {0.4, 0.2, 0.3}, {0.6, 0.1, 0.1}, {-0.1, 0.1, 0.1}});
  EXPECT_EQ(a, (std::vector<uint32_t>{0, 0, 1, 2}));
  EXPECT_EQ(grid.ids({{0.7, 0.4, 0.0}}), (std::vector<uint32_t>{1}));
  EXPECT_EQ(grid.size(), 3u);
  EXPECT_THROW(SpatialBlocks(0.0), std::invalid_argument);
}

/// Samples spread over `blocks` blocks, each block's distances shifted by its own offset (a spatially
/// correlated error: one misregistered patch per block).
BlockedScores patchy(size_t blocks, double offset_step) {
  BlockedScores s;
  for (uint32_t b = 0; b < blocks; ++b)
    for (int i = 0; i < 50; ++i) {
      const double d = 0.002 * (i % 10) + offset_step * (b % 5);
      s.accuracy_m.push_back(d), s.accuracy_block.push_back(b);
      s.completion_m.push_back(d / 2), s.completion_block.push_back(b);
    }
  return s;
}

TEST(ReconstructionBootstrap, IntervalsHoldTheEstimateAreSeededAndPaired) {
  const auto in = patchy(40, 0.01);
  const std::vector<double> tau = {0.01, 0.02, 0.05};
  const auto point = reconstruction_scores(in.accuracy_m, in.completion_m, tau);
  BootstrapSetting setting;
  setting.blocks = 40;
  setting.seed = 7;
  const auto a = bootstrap_reconstruction({in, in}, tau, setting, {{0, 1}});
  const auto& i = a.scores[0];
  EXPECT_LT(i.accuracy_mean.lo, point.accuracy_mean_m);
  EXPECT_GT(i.accuracy_mean.hi, point.accuracy_mean_m);
  EXPECT_LT(i.accuracy_median.lo, point.accuracy_median_m + 1e-9);
  EXPECT_GT(i.accuracy_median.hi, point.accuracy_median_m - 1e-9);
  EXPECT_LT(i.fscore[1].lo, point.fscore[1]);
  EXPECT_GT(i.fscore[1].hi, point.fscore[1]);
  // The same input twice, drawn together: every difference is exactly zero.
  const auto& d = a.differences.at({0, 1});
  EXPECT_EQ(d.fscore[1].lo, 0.0);
  EXPECT_EQ(d.fscore[1].hi, 0.0);
  EXPECT_EQ(d.accuracy_mean.hi, 0.0);
  // The same seed, the same intervals; another seed, others.
  const auto again = bootstrap_reconstruction({in, in}, tau, setting, {{0, 1}});
  EXPECT_EQ(again.scores[0].accuracy_mean.lo, i.accuracy_mean.lo);
  setting.seed = 8;
  EXPECT_NE(bootstrap_reconstruction({in}, tau, setting).scores[0].accuracy_mean.lo, i.accuracy_mean.lo);
}

TEST(ReconstructionBootstrap, BlocksNotSamplesSetTheWidthAndTooFewGiveNone) {
  const std::vector<double> tau = {0.02};
  BootstrapSetting setting;
  setting.blocks = 40;
  // Without an error that differs between blocks there is nothing to resample: a point interval.
  const auto flat = bootstrap_reconstruction({patchy(40, 0.0)}, tau, setting).scores[0];
  EXPECT_NEAR(flat.accuracy_mean.hi - flat.accuracy_mean.lo, 0.0, 1e-12);
  // Blockwise offsets spread it, and four times the blocks halve the width, near enough.
  const auto few = bootstrap_reconstruction({patchy(40, 0.01)}, tau, setting).scores[0];
  setting.blocks = 160;
  const auto many = bootstrap_reconstruction({patchy(160, 0.01)}, tau, setting).scores[0];
  const double w40 = few.accuracy_mean.hi - few.accuracy_mean.lo, w160 = many.accuracy_mean.hi - many.accuracy_mean.lo;
  EXPECT_GT(w40, 0.002);
  EXPECT_NEAR(w160 / w40, 0.5, 0.12);
  setting.blocks = 1;
  const auto none = bootstrap_reconstruction({patchy(1, 0.01)}, tau, setting).scores[0];
  EXPECT_TRUE(std::isnan(none.fscore[0].lo));
  BlockedScores bad = patchy(2, 0.0);
  bad.accuracy_block.pop_back();
  setting.blocks = 2;
  EXPECT_THROW(bootstrap_reconstruction({bad}, tau, setting), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd
