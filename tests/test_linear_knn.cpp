// linear_knn_l2 (algorithms/blocks/matching/linear_knn.hpp) against the library answer it stands for,
// cv::FlannBasedMatcher with FLANN's linear index: the same neighbours, in the same order, at the same distances
// to the bit, on random, tied and real SURF descriptors, and FlannRatioMatcher's matches through it.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include <opencv2/features2d.hpp>
#include <opencv2/flann.hpp>
#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/features/surf.hpp"
#include "algorithms/blocks/matching/flann_matching.hpp"
#include "algorithms/blocks/matching/linear_knn.hpp"

using namespace rgbd;

namespace {

std::vector<std::vector<cv::DMatch>> flann_knn(const cv::Mat& query, const cv::Mat& train, int k) {
  std::vector<std::vector<cv::DMatch>> knn;
  cv::FlannBasedMatcher(cv::makePtr<cv::flann::LinearIndexParams>()).knnMatch(query, train, knn, k);
  return knn;
}

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

/// Every list, match and field equal; distances compared as bit patterns. Returns the number of matches compared.
size_t expect_same(const std::vector<std::vector<cv::DMatch>>& want, const std::vector<std::vector<cv::DMatch>>& got,
                   const std::string& what) {
  EXPECT_EQ(got.size(), want.size()) << what;
  size_t compared = 0;
  for (size_t i = 0; i < std::min(want.size(), got.size()); ++i) {
    EXPECT_EQ(got[i].size(), want[i].size()) << what << ", query " << i;
    for (size_t j = 0; j < std::min(want[i].size(), got[i].size()); ++j, ++compared) {
      const cv::DMatch &w = want[i][j], &g = got[i][j];
      EXPECT_EQ(g.queryIdx, w.queryIdx) << what << ", query " << i << " rank " << j;
      EXPECT_EQ(g.trainIdx, w.trainIdx) << what << ", query " << i << " rank " << j;
      EXPECT_EQ(g.imgIdx, w.imgIdx) << what << ", query " << i << " rank " << j;
      EXPECT_EQ(bits(g.distance), bits(w.distance))
          << what << ", query " << i << " rank " << j << ": " << g.distance << " vs " << w.distance;
    }
  }
  return compared;
}

cv::Mat random_rows(int rows, int cols, std::mt19937& rng, bool coarse) {
  cv::Mat m(rows, cols, CV_32F);
  std::uniform_real_distribution<float> fine(-1.f, 1.f);
  std::uniform_int_distribution<int> level(0, 2);  // coarse: values 0, 0.25, 0.5, so many distances tie
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m.at<float>(r, c) = coarse ? 0.25f * float(level(rng)) : fine(rng);
  return m;
}

blocks::Features2D surf_of(const cv::Mat& grey) { return blocks::Surf{}.detect_and_describe(grey); }

cv::Mat textured_image(uint32_t seed) {
  cv::Mat noise(240, 320, CV_8U);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, cv::Size(), 2.5);
  cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
  return smooth;
}

}  // namespace

TEST(LinearKnn, GivesFlannsLinearIndexAnswerToTheBitOnRandomDescriptors) {
  std::mt19937 rng(17);
  size_t compared = 0;
  // Train sizes below, at and past one block of eight rows; columns with and without a remainder of 4.
  for (int cols : {1, 3, 61, 64, 128})
    for (int train_rows : {1, 7, 8, 9, 37, 300})
      for (int k : {1, 2, 8}) {
        const cv::Mat query = random_rows(40, cols, rng, false), train = random_rows(train_rows, cols, rng, false);
        const int kk = std::min(k, train_rows);
        compared += expect_same(flann_knn(query, train, kk), blocks::linear_knn_l2(query, train, kk),
                                "cols " + std::to_string(cols) + " train " + std::to_string(train_rows));
      }
  EXPECT_GT(compared, 10000u);
}

TEST(LinearKnn, OrdersTiedDistancesAsFlannDoes) {
  std::mt19937 rng(5);
  for (int cols : {4, 6, 64}) {
    cv::Mat train = random_rows(120, cols, rng, true);
    train.row(3).copyTo(train.row(50));  // exact duplicates: equal distances to every query
    train.row(3).copyTo(train.row(119));
    cv::Mat query = random_rows(60, cols, rng, true);
    train.row(3).copyTo(query.row(0));  // a query at distance 0 from three train rows
    for (int k : {2, 5, 8})
      expect_same(flann_knn(query, train, k), blocks::linear_knn_l2(query, train, k),
                  "tied, cols " + std::to_string(cols));
  }
}

TEST(LinearKnn, GivesFlannsAnswerOnSurfDescriptorsAndTheRatioMatchesFollow) {
  const auto a = surf_of(textured_image(1)), b = surf_of(textured_image(2));
  ASSERT_GT(a.descriptors.rows, 100);
  ASSERT_GT(b.descriptors.rows, 100);
  for (int k : {2, 8})
    expect_same(flann_knn(a.descriptors, b.descriptors, k), blocks::linear_knn_l2(a.descriptors, b.descriptors, k),
                "SURF");
  // FlannRatioMatcher's kept matches, as the library's neighbours give them (flann_matching.cpp's filter).
  for (bool laplacian : {true, false}) {
    blocks::FlannRatioMatcher matcher;
    matcher.setting.same_laplacian = laplacian;
    const auto kept = matcher.match(a.descriptors, a.keypoints, b.descriptors, b.keypoints);
    std::vector<cv::DMatch> want;
    for (const auto& candidates : flann_knn(a.descriptors, b.descriptors, laplacian ? 8 : 2)) {
      std::vector<cv::DMatch> same;
      for (const auto& m : candidates)
        if (!laplacian || a.keypoints[m.queryIdx].class_id == b.keypoints[m.trainIdx].class_id) same.push_back(m);
      if (same.empty()) continue;
      if (same.size() > 1 && !(same[0].distance < 0.8 * same[1].distance)) continue;
      want.push_back(same[0]);
    }
    ASSERT_FALSE(want.empty());
    expect_same({want}, {kept}, laplacian ? "ratio + Laplacian" : "ratio");
  }
}

TEST(LinearKnn, LeavesInputsThatAreNotFiniteToTheLibrary) {
  std::mt19937 rng(3);
  cv::Mat query = random_rows(10, 16, rng, false), train = random_rows(20, 16, rng, false);
  query.at<float>(2, 5) = std::numeric_limits<float>::quiet_NaN();
  train.at<float>(7, 1) = std::numeric_limits<float>::infinity();
  expect_same(flann_knn(query, train, 2), blocks::linear_knn_l2(query, train, 2), "not finite");
}
