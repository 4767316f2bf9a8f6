// SURF detection: the Fast-Hessian detector (Bay et al. 2008, sec. 3).
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "algorithms/blocks/features/surf.hpp"
#include "algorithms/blocks/features/surf_integral.hpp"

namespace rgbd::blocks {
namespace {

using surf_detail::IntegralImage;

/// det(H_approx) of one filter size on the octave's sampling grid.
struct ResponseLayer {
  int filter = 0;  ///< box filter side L
  int step = 1;    ///< pixels between grid points
  cv::Mat det;     ///< CV_32F, 0 where the filter leaves the image; a view into the thread's workspace
};

/// Sec. 3.3 / 4.1: octave o, interval i uses L = 3 (2^(o+1) (i+1) + 1): 9, 15, 21, 27 | 15, 27, 39, 51 | ...
int filter_size(int octave, int interval) { return 3 * ((1 << (octave + 1)) * (interval + 1) + 1); }

/// Response layers are a few MB per image. Freshly allocated each call they cost more in page faults
/// and zeroing than the filters themselves (measured: ~60% of detection time at 640x480), so each
/// thread keeps one buffer and reuses it.
cv::Mat workspace_layer(size_t index, int rows, int cols) {
  thread_local std::vector<std::vector<float>> buffers;
  if (buffers.size() <= index) buffers.resize(index + 1);
  std::vector<float>& b = buffers[index];
  b.assign(size_t(rows) * size_t(cols), 0.f);
  return cv::Mat(rows, cols, CV_32F, b.data());
}

ResponseLayer build_layer(const IntegralImage& ii, int filter, int step, size_t slot) {
  ResponseLayer layer;
  layer.filter = filter;
  layer.step = step;
  const int rows = ii.rows() / step, cols = ii.cols() / step;
  layer.det = workspace_layer(slot, rows, cols);
  const int half = filter / 2;
  // Grid points whose filter stays inside the image: half <= r * step <= rows - 1 - half.
  const int r_begin = (half + step - 1) / step, c_begin = r_begin;
  const int r_end = (ii.rows() - 1 - half) / step + 1, c_end = (ii.cols() - 1 - half) / step + 1;
  for (int r = r_begin; r < std::min(r_end, rows); ++r) {
    float* det = layer.det.ptr<float>(r);
    const surf_detail::HessianRow hessian(ii, filter, r * step);
    for (int c = c_begin; c < std::min(c_end, cols); ++c) {
      float dxx, dyy, dxy;
      hessian.at(c * step, dxx, dyy, dxy);
      det[c] = surf_detail::hessian_determinant(dxx, dyy, dxy);
    }
  }
  return layer;
}

float at(const ResponseLayer& l, int r, int c) { return l.det.at<float>(r, c); }

/// 3x3x3 non-maximum suppression (sec. 4.1, after Neubeck & Van Gool): strictly above all 26 neighbours.
bool is_local_maximum(const ResponseLayer& below, const ResponseLayer& mid, const ResponseLayer& above, int r, int c) {
  const float v = at(mid, r, c);
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      if (at(below, r + dr, c + dc) >= v || at(above, r + dr, c + dc) >= v) return false;
      if ((dr || dc) && at(mid, r + dr, c + dc) >= v) return false;
    }
  return true;
}

/// Sub-pixel, sub-scale position (sec. 4.1, after Brown & Lowe 2002): fit a 3D quadratic to det(H)
/// around the maximum, offset = -H^-1 grad in (column, row, interval) grid units. False when the fit
/// is degenerate or the peak lies more than one grid cell away (an unstable extremum).
bool interpolate(const ResponseLayer& b, const ResponseLayer& m, const ResponseLayer& a, int r, int c,
                 Eigen::Vector3d& offset) {
  const double v = at(m, r, c);
  const Eigen::Vector3d grad((at(m, r, c + 1) - at(m, r, c - 1)) / 2.0, (at(m, r + 1, c) - at(m, r - 1, c)) / 2.0,
                             (at(a, r, c) - at(b, r, c)) / 2.0);
  Eigen::Matrix3d H;
  H(0, 0) = at(m, r, c + 1) + at(m, r, c - 1) - 2 * v;
  H(1, 1) = at(m, r + 1, c) + at(m, r - 1, c) - 2 * v;
  H(2, 2) = at(a, r, c) + at(b, r, c) - 2 * v;
  H(0, 1) = H(1, 0) = (at(m, r + 1, c + 1) - at(m, r + 1, c - 1) - at(m, r - 1, c + 1) + at(m, r - 1, c - 1)) / 4.0;
  H(0, 2) = H(2, 0) = (at(a, r, c + 1) - at(a, r, c - 1) - at(b, r, c + 1) + at(b, r, c - 1)) / 4.0;
  H(1, 2) = H(2, 1) = (at(a, r + 1, c) - at(a, r - 1, c) - at(b, r + 1, c) + at(b, r - 1, c)) / 4.0;
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(H);
  if (!lu.isInvertible()) return false;
  offset = -lu.solve(grad);
  return offset.allFinite() && offset.cwiseAbs().maxCoeff() <= 1.0;
}

}  // namespace

