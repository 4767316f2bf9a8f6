#pragma once
// The k nearest train descriptors of each query descriptor by exhaustive L2 search: the answer of FLANN's
// linear index through cv::FlannBasedMatcher (Muja & Lowe, VISAPP 2009) to the bit, computed faster.
//
// FLANN's LinearIndex measures one train row at a time with cvflann::L2<float> (four squared differences summed
// left to right, added to a float total) and keeps the k best in a KNNUniqueResultSet: ordered by
// (distance, index), a candidate taken only while it is below the k-th; the matcher reports sqrt(distance).
// Here the same arithmetic runs on eight train rows at once, one per vector lane, so each row's sum is the same
// float operations in the same order; the selection keeps the same k in the same order.
#include <vector>

#include <opencv2/core.hpp>

namespace rgbd::blocks {

/// For each row of `query` (CV_32F) its min(k, train.rows) nearest rows of `train` (CV_32F, same columns), nearest
/// first, equal distances in train order: what cv::FlannBasedMatcher(LinearIndexParams).knnMatch gives. Inputs it
/// does not cover go to that matcher itself, which answers or throws as before: a value that is not finite, a type
/// other than CV_32F, differing column counts, k <= 0 or an empty train.
std::vector<std::vector<cv::DMatch>> linear_knn_l2(const cv::Mat& query, const cv::Mat& train, int k);

}  // namespace rgbd::blocks
