// SURF orientation assignment (Bay et al. 2008, sec. 4.2) and descriptor (sec. 4.3), and the
// cv::Feature2D glue.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "algorithms/blocks/features/surf.hpp"
#include "algorithms/blocks/features/surf_integral.hpp"

namespace rgbd::blocks {
namespace {

using surf_detail::IntegralImage;
constexpr double kPi = 3.14159265358979323846;

/// Half-width of the Haar wavelet whose side is `side` pixels (4s for orientation, 2s for the descriptor).
int wavelet_half(double side) { return std::max(1, int(std::lround(side / 2.0))); }

/// Sec. 4.2: Haar responses (side 4s) at sample step s within radius 6s, Gaussian-weighted (sigma 2s);
/// a window of pi/3 slides around the circle of response angles and the longest summed response
/// vector gives the orientation. Windows start at every response's angle (exact for that family,
/// no angular quantisation). Returns radians in [0, 2 pi), image axes.
double dominant_orientation(const IntegralImage& ii, float x, float y, float s) {
  struct Response {
    double angle, dx, dy;
  };
  std::vector<Response> responses;
  responses.reserve(113);
  const int half = wavelet_half(4.0 * s);
  for (int j = -6; j <= 6; ++j)
    for (int i = -6; i <= 6; ++i) {
      if (i * i + j * j >= 36) continue;
      float dx, dy;
      ii.haar(int(std::lround(y + j * s)), int(std::lround(x + i * s)), half, dx, dy);
      const double w = std::exp(-(i * i + j * j) / 8.0);  // exp(-r^2 / (2 (2s)^2)) with r = |(i, j)| s
      if (dx == 0 && dy == 0) continue;
      double a = std::atan2(double(dy), double(dx));
      if (a < 0) a += 2 * kPi;
      responses.push_back({a, w * dx, w * dy});
    }
  if (responses.empty()) return 0.0;
  std::sort(responses.begin(), responses.end(), [](const Response& a, const Response& b) { return a.angle < b.angle; });
  const size_t n = responses.size();
  double best = -1, best_angle = 0, sx = 0, sy = 0;
  size_t end = 0;  // window [k, end) over the responses taken twice around the circle
  for (size_t k = 0; k < n; ++k) {
    if (end < k) end = k, sx = sy = 0;
    while (end < k + n) {
      const Response& r = responses[end % n];
      const double a = r.angle + (end >= n ? 2 * kPi : 0.0);
      if (a - responses[k].angle >= kPi / 3) break;
      sx += r.dx, sy += r.dy, ++end;
    }
    const double norm2 = sx * sx + sy * sy;
    if (norm2 > best) {
      best = norm2;
      best_angle = std::atan2(sy, sx);
    }
    if (end > k) sx -= responses[k].dx, sy -= responses[k].dy;  // slide: drop the window's first response
  }
  return best_angle < 0 ? best_angle + 2 * kPi : best_angle;
}

/// Sec. 4.3: a 20s square oriented along theta, 4x4 sub-regions of 5x5 samples spaced s, Haar side 2s,
/// responses rotated into the keypoint frame and Gaussian-weighted (sigma 3.3s); each sub-region adds
/// (sum dx, sum dy, sum |dx|, sum |dy|); the 64-vector is scaled to unit length (contrast invariance).
void describe_one(const IntegralImage& ii, float x, float y, float s, double theta, float* out) {
  std::fill(out, out + 64, 0.f);
  const double co = std::cos(theta), si = std::sin(theta);
  const int half = wavelet_half(2.0 * s);
  const double inv_two_sigma2 = 1.0 / (2.0 * (3.3 * s) * (3.3 * s));
  for (int l = 0; l < 20; ++l) {
    const double v = (l - 9.5) * s;
    for (int k = 0; k < 20; ++k) {
      const double u = (k - 9.5) * s;
      const double px = x + u * co - v * si, py = y + u * si + v * co;
      float dx, dy;
      ii.haar(int(std::lround(py)), int(std::lround(px)), half, dx, dy);
      const double w = std::exp(-(u * u + v * v) * inv_two_sigma2);
      const double ru = w * (dx * co + dy * si), rv = w * (-dx * si + dy * co);
      float* bin = out + 4 * ((l / 5) * 4 + k / 5);
      bin[0] += float(ru);
      bin[1] += float(rv);
      bin[2] += float(std::abs(ru));
      bin[3] += float(std::abs(rv));
    }
  }
  double norm = 0;
  for (int i = 0; i < 64; ++i) norm += double(out[i]) * out[i];
  norm = std::sqrt(norm);
  if (norm > 0)
    for (int i = 0; i < 64; ++i) out[i] = float(out[i] / norm);
}

/// Sign of trace(H) at a keypoint found elsewhere (sec. 4.3), with the box filter nearest its size.
int laplacian_sign(const IntegralImage& ii, const cv::KeyPoint& kp) {
  const int lobe = std::max(3, int(std::lround(kp.size / 3.0f)) | 1), L = 3 * lobe, half = L / 2;
  if (ii.rows() <= L || ii.cols() <= L) return 1;
  const int r = std::clamp(int(std::lround(kp.pt.y)), half, ii.rows() - 1 - half);
  const int c = std::clamp(int(std::lround(kp.pt.x)), half, ii.cols() - 1 - half);
  float dxx, dyy, dxy;
  surf_detail::second_derivatives(ii, r, c, L, dxx, dyy, dxy);
  return dxx + dyy >= 0 ? 1 : -1;
}

}  // namespace

cv::Mat Surf::describe(const cv::Mat& grey, std::vector<cv::KeyPoint>& keypoints) const {
  cv::Mat descriptors(int(keypoints.size()), 64, CV_32F);
  if (keypoints.empty()) return descriptors;
  const IntegralImage ii(grey);
  for (size_t i = 0; i < keypoints.size(); ++i) {
    cv::KeyPoint& kp = keypoints[i];
    if (!(kp.size > 0)) kp.size = 9.f;
    const float s = surf_detail::scale_of_size(kp.size);
    if (kp.class_id != 1 && kp.class_id != -1) kp.class_id = laplacian_sign(ii, kp);
    const double theta = setting_.upright ? 0.0 : dominant_orientation(ii, kp.pt.x, kp.pt.y, s);
    kp.angle = float(theta * 180.0 / kPi);
    describe_one(ii, kp.pt.x, kp.pt.y, s, theta, descriptors.ptr<float>(int(i)));
  }
  return descriptors;
}

Features2D Surf::detect_and_describe(const cv::Mat& grey) const {
  Features2D f;
  f.keypoints = detect_blobs(grey);
  f.descriptors = describe(grey, f.keypoints);
  return f;
}

void Surf::detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                            cv::OutputArray descriptors, bool useProvidedKeypoints) {
  cv::Mat grey = image.getMat();
  if (grey.channels() == 3) cv::cvtColor(grey, grey, cv::COLOR_BGR2GRAY);
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  if (!useProvidedKeypoints) {
    keypoints = detect_blobs(grey);
    if (!mask.empty()) {
      const cv::Mat m = mask.getMat();
      keypoints.erase(std::remove_if(keypoints.begin(), keypoints.end(),
                                     [&](const cv::KeyPoint& kp) {
                                       const int r = int(std::lround(kp.pt.y)), c = int(std::lround(kp.pt.x));
                                       return r < 0 || c < 0 || r >= m.rows || c >= m.cols || !m.at<uchar>(r, c);
                                     }),
                      keypoints.end());
    }
  }
  if (descriptors.needed()) {
    describe(grey, keypoints).copyTo(descriptors);
  } else if (!setting_.upright) {
    describe(grey, keypoints);  // detect() alone still assigns orientations, as OpenCV's SURF does
  }
}

cv::Mat same_laplacian_mask(const std::vector<cv::KeyPoint>& query, const std::vector<cv::KeyPoint>& train) {
  cv::Mat mask(int(query.size()), int(train.size()), CV_8U);
  for (size_t i = 0; i < query.size(); ++i) {
    uchar* row = mask.ptr<uchar>(int(i));
    for (size_t j = 0; j < train.size(); ++j) row[j] = query[i].class_id == train[j].class_id;
  }
  return mask;
}

}  // namespace rgbd::blocks
