// associate.py semantics (docs/metrics.md, "Matching stamps") and TUM list parsing.
#include <fstream>

#include <gtest/gtest.h>

#include "harness/core/error.hpp"
#include "harness/io/tum_lists.hpp"
#include "test_support.hpp"

using namespace rgbd;

TEST(Associate, GreedyByDifferenceNotByOrder) {
  // b = 1.011 is closer to a = 1.02 (0.009) than a = 1.00 (0.011): greedy-by-difference gives it to 1.02,
  // then 1.00 takes nothing else within 0.02 except 1.011 (used), so 1.00 stays unmatched.
  const std::vector<double> first{1.00, 1.02}, second{1.011};
  const auto m = associate(first, second, 0.0, 0.02);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].first, 1u);
  EXPECT_EQ(m[0].second, 0u);
}

TEST(Associate, StrictlyLessThanMaxDifference) {
  const std::vector<double> first{0.0, 1.0}, second{0.25, 1.5};
  // |0.0 - 0.25| = 0.25 is not < 0.25; |1.0 - 1.5| = 0.5 is not < 0.5.
  EXPECT_TRUE(associate(first, second, 0.0, 0.25).empty());
  EXPECT_EQ(associate(first, second, 0.0, 0.26).size(), 1u);
  EXPECT_EQ(associate(first, second, 0.0, 0.51).size(), 2u);
}

TEST(Associate, OneToOneAndSortedByFirst) {
  const std::vector<double> first{0.0, 0.1, 0.2, 0.3}, second{0.31, 0.19, 0.11, 0.01};
  std::vector<double> sorted_second = second;
  std::sort(sorted_second.begin(), sorted_second.end());
  const auto m = associate(first, sorted_second, 0.0, 0.02);
  ASSERT_EQ(m.size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(m[k].first, k);
    EXPECT_EQ(m[k].second, k);
  }
}

TEST(Associate, TieBrokenBySmallerFirstStamp) {
  // a = 0.9 and a = 1.1 are both 0.1 from b = 1.0: the script's tuple sort takes the smaller a.
  const auto m = associate({0.9, 1.1}, {1.0}, 0.0, 0.2);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].first, 0u);
}

TEST(Associate, OffsetIsAddedToSecond) {
  const auto m = associate({10.0}, {9.5}, 0.5, 0.02);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(associate({10.0}, {9.5}, 0.0, 0.02).empty());
}

TEST(TumList, ParsesCommentsCommasTabsAndKeepsLastDuplicate) {
  const std::string dir = test::scratch_dir("lists");
  const std::string path = dir + "/rgb.txt";
  std::ofstream(path) << "# comment\n2.0,rgb/b.png\n1.0\trgb/a.png\n\n2.0 rgb/b2.png\nlonely\n";
  const auto list = read_tum_list(path, 1);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_DOUBLE_EQ(list[0].stamp, 1.0);
  EXPECT_EQ(list[0].fields[0], "rgb/a.png");
  EXPECT_EQ(list[1].fields[0], "rgb/b2.png");  // repeated stamp: the last line wins (the script's dict)
}

TEST(TumList, MalformedStampNamesFileAndLine) {
  const std::string path = test::scratch_dir("bad") + "/groundtruth.txt";
  std::ofstream(path) << "# ok\n1.0 0 0 0 0 0 0 1\nabc 0 0 0 0 0 0 1\n";
  try {
    read_tum_list(path, 7);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3"), std::string::npos) << e.what();
  }
}

TEST(TumList, TooFewFieldsIsAnError) {
  const std::string path = test::scratch_dir("short") + "/groundtruth.txt";
  std::ofstream(path) << "1.0 0 0 0\n";
  EXPECT_THROW(read_tum_list(path, 7), InputError);
}

TEST(TumList, MissingFileIsAnError) { EXPECT_THROW(read_tum_list("/nonexistent/rgb.txt", 1), InputError); }
