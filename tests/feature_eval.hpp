#pragma once
// Repeatability and matching score of a 2D feature under a known image transform (after Mikolajczyk &
// Schmid's protocol, simplified to a known affine map): shared by the SURF tests and the benchmark.
#include <cmath>
#include <vector>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/features/sift_features.hpp"
#include "harness/synth/texture.hpp"

namespace rgbd::testing {

/// A 640x480 grey image of the project's procedural texture: blobs and corners at many scales.
inline cv::Mat textured_grey(uint64_t seed = 7, int w = 640, int h = 480) {
  cv::Mat grey;
  cv::cvtColor(synth::make_surface_texture(w, h, 0.004, seed), grey, cv::COLOR_BGR2GRAY);
  return grey;
}

struct WarpedPair {
  cv::Mat a, b;
  cv::Mat A_to_B;  ///< 2x3 affine, pixel coordinates
};

/// b = a rotated by angle_deg about the centre and scaled, then brightness * gain + bias.
inline WarpedPair warp(const cv::Mat& a, double angle_deg, double scale, double gain = 1, double bias = 0) {
  WarpedPair p;
  p.a = a;
  p.A_to_B = cv::getRotationMatrix2D(cv::Point2f(a.cols / 2.f, a.rows / 2.f), angle_deg, scale);
  cv::warpAffine(a, p.b, p.A_to_B, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  p.b.convertTo(p.b, CV_8U, gain, bias);
  return p;
}

struct FeatureScores {
  double repeatability = 0;   ///< keypoints re-detected within 2.5 px / min(count A, count B), common region
  double matching_score = 0;  ///< correct mutual ratio-test matches / min(count A, count B)
  double precision = 0;       ///< correct / all ratio-test matches
  int keypoints_a = 0, keypoints_b = 0, matches = 0, correct = 0;
};

inline cv::Point2f apply(const cv::Mat& M, const cv::Point2f& p) {
  return {float(M.at<double>(0, 0) * p.x + M.at<double>(0, 1) * p.y + M.at<double>(0, 2)),
          float(M.at<double>(1, 0) * p.x + M.at<double>(1, 1) * p.y + M.at<double>(1, 2))};
}

/// Scores a detector+descriptor (`detect`: grey -> blocks::Features2D) on a warped pair. Only keypoints
/// of a whose image under A_to_B lies at least `margin` inside b count, and vice versa
/// (BORDER_REFLECT content near the border is not a transform of a).
template <class Detect>
FeatureScores score_features(const WarpedPair& p, Detect detect, double margin = 40, double tol_px = 2.5) {
  const blocks::Features2D fa = detect(p.a), fb = detect(p.b);
  cv::Mat B_to_A;
  cv::invertAffineTransform(p.A_to_B, B_to_A);
  auto inside = [&](const cv::Point2f& q, const cv::Mat& img) {
    return q.x >= margin && q.y >= margin && q.x < img.cols - margin && q.y < img.rows - margin;
  };
  std::vector<int> ia, ib;
  for (int i = 0; i < int(fa.keypoints.size()); ++i)
    if (inside(fa.keypoints[i].pt, p.a) && inside(apply(p.A_to_B, fa.keypoints[i].pt), p.b)) ia.push_back(i);
  for (int j = 0; j < int(fb.keypoints.size()); ++j)
    if (inside(fb.keypoints[j].pt, p.b) && inside(apply(B_to_A, fb.keypoints[j].pt), p.a)) ib.push_back(j);
  FeatureScores s;
  s.keypoints_a = int(ia.size());
  s.keypoints_b = int(ib.size());
  const double denom = std::max(1, std::min(s.keypoints_a, s.keypoints_b));
  // One-to-one: a keypoint is repeated when the other image has one within tol_px of its mapped
  // position; the smaller of the two directions' counts is used, so no keypoint counts twice.
  auto count_repeated = [&](const std::vector<int>& from, const std::vector<cv::KeyPoint>& kf, const cv::Mat& M,
                            const std::vector<int>& to, const std::vector<cv::KeyPoint>& kt) {
    int n = 0;
    for (int i : from) {
      const cv::Point2f q = apply(M, kf[i].pt);
      for (int j : to)
        if (cv::norm(q - kt[j].pt) < tol_px) {
          ++n;
          break;
        }
    }
    return n;
  };
  const int repeated = std::min(count_repeated(ia, fa.keypoints, p.A_to_B, ib, fb.keypoints),
                                count_repeated(ib, fb.keypoints, B_to_A, ia, fa.keypoints));
  s.repeatability = repeated / denom;
  if (fa.descriptors.empty() || fb.descriptors.empty()) return s;
  cv::Mat da, db;
  for (int i : ia) da.push_back(fa.descriptors.row(i));
  for (int j : ib) db.push_back(fb.descriptors.row(j));
  // Ratio test (Lowe 2004, 0.8) plus a mutual check, so the matches are one-to-one.
  std::vector<std::vector<cv::DMatch>> knn;
  std::vector<cv::DMatch> back;
  cv::BFMatcher(cv::NORM_L2).knnMatch(da, db, knn, 2);
  cv::BFMatcher(cv::NORM_L2).match(db, da, back);
  for (const auto& m : knn) {
    if (m.size() < 2 || m[0].distance >= 0.8f * m[1].distance) continue;
    if (back[m[0].trainIdx].trainIdx != m[0].queryIdx) continue;
    ++s.matches;
    const cv::Point2f q = apply(p.A_to_B, fa.keypoints[ia[m[0].queryIdx]].pt);
    if (cv::norm(q - fb.keypoints[ib[m[0].trainIdx]].pt) < 3.0) ++s.correct;
  }
  s.matching_score = s.correct / denom;
  s.precision = s.matches ? double(s.correct) / s.matches : 0;
  return s;
}

}  // namespace rgbd::testing
