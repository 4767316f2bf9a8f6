#include "harness/metrics/rpe.hpp"

#include <algorithm>
#include <cmath>

#include "harness/core/error.hpp"

namespace rgbd {

size_t find_closest_index(const std::vector<double>& L, double t) {
  size_t beginning = 0, end = L.size(), best = 0;
  double difference = std::abs(L[0] - t);
  while (beginning < end) {
    const size_t middle = (end + beginning) / 2;
    if (std::abs(L[middle] - t) < difference) {
      difference = std::abs(L[middle] - t);
      best = middle;
    }
    if (t == L[middle]) return middle;
    if (L[middle] > t)
      end = middle;
    else
      beginning = middle + 1;
  }
  return best;
}

RpeResult compute_rpe(const Trajectory& gt, const Trajectory& est, double delta, DeltaUnit unit, double offset) {
  if (gt.size() < 2 || est.size() < 2)
    throw InputError("RPE: need at least 2 poses in ground truth and estimate (have " + std::to_string(gt.size()) +
                     " and " + std::to_string(est.size()) + ")");
  std::vector<double> stamps_gt, stamps_est;
  for (const auto& p : gt) stamps_gt.push_back(p.stamp);
  for (const auto& p : est) stamps_est.push_back(p.stamp);

  std::vector<double> index(est.size());
  for (size_t i = 0; i < est.size(); ++i) index[i] = unit == DeltaUnit::Frames ? double(i) : stamps_est[i];

  std::vector<std::pair<size_t, size_t>> pairs;
  for (size_t i = 0; i < est.size(); ++i) {
    const size_t j = find_closest_index(index, index[i] + delta);
    if (j != est.size() - 1) pairs.emplace_back(i, j);
  }
  if (pairs.size() > 10000)
    throw InputError("RPE: " + std::to_string(pairs.size()) +
                     " pairs; evaluate_rpe.py samples 10000 at random above that, which is not reproduced");

  std::vector<double> intervals;
  for (size_t k = 1; k < stamps_gt.size(); ++k) intervals.push_back(stamps_gt[k] - stamps_gt[k - 1]);
  std::sort(intervals.begin(), intervals.end());
  const size_t n = intervals.size();
  const double gt_interval = n % 2 ? intervals[n / 2] : 0.5 * (intervals[n / 2 - 1] + intervals[n / 2]);
  const double gt_max_time_difference = 2 * gt_interval;

  RpeResult r;
  std::vector<double> trans, rot;
  for (auto [i, j] : pairs) {
    const size_t gi = find_closest_index(stamps_gt, stamps_est[i] + offset);
    const size_t gj = find_closest_index(stamps_gt, stamps_est[j] + offset);
    if (std::abs(stamps_gt[gi] - (stamps_est[i] + offset)) > gt_max_time_difference ||
        std::abs(stamps_gt[gj] - (stamps_est[j] + offset)) > gt_max_time_difference)
      continue;
    const Pose Pe = est[i].pose.inverse() * est[j].pose;
    const Pose Q = gt[gi].pose.inverse() * gt[gj].pose;
    const Pose E = Pe * Q.inverse();
    RpePair p{stamps_est[i], stamps_est[j], stamps_gt[gi], stamps_gt[gj], E.translation().norm(), rotation_angle(E)};
    trans.push_back(p.trans_error);
    rot.push_back(p.rot_error);
    r.pairs.push_back(p);
  }
  if (r.pairs.size() < 2) throw InputError("RPE: fewer than 2 pose pairs match the ground truth in time");
  r.trans = summarize(trans);
  r.rot = summarize(rot);
  return r;
}

}  // namespace rgbd
