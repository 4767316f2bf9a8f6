#include "harness/synth/depth_effects.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "harness/synth/noise.hpp"

namespace rgbd::synth {

cv::Mat correlated_normal_field(int width, int height, double length_px, uint64_t seed) {
  cv::Mat white(height, width, CV_32FC1);
#pragma omp parallel for schedule(static)
  for (int v = 0; v < height; ++v) {
    float* row = white.ptr<float>(v);
    for (int u = 0; u < width; u += 2) {
      double g0, g1;
      gaussian_pair(splitmix64(seed ^ 0x6a09e667f3bcc909ULL) ^ (uint64_t(v) * width + u) * 0x9E3779B97F4A7C15ULL, g0,
                    g1);
      row[u] = float(g0);
      if (u + 1 < width) row[u + 1] = float(g1);
    }
  }
  if (length_px <= 0) return white;
  const double sigma = length_px / 2.0;
  const int half = int(std::ceil(4 * sigma));
  const cv::Mat k = cv::getGaussianKernel(2 * half + 1, sigma, CV_64F);
  // The separable kernel's variance gain: a sum of independent unit normals weighted by k_i k_j has
  // variance (sum k_i^2)^2.
  const double gain = cv::sum(k.mul(k))[0];
  cv::Mat smooth;
  cv::sepFilter2D(white, smooth, CV_32F, k, k, cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
  smooth *= float(1.0 / gain);
  return smooth;
}

namespace {

/// OpenCV's Brown-Conrady model (k1 k2 p1 p2 k3) from a normalised point to a pixel.
cv::Point2d project_distorted(const Intrinsics& K, double x, double y) {
  const auto& d = K.distortion;
  const double r2 = x * x + y * y;
  const double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
  return {K.fx * xd + K.cx, K.fy * yd + K.cy};
}

/// An empty pixel between two filled ones along (du, dv) whose depths agree within `jump`: their mean.
float crack_fill(const cv::Mat& z, int u, int v, int du, int dv, double jump) {
  const int u0 = u - du, v0 = v - dv, u1 = u + du, v1 = v + dv;
  if (u0 < 0 || v0 < 0 || u1 >= z.cols || v1 >= z.rows) return 0.f;
  const float a = z.at<float>(v0, u0), b = z.at<float>(v1, u1);
  if (a <= 0 || b <= 0 || std::abs(a - b) > jump * std::min(a, b)) return 0.f;
  return 0.5f * (a + b);
}

}  // namespace

cv::Mat register_depth_to_colour(const cv::Mat& ir_depth, const Intrinsics& ir, const Intrinsics& colour,
                                 double offset_m, double dx_px, double dy_px, double jump) {
  cv::Mat splat(colour.height, colour.width, CV_32FC1, cv::Scalar(0));
  for (int v = 0; v < ir_depth.rows; ++v) {  // serial: rows may land on the same target row
    const float* row = ir_depth.ptr<float>(v);
    for (int u = 0; u < ir_depth.cols; ++u) {
      const double z = row[u];
      if (!(z > 0)) continue;
      const double X = z * (u - ir.cx) / ir.fx - offset_m, Y = z * (v - ir.cy) / ir.fy;
      const cv::Point2d p = project_distorted(colour, X / z, Y / z);
      const int tu = int(std::lround(p.x + dx_px)), tv = int(std::lround(p.y + dy_px));
      if (tu < 0 || tv < 0 || tu >= colour.width || tv >= colour.height) continue;
      float& out = splat.at<float>(tv, tu);
      if (out == 0.f || z < out) out = float(z);
    }
  }
  cv::Mat filled = splat.clone();
#pragma omp parallel for schedule(static)
  for (int v = 0; v < splat.rows; ++v)
    for (int u = 0; u < splat.cols; ++u) {
      if (splat.at<float>(v, u) > 0) continue;
      float f = crack_fill(splat, u, v, 1, 0, jump);
      if (f == 0.f) f = crack_fill(splat, u, v, 0, 1, jump);
      filled.at<float>(v, u) = f;
    }
  return filled;
}

}  // namespace rgbd::synth
