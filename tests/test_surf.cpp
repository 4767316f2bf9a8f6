// SURF (algorithms/blocks/features/surf.*): box filters against hand-computed values, detection and
// description under known image transforms (compared with OpenCV's SIFT on the same images),
// descriptor invariances, the cv::Feature2D interface, and degenerate images.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <opencv2/features2d.hpp>

#include "algorithms/blocks/features/surf.hpp"
#include "algorithms/blocks/features/surf_integral.hpp"
#include "tests/feature_eval.hpp"

using namespace rgbd;
using rgbd::testing::score_features;
using rgbd::testing::warp;

namespace {

blocks::Features2D surf_features(const cv::Mat& g) { return blocks::Surf{}.detect_and_describe(g); }
blocks::Features2D sift_features(const cv::Mat& g) { return blocks::SiftDetector{}.detect_and_describe(g); }

void print(const char* what, const char* name, const rgbd::testing::FeatureScores& s) {
  std::printf("%-22s %-5s keypoints %4d/%4d  repeatability %.3f  matching score %.3f  precision %.3f\n", what, name,
              s.keypoints_a, s.keypoints_b, s.repeatability, s.matching_score, s.precision);
}

}  // namespace

TEST(Surf, BoxSecondDerivativesMatchHandComputedValues) {
  // f(x, y) = (x - 8)^2: each row of the +1 -2 +1 lobes (width l) sums to 2 l^3, over 2l - 1 rows,
  // normalised by L^2 = 9 l^2. Dyy and Dxy vanish.
  cv::Mat img(17, 17, CV_8U);
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 17; ++x) img.at<uchar>(y, x) = uchar((x - 8) * (x - 8));
  const blocks::surf_detail::IntegralImage ii(img);
  float dxx, dyy, dxy;
  blocks::surf_detail::second_derivatives(ii, 8, 8, 9, dxx, dyy, dxy);
  const double l = 3;
  EXPECT_NEAR(dxx, 2 * l * l * l * (2 * l - 1) / (9 * l * l), 1e-5);
  EXPECT_FLOAT_EQ(dyy, 0.f);
  EXPECT_FLOAT_EQ(dxy, 0.f);
  // Haar wavelet of half-width h on a ramp f = 3x: each column pair across the centre differs by
  // 3 (2k), k = 1..h, summed over 2h + 1 rows: 3 h (h + 1) (2h + 1); dy = 0.
  cv::Mat ramp(20, 20, CV_8U);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) ramp.at<uchar>(y, x) = uchar(3 * x);
  const blocks::surf_detail::IntegralImage ir(ramp);
  float dx, dy;
  ir.haar(10, 10, 2, dx, dy);
  EXPECT_FLOAT_EQ(dx, 3.f * 2 * 3 * 5);
  EXPECT_FLOAT_EQ(dy, 0.f);
}

cv::Mat gaussian_blob(double sigma0, double peak) {
  cv::Mat img(320, 320, CV_8U);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const double r2 = (x - 160) * (x - 160) + (y - 150) * (y - 150);
      img.at<uchar>(y, x) = cv::saturate_cast<uchar>(128 + peak * std::exp(-r2 / (2 * sigma0 * sigma0)));
    }
  return img;
}

TEST(Surf, GaussianBlobIsFoundAtItsCentreWithScaleProportionalToItsSize) {
  // For a Gaussian blob of sigma_0 the scale-normalised det of Gaussian derivatives peaks at
  // sigma = sigma_0. SURF's box filters peak at the nominal s = 1.2 L / 9 ~ 0.7 sigma_0 (an exhaustive
  // sweep over L gives 0.67-0.73 for sigma_0 = 3..10): the box approximation's scale is nominal, as in
  // OpenCV's SURF, which uses the same mapping. What matters for matching is proportionality.
  double s_of[2];
  const double sigmas[2] = {4.0, 8.0};
  for (int i = 0; i < 2; ++i) {
    const auto kps = blocks::Surf{}.detect_blobs(gaussian_blob(sigmas[i], 100));
    ASSERT_FALSE(kps.empty());
    const cv::KeyPoint& best = kps.front();
    EXPECT_NEAR(best.pt.x, 160, 0.5);
    EXPECT_NEAR(best.pt.y, 150, 0.5);
    EXPECT_EQ(best.class_id, -1) << "a bright blob has a negative Laplacian";
    s_of[i] = 1.2 * best.size / 9;
    EXPECT_GT(s_of[i] / sigmas[i], 0.6);
    EXPECT_LT(s_of[i] / sigmas[i], 0.85);
    // A dark blob: the same blob with the opposite sign.
    const auto kd = blocks::Surf{}.detect_blobs(gaussian_blob(sigmas[i], -100));
    ASSERT_FALSE(kd.empty());
    EXPECT_EQ(kd.front().class_id, 1);
  }
  EXPECT_NEAR(s_of[1] / s_of[0], 2.0, 0.3);
}

