// The realism report's rank statistics (harness/analysis/realism.hpp) against hand-computed values.
#include <cmath>

#include <gtest/gtest.h>

#include "harness/analysis/realism.hpp"

using namespace rgbd;

TEST(Realism, SpearmanRhoUsesAverageRanksForTies) {
  // b's ranks with the tie of the two 7s shared: 1, 2, 3.5, 5, 3.5. Pearson against 1..5: 8 / sqrt(10 * 9.5),
  // which is scipy.stats.spearmanr's 0.8207826816681233.
  EXPECT_NEAR(spearman_rho({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}), 0.8207826816681233, 1e-12);
  EXPECT_NEAR(spearman_rho({1, 2, 3, 4}, {40, 30, 20, 10}), -1.0, 1e-12);
  EXPECT_NEAR(spearman_rho({0.1, 5, 7, 1e9}, {1, 2, 3, 4}), 1.0, 1e-12);  // ranks, not values
  EXPECT_TRUE(std::isnan(spearman_rho({1, 2}, {1, 2})));                 // too few
  EXPECT_TRUE(std::isnan(spearman_rho({3, 3, 3}, {1, 2, 3})));           // constant
  EXPECT_TRUE(std::isnan(spearman_rho({1, 2, 3}, {1, 2})));              // lengths differ
}

TEST(Realism, SpearmanIntervalIsFishersZWithTheFiellerVariance) {
  // z = atanh(rho), se = sqrt(1.06 / (n - 3)), bounds tanh(z -+ 1.96 se); numpy gives these for n = 5.
  const auto ci = spearman_interval(0.8207826816681233, 5);
  EXPECT_NEAR(ci[0], -0.2614742947740347, 1e-9);
  EXPECT_NEAR(ci[1], 0.9887201168980254, 1e-9);
  EXPECT_TRUE(std::isnan(spearman_interval(0.5, 4)[0]));
}
