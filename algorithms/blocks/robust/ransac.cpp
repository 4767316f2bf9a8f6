#include "algorithms/blocks/robust/ransac.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "algorithms/blocks/estimate/rigid_transform.hpp"
#include "harness/core/depth_noise.hpp"

namespace rgbd::blocks {
namespace {

using Score = RansacRigid::Score;

/// What MLESAC needs besides the residuals: the Gaussian's constants and the outlier density.
struct Mixture {
  double inv_two_sigma2 = 0, gauss_norm = 0, outlier_density = 0;
};

Mixture mixture_for(const std::vector<Eigen::Vector3d>& dst, double threshold) {
  Mixture m;
  const double sigma2 = threshold * threshold / 7.815;  // chi2(3 dof) 95% quantile
  m.inv_two_sigma2 = 0.5 / sigma2;
  m.gauss_norm = 1.0 / std::pow(2.0 * M_PI * sigma2, 1.5);
  Eigen::Vector3d lo = dst[0], hi = dst[0];
  for (const auto& p : dst) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(Eigen::Vector3d::Constant(threshold));  // no zero volume
  m.outlier_density = 1.0 / (extent.x() * extent.y() * extent.z());
  return m;
}

struct Scored {
  double cost;   ///< lower is better
  double ratio;  ///< inlier ratio used by the stopping rule
  size_t inliers;
};

Scored score(const Pose& T, const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
             const RansacRigid::Setting& s, const Mixture& mix, const std::vector<double>& t2,
             std::vector<double>& e2) {
  const size_t n = src.size();
  size_t inliers = 0;
  double msac = 0;
  for (size_t i = 0; i < n; ++i) {
    e2[i] = (T * src[i] - dst[i]).squaredNorm();
    inliers += e2[i] < t2[i];
    msac += std::min(e2[i], t2[i]);
  }
  if (s.score == Score::Ransac) return {-double(inliers), double(inliers) / double(n), inliers};
  if (s.score == Score::Msac) return {msac, double(inliers) / double(n), inliers};
  // MLESAC: EM for the mixing weight gamma (T&Z sec. 4.1), then the negative log-likelihood (eq. 13).
  double gamma = 0.5;
  for (int it = 0; it < s.em_iterations; ++it) {
    double sum = 0;
    for (size_t i = 0; i < n; ++i) {
      const double pin = gamma * mix.gauss_norm * std::exp(-e2[i] * mix.inv_two_sigma2);
      sum += pin / (pin + (1 - gamma) * mix.outlier_density);
    }
    gamma = sum / double(n);
  }
  double nll = 0;
  for (size_t i = 0; i < n; ++i)
    nll -= std::log(gamma * mix.gauss_norm * std::exp(-e2[i] * mix.inv_two_sigma2) + (1 - gamma) * mix.outlier_density);
  return {nll, gamma, inliers};
}

}  // namespace

std::vector<int> inliers_within(const Pose& T, const std::vector<Eigen::Vector3d>& src,
                                const std::vector<Eigen::Vector3d>& dst, double threshold) {
  return inliers_within(T, src, dst, std::vector<double>(src.size(), threshold * threshold));
}

std::vector<int> inliers_within(const Pose& T, const std::vector<Eigen::Vector3d>& src,
                                const std::vector<Eigen::Vector3d>& dst, const std::vector<double>& threshold2) {
  std::vector<int> in;
  for (size_t i = 0; i < src.size(); ++i)
    if ((T * src[i] - dst[i]).squaredNorm() < threshold2[i]) in.push_back(int(i));
  return in;
}

std::vector<double> squared_thresholds(const RansacRigid::Setting& s, const std::vector<Eigen::Vector3d>& src,
                                       const std::vector<Eigen::Vector3d>& dst) {
  std::vector<double> t2(src.size(), s.inlier_threshold * s.inlier_threshold);
  if (s.noise_sigmas <= 0) return t2;
  for (size_t i = 0; i < src.size(); ++i) {
    // The residual of a true match carries both points' axial noise (Nguyen et al. 2012, eq. 6).
    const double sa = kinect_axial_sigma(src[i].z()), sb = kinect_axial_sigma(dst[i].z());
    t2[i] = std::max(t2[i], s.noise_sigmas * s.noise_sigmas * (sa * sa + sb * sb));
  }
  return t2;
}

RansacRigid::Score robust_score_from_name(const std::string& name) {
  if (name == "ransac") return Score::Ransac;
  if (name == "msac") return Score::Msac;
  if (name == "mlesac") return Score::Mlesac;
  throw std::invalid_argument("unknown robust estimator '" + name + "'; known: ransac, msac, mlesac");
}

const char* robust_score_name(RansacRigid::Score s) {
  return s == Score::Ransac ? "ransac" : s == Score::Msac ? "msac" : "mlesac";
}

RansacRigid::Result RansacRigid::estimate(const std::vector<Eigen::Vector3d>& src,
                                          const std::vector<Eigen::Vector3d>& dst, uint64_t seed) const {
  Result best;
  const int n = int(src.size());
  if (n < 3 || src.size() != dst.size()) return best;
  const Mixture mix = setting.score == Score::Mlesac ? mixture_for(dst, setting.inlier_threshold) : Mixture{};
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  long needed = setting.max_iterations;
  std::vector<Eigen::Vector3d> s(3), d(3);
  std::vector<double> e2(src.size());
  const std::vector<double> t2 = squared_thresholds(setting, src, dst);
  double best_cost = INFINITY;
  for (int it = 0; it < needed && it < setting.max_iterations; ++it) {
    best.iterations = it + 1;
    int idx[3];
    idx[0] = pick(rng);
    do idx[1] = pick(rng);
    while (idx[1] == idx[0]);
    do idx[2] = pick(rng);
    while (idx[2] == idx[0] || idx[2] == idx[1]);
    for (int k = 0; k < 3; ++k) s[k] = src[idx[k]], d[k] = dst[idx[k]];
    const auto T = estimate_rigid(s, d);
    if (!T) continue;  // collinear sample
    const Scored sc = score(*T, src, dst, setting, mix, t2, e2);
    if (sc.inliers < 3) continue;  // explains fewer pairs than its own sample: not a candidate
    if (sc.cost < best_cost) {
      best_cost = sc.cost;
      best.transform = *T;
      best.cost = sc.cost;
      best.inlier_ratio = sc.ratio;
      best.ok = true;
      const double w = std::clamp(sc.ratio, 1e-6, 1.0);
      const double miss = 1.0 - w * w * w;
      if (miss <= 0)
        needed = 0;
      else
        needed = long(
            std::min(double(setting.max_iterations), std::ceil(std::log(1 - setting.confidence) / std::log(miss))));
    }
  }
  if (!best.ok) return Result{};
  best.inliers = inliers_within(best.transform, src, dst, t2);
  // Refit on all inliers, then take the inliers of the refined transform.
  for (int round = 0; round < 10; ++round) {
    std::vector<Eigen::Vector3d> si, di;
    for (int i : best.inliers) si.push_back(src[i]), di.push_back(dst[i]);
    const auto T = estimate_rigid(si, di);
    if (!T) break;
    auto next = inliers_within(*T, src, dst, t2);
    best.transform = *T;
    const bool same = next == best.inliers;
    best.inliers = std::move(next);
    if (same) break;
  }
  if (setting.score != Score::Mlesac) best.inlier_ratio = double(best.inliers.size()) / double(n);
  return best;
}

}  // namespace rgbd::blocks
