#include "apps/analysis/realism_motion.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "harness/core/backproject.hpp"
#include "harness/io/csv.hpp"

namespace rgbd {

double image_motion_px(const cv::Mat& depth_from, const Pose& to_from, const Intrinsics& K, int grid_px) {
  std::vector<double> d;
  for (int v = grid_px / 2; v < depth_from.rows; v += grid_px)
    for (int u = grid_px / 2; u < depth_from.cols; u += grid_px) {
      const double z = depth_from.at<float>(v, u);
      if (!(z > 0)) continue;
      const Eigen::Vector3d p = to_from * backproject(K, u, v, z);
      if (!(p.z() > 0)) continue;  // behind the other camera: no pixel to move to
      d.push_back(std::hypot(K.fx * p.x() / p.z() + K.cx - u, K.fy * p.y() / p.z() + K.cy - v));
    }
  return median_of_finite(std::move(d));
}

double laplacian_variance(const cv::Mat& grey) {
  cv::Mat lap;
  cv::Laplacian(grey, lap, CV_64F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(lap, mean, stddev);
  return stddev[0] * stddev[0];
}

double fast_over_slow(const std::vector<double>& speed, const std::vector<double>& sharpness) {
  const size_t n = std::min(speed.size(), sharpness.size());
  if (n < 6) return NAN;
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return speed[a] < speed[b]; });
  const size_t third = n / 3;
  std::vector<double> slow, fast;
  for (size_t k = 0; k < third; ++k) slow.push_back(sharpness[order[k]]), fast.push_back(sharpness[order[n - 1 - k]]);
  return median_of_finite(fast) / median_of_finite(slow);
}

MotionStats measure_motion(const Sequence& seq, size_t max_frames) {
  MotionStats st;
  const size_t n = seq.frames.size();
  if (n < 3 || max_frames == 0) return st;
  const size_t step = std::max<size_t>(1, (n + max_frames - 1) / max_frames);
  auto truth = [&](size_t i) { return i < n ? seq.frames[i].gt_pose : std::nullopt; };
  std::vector<double> per_frame, per_five, sharpness;
  for (size_t i = 1; i + 1 < n; i += step) {
    const auto before = truth(i - 1), here = truth(i), after = truth(i + 1);
    if (!before || !after || !here) continue;
    const RgbdFrame fr = load_frame(seq, i);
    const double speed = image_motion_px(fr.depth, after->inverse() * *before, seq.intrinsics) / 2;
    if (!std::isfinite(speed)) continue;
    cv::Mat grey;
    cv::cvtColor(fr.bgr, grey, cv::COLOR_BGR2GRAY);
    per_frame.push_back(speed), sharpness.push_back(laplacian_variance(grey));
    if (const auto five = truth(i + 5))
      per_five.push_back(image_motion_px(fr.depth, five->inverse() * *here, seq.intrinsics));
  }
  st.frames = per_frame.size();
  st.motion_1_px = median_of_finite(per_frame);
  st.motion_5_px = median_of_finite(per_five);
  st.sharpness_fast_over_slow = fast_over_slow(per_frame, sharpness);
  return st;
}

}  // namespace rgbd
