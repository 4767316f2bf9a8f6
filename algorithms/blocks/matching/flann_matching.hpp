#pragma once
// Descriptor matching through FLANN (Muja & Lowe, VISAPP 2009) via cv::FlannBasedMatcher, as paper 003
// does, followed by Lowe's ratio test (IJCV 2004, sec. 7.1) and, for SURF, the sign-of-Laplacian check
// (Bay et al. 2008, sec. 4.3).
//
// FLANN's index is its exact linear one: FLANN's randomised kd-trees draw their split dimensions from
// the process-wide std::rand(), so their approximate answers would depend on which threads happened to
// build indices at the same time, and rgbd-bench promises the same numbers for any thread count. Its answer
// is computed by linear_knn_l2 (linear_knn.hpp), which gives the same neighbours and distances faster.
#include <vector>

#include <opencv2/core.hpp>

namespace rgbd::blocks {

struct FlannRatioMatcher {
  struct Setting {
    double ratio = 0.8;          ///< keep a match when nearest < ratio x second nearest; >= 1 disables
    bool same_laplacian = true;  ///< SURF: only keypoints whose class_id (Laplacian sign) agree can match
  };
  Setting setting;

  /// For each query descriptor (CV_32F rows) its nearest train descriptor, filtered as above.
  std::vector<cv::DMatch> match(const cv::Mat& query, const std::vector<cv::KeyPoint>& query_keypoints,
                                const cv::Mat& train, const std::vector<cv::KeyPoint>& train_keypoints) const;
};

}  // namespace rgbd::blocks
