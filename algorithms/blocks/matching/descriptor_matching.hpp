#pragma once
// Descriptor matching by exhaustive nearest neighbour (cv::BFMatcher: exact and deterministic, which an
// approximate FLANN index is not) with an absolute distance threshold and optional mutual check.
#include <vector>

#include <opencv2/core.hpp>

namespace rgbd::blocks {

struct ThresholdMatcher {
  struct Setting {
    double max_distance = 1e30;  ///< keep a match only if its distance is below this (paper 002 eq 6: delta)
    bool mutual = false;         ///< also require the query to be the train's nearest neighbour
    int norm = cv::NORM_L2;      ///< NORM_L2 for SIFT/SURF, NORM_HAMMING for binary descriptors
  };
  Setting setting;

  /// For each query descriptor its nearest train descriptor, kept if closer than max_distance.
  std::vector<cv::DMatch> match(const cv::Mat& query, const cv::Mat& train) const;
};

}  // namespace rgbd::blocks
