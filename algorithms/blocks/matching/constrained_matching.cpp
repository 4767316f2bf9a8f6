#include "algorithms/blocks/matching/constrained_matching.hpp"

#include <algorithm>
#include <cmath>

namespace rgbd::blocks {
namespace {

/// Indices (into pts) of the k nearest other points of pts[i]; brute force, as a frame has a few
/// hundred matched features.
std::vector<int> nearest(const std::vector<cv::Point2f>& pts, int i, int k) {
  std::vector<std::pair<float, int>> d;
  d.reserve(pts.size());
  for (int j = 0; j < int(pts.size()); ++j)
    if (j != i) {
      const cv::Point2f v = pts[j] - pts[i];
      d.emplace_back(v.dot(v), j);
    }
  const int n = std::min<int>(k, int(d.size()));
  std::partial_sort(d.begin(), d.begin() + n, d.end());
  std::vector<int> out;
  for (int j = 0; j < n; ++j) out.push_back(d[j].second);
  return out;
}

float norm(const cv::Point2f& v) { return std::sqrt(v.dot(v)); }

}  // namespace

ConstrainedMatcher::Result ConstrainedMatcher::filter(const std::vector<cv::DMatch>& matches,
                                                      const std::vector<cv::KeyPoint>& source_kp,
                                                      const std::vector<cv::KeyPoint>& target_kp,
                                                      const std::vector<float>& source_depth,
                                                      const std::vector<float>& target_depth) const {
  Result r;
  const int n = int(matches.size());
  if (n < setting.neighbours + 1) return r;    // no neighbourhood to check against
  std::vector<cv::Point2f> in_k(n), in_k1(n);  // the matched features in image k and k+1
  for (int m = 0; m < n; ++m) {
    in_k[m] = target_kp[matches[m].trainIdx].pt;
    in_k1[m] = source_kp[matches[m].queryIdx].pt;
  }
  const bool displacement = setting.neighbour_test == Setting::NeighbourTest::Displacement;
  const float dn = float(setting.neighbour_threshold_px);
  for (int m = 0; m < n; ++m) {
    bool ok = true;
    // Eq 7: neighbours of X(k)_m in image k -> their matches C(.) must lie near X(k+1)_m.
    for (int q : nearest(in_k, m, setting.neighbours)) {
      const cv::Point2f off = in_k1[q] - in_k1[m];
      if (norm(displacement ? off - (in_k[q] - in_k[m]) : off) > dn) ok = false;
    }
    // Eq 8: neighbours of X(k+1)_m in image k+1 -> their matches C^-1(.) must lie near X(k)_m.
    for (int q : nearest(in_k1, m, setting.neighbours)) {
      const cv::Point2f off = in_k[q] - in_k[m];
      if (norm(displacement ? off - (in_k1[q] - in_k1[m]) : off) > dn) ok = false;
    }
    if (!ok) continue;
    ++r.after_neighbour;
    // Eq 9: the depth constraint.
    const float zs = source_depth[matches[m].queryIdx], zt = target_depth[matches[m].trainIdx];
    if (!(zs > 0.f && zt > 0.f) || std::abs(zs - zt) > setting.depth_threshold_m) continue;
    r.kept.push_back(matches[m]);
  }
  return r;
}

}  // namespace rgbd::blocks