TEST(Surf, ScoresUnderKnownTransforms) {
  const cv::Mat img = rgbd::testing::textured_grey();
  struct Case {
    const char* name;
    double angle, scale, gain, bias;
  };
  for (const Case c :
       {Case{"rotation 30 deg", 30, 1, 1, 0}, Case{"rotation 90 deg", 90, 1, 1, 0}, Case{"scale 1.5", 0, 1.5, 1, 0},
        Case{"scale 0.7", 0, 0.7, 1, 0}, Case{"brightness x0.6 + 40", 0, 1, 0.6, 40}}) {
    const auto pair = warp(img, c.angle, c.scale, c.gain, c.bias);
    const auto surf = score_features(pair, surf_features);
    const auto sift = score_features(pair, sift_features);
    print(c.name, "SURF", surf);
    print(c.name, "SIFT", sift);
    EXPECT_GT(surf.keypoints_a, 100) << c.name;
    EXPECT_GT(surf.repeatability, 0.6) << c.name;
    EXPECT_GT(surf.matching_score, 0.4) << c.name;
    EXPECT_GT(surf.precision, 0.9) << c.name;
  }
}

TEST(Surf, DescriptorFollowsExactRotationAndIgnoresContrast) {
  cv::Mat img = rgbd::testing::textured_grey(11) / 3 + 20;  // 20..105: room for x2 + 10 without clipping
  blocks::Surf::Setting low;
  low.hessian_threshold = 10;  // a third of the contrast: det(H) falls by 9
  const blocks::Surf surf{low};
  auto kps = surf.detect_blobs(img);
  kps.erase(std::remove_if(kps.begin(), kps.end(),
                           [&](const cv::KeyPoint& k) {
                             const float m = 12 * 1.2f * k.size / 9 + 4;  // 20s window + Haar, inside
                             return k.pt.x < m || k.pt.y < m || k.pt.x > img.cols - m || k.pt.y > img.rows - m;
                           }),
            kps.end());
  ASSERT_GT(kps.size(), 50u);
  kps.resize(50);
  auto kps_contrast = kps;
  const cv::Mat d = surf.describe(img, kps);
  // Gain and offset: Haar responses scale by the gain, unit normalisation removes it (sec. 4.3).
  const cv::Mat d_contrast = surf.describe(img * 2 + 10, kps_contrast);
  EXPECT_LT(cv::norm(d, d_contrast, cv::NORM_INF), 1e-5);
  for (int i = 0; i < d.rows; ++i) EXPECT_NEAR(cv::norm(d.row(i)), 1.0, 1e-5);
  // A 90 degree rotation without resampling: a keypoint at (x, y) moves to (rows - 1 - y, x) and its
  // orientation turns by +90 degrees in image axes; the descriptor stays the same.
  cv::Mat rotated;
  cv::rotate(img, rotated, cv::ROTATE_90_CLOCKWISE);
  std::vector<cv::KeyPoint> kr;
  for (const auto& k : kps) kr.emplace_back(float(img.rows - 1) - k.pt.y, k.pt.x, k.size, -1.f, 0.f, 0, k.class_id);
  const cv::Mat dr = surf.describe(rotated, kr);
  int close = 0;
  for (size_t i = 0; i < kps.size(); ++i) {
    const double turn = std::fmod(kr[i].angle - kps[i].angle + 720.0, 360.0);
    if (std::abs(turn - 90.0) < 0.01 && cv::norm(d.row(int(i)), dr.row(int(i))) < 1e-4) ++close;
  }
  // Exact up to a rounding tie (the wavelets are centred on pixels; measured: 50 of 50).
  EXPECT_GE(close, 48) << "of 50 keypoints, orientation +90 deg and the same descriptor";
}

