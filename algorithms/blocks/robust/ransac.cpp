#include "algorithms/blocks/robust/ransac.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "algorithms/blocks/estimate/rigid_transform.hpp"

namespace rgbd::blocks {
namespace {

std::vector<int> inliers_of(const Pose& T, const std::vector<Eigen::Vector3d>& src,
                            const std::vector<Eigen::Vector3d>& dst, double threshold) {
  std::vector<int> in;
  const double t2 = threshold * threshold;
  for (size_t i = 0; i < src.size(); ++i)
    if ((T * src[i] - dst[i]).squaredNorm() < t2) in.push_back(int(i));
  return in;
}

}  // namespace

RansacRigid::Result RansacRigid::estimate(const std::vector<Eigen::Vector3d>& src,
                                          const std::vector<Eigen::Vector3d>& dst, uint64_t seed) const {
  Result best;
  const int n = int(src.size());
  if (n < 3 || src.size() != dst.size()) return best;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  long needed = setting.max_iterations;
  std::vector<Eigen::Vector3d> s(3), d(3);
  for (int it = 0; it < needed && it < setting.max_iterations; ++it) {
    best.iterations = it + 1;
    int idx[3];
    idx[0] = pick(rng);
    do idx[1] = pick(rng); while (idx[1] == idx[0]);
    do idx[2] = pick(rng); while (idx[2] == idx[0] || idx[2] == idx[1]);
    for (int k = 0; k < 3; ++k) s[k] = src[idx[k]], d[k] = dst[idx[k]];
    const auto T = estimate_rigid(s, d);
    if (!T) continue;  // collinear sample
    auto in = inliers_of(*T, src, dst, setting.inlier_threshold);
    if (in.size() > best.inliers.size()) {
      best.inliers = std::move(in);
      best.transform = *T;
      best.ok = true;
      const double w = double(best.inliers.size()) / n;
      const double miss = 1.0 - w * w * w;
      needed = miss <= 0 ? 0 : long(std::ceil(std::log(1 - setting.confidence) / std::log(miss)));
    }
  }
  if (!best.ok || best.inliers.size() < 3) return Result{};
  // Refit on all inliers, then take the inliers of the refined transform.
  std::vector<Eigen::Vector3d> si, di;
  for (int i : best.inliers) si.push_back(src[i]), di.push_back(dst[i]);
  if (const auto T = estimate_rigid(si, di)) {
    best.transform = *T;
    best.inliers = inliers_of(*T, src, dst, setting.inlier_threshold);
  }
  return best;
}

}  // namespace rgbd::blocks
