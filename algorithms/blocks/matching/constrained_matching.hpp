#pragma once
// Paper 004's constrained matching (sec. 5, eqs 6-9): from mutual best descriptor matches between frame
// k (target) and k+1 (source), keep a match (X(k)_i, X(k+1)_i) only if
//   eq 7: each of X(k)_i's `neighbours` nearest matched features in image k has its match within
//         delta_N pixels of X(k+1)_i,
//   eq 8: the same from image k+1 back to image k (C^-1),
//   eq 9: |Depth(X(k+1)_i) - Depth(X(k)_i)| <= delta_D (both depths valid).
// The neighbours are searched among the features that have a mutual match (the star graph of sec. 5
// needs each neighbour's correspondence C(.)). `position` is the paper's test as written: the
// neighbour's match lies near the feature's match; `displacement` (not in the paper) compares the two
// displacements instead, which does not depend on how far apart the neighbours are.
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

namespace rgbd::blocks {

struct ConstrainedMatcher {
  struct Setting {
    int neighbours = 3;                  ///< the paper's "three nearest neighbours"
    double neighbour_threshold_px = 60;  ///< delta_N; the paper gives no value (see the method's param help)
    double depth_threshold_m = 0.10;     ///< delta_D; the paper gives no value
    enum class NeighbourTest { Position, Displacement };
    NeighbourTest neighbour_test = NeighbourTest::Position;  ///< eqs 7-8 as written, or the neighbours' displacement
  };
  struct Result {
    std::vector<cv::DMatch> kept;  ///< query = source (k+1), train = target (k)
    size_t after_neighbour = 0;    ///< matches that passed eqs 7-8 (before eq 9)
  };
  Setting setting;

  /// `matches`: mutual best matches, queryIdx into source_kp, trainIdx into target_kp; depths per
  /// keypoint in metres (0 or NaN = none).
  Result filter(const std::vector<cv::DMatch>& matches, const std::vector<cv::KeyPoint>& source_kp,
                const std::vector<cv::KeyPoint>& target_kp, const std::vector<float>& source_depth,
                const std::vector<float>& target_depth) const;
};

}  // namespace rgbd::blocks