TEST(Surf, UprightAndExternalKeypoints) {
  const cv::Mat img = rgbd::testing::textured_grey(5);
  blocks::Surf::Setting s;
  s.upright = true;
  const auto f = blocks::Surf{s}.detect_and_describe(img);
  ASSERT_GT(f.keypoints.size(), 100u);
  for (const auto& k : f.keypoints) ASSERT_EQ(k.angle, 0.f);
  // Harris corners (paper 004) described with SURF: sizes default to the 9x9 scale, Laplacian computed.
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(img, corners, 300, 0.01, 5, cv::noArray(), 3, /*useHarris=*/true);
  std::vector<cv::KeyPoint> kps;
  for (const auto& c : corners) kps.emplace_back(c, 0.f);
  const cv::Mat d = blocks::Surf{}.describe(img, kps);
  ASSERT_EQ(d.rows, int(corners.size()));
  ASSERT_EQ(d.cols, 64);
  for (const auto& k : kps) {
    EXPECT_EQ(k.size, 9.f);
    EXPECT_TRUE(k.class_id == 1 || k.class_id == -1);
    EXPECT_GE(k.angle, 0.f);
    EXPECT_LT(k.angle, 360.f);
  }
}

TEST(Surf, WorksAsAnOpenCvFeature2D) {
  const cv::Mat img = rgbd::testing::textured_grey(3);
  cv::Ptr<cv::Feature2D> surf = cv::makePtr<blocks::Surf>();
  cv::Mat mask = cv::Mat::zeros(img.size(), CV_8U);
  mask(cv::Rect(0, 0, img.cols / 2, img.rows)).setTo(255);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  surf->detectAndCompute(img, mask, kps, desc);
  ASSERT_GT(kps.size(), 50u);
  for (const auto& k : kps) EXPECT_LT(k.pt.x, img.cols / 2 + 0.5f);
  EXPECT_EQ(desc.type(), CV_32F);
  EXPECT_EQ(desc.cols, surf->descriptorSize());
  // FLANN and brute-force matchers accept the descriptors; an image matches itself exactly.
  std::vector<cv::DMatch> flann, bf;
  cv::FlannBasedMatcher().match(desc, desc, flann);
  cv::BFMatcher(surf->defaultNorm()).match(desc, desc, bf, blocks::same_laplacian_mask(kps, kps));
  ASSERT_EQ(bf.size(), kps.size());
  int self = 0;
  for (const auto& m : bf) self += m.queryIdx == m.trainIdx;
  EXPECT_EQ(self, int(kps.size()));
  EXPECT_EQ(flann.size(), kps.size());
  // Same image, same keypoints and descriptors: nothing depends on state or threads.
  std::vector<cv::KeyPoint> again;
  cv::Mat desc2;
  surf->detectAndCompute(img, mask, again, desc2);
  ASSERT_EQ(again.size(), kps.size());
  EXPECT_EQ(cv::norm(desc, desc2, cv::NORM_INF), 0.0);
}

TEST(Surf, LaplacianMaskAllowsOnlySameSign) {
  std::vector<cv::KeyPoint> q(2), t(3);
  q[0].class_id = 1, q[1].class_id = -1;
  t[0].class_id = -1, t[1].class_id = 1, t[2].class_id = 1;
  const cv::Mat m = blocks::same_laplacian_mask(q, t);
  ASSERT_EQ(m.rows, 2);
  ASSERT_EQ(m.cols, 3);
  EXPECT_EQ(m.at<uchar>(0, 0), 0);
  EXPECT_EQ(m.at<uchar>(0, 1), 1);
  EXPECT_EQ(m.at<uchar>(1, 0), 1);
  EXPECT_EQ(m.at<uchar>(1, 2), 0);
}

TEST(Surf, FlatEmptyAndTinyImagesGiveNoKeypoints) {
  const blocks::Surf surf;
  EXPECT_TRUE(surf.detect_and_describe(cv::Mat()).keypoints.empty());
  EXPECT_TRUE(surf.detect_and_describe(cv::Mat(480, 640, CV_8U, cv::Scalar(128))).keypoints.empty());
  EXPECT_TRUE(surf.detect_and_describe(cv::Mat(5, 7, CV_8U, cv::Scalar(3))).keypoints.empty());
  const auto f = surf.detect_and_describe(cv::Mat(480, 640, CV_8U, cv::Scalar(0)));
  EXPECT_TRUE(f.keypoints.empty());
  EXPECT_EQ(f.descriptors.rows, 0);
  EXPECT_THROW(surf.detect_blobs(cv::Mat(10, 10, CV_32F, cv::Scalar(0))), std::invalid_argument);
}