std::vector<cv::KeyPoint> Surf::detect_blobs(const cv::Mat& grey) const {
  std::vector<cv::KeyPoint> keypoints;
  if (grey.empty()) return keypoints;
  const IntegralImage ii(grey);
  const Setting& s = setting_;
  for (int o = 0; o < s.octaves; ++o) {
    const int step = s.initial_step << o;  // sec. 4.1: sampling interval doubles every octave
    if (filter_size(o, s.intervals - 1) >= std::min(ii.rows(), ii.cols())) break;
    std::vector<ResponseLayer> layers;
    for (int i = 0; i < s.intervals; ++i) layers.push_back(build_layer(ii, filter_size(o, i), step, size_t(i)));
    for (int i = 1; i + 1 < s.intervals; ++i) {
      const ResponseLayer &below = layers[i - 1], &mid = layers[i], &above = layers[i + 1];
      // All 26 neighbours must have valid responses of the largest filter compared against.
      const int half = above.filter / 2;
      const int r_begin = (half + step - 1) / step + 1, r_end = (ii.rows() - 1 - half) / step - 1;
      const int c_end = (ii.cols() - 1 - half) / step - 1;
      for (int r = r_begin; r <= r_end; ++r)
        for (int c = r_begin; c <= c_end; ++c) {
          const float v = at(mid, r, c);
          if (v <= s.hessian_threshold || !is_local_maximum(below, mid, above, r, c)) continue;
          Eigen::Vector3d off;
          if (!interpolate(below, mid, above, r, c, off)) continue;
          const float size = float(mid.filter + off.z() * (above.filter - mid.filter));
          // Sec. 4.3: the sign of the Laplacian (trace of H) at the detection, kept for matching.
          float dxx, dyy, dxy;
          surf_detail::second_derivatives(ii, r * step, c * step, mid.filter, dxx, dyy, dxy);
          keypoints.emplace_back(float((c + off.x()) * step), float((r + off.y()) * step), size, s.upright ? 0.f : -1.f,
                                 v, o, dxx + dyy >= 0 ? 1 : -1);
        }
    }
  }
  // Strongest first; ties broken by position so the order never depends on anything but the image.
  std::sort(keypoints.begin(), keypoints.end(), [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
    if (a.response != b.response) return a.response > b.response;
    if (a.pt.y != b.pt.y) return a.pt.y < b.pt.y;
    return a.pt.x < b.pt.x;
  });
  if (s.max_features > 0 && int(keypoints.size()) > s.max_features) keypoints.resize(size_t(s.max_features));
  return keypoints;
}

}  // namespace rgbd::blocks
