#pragma once
// Internal to the SURF block: the integral image (Bay et al. 2008, sec. 2) and the box sums every SURF
// filter is made of. An integral image turns any axis-aligned box sum into four lookups, which is why
// SURF approximates its Gaussian derivatives by box filters.
#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace rgbd::blocks::surf_detail {

class IntegralImage {
 public:
  /// grey: CV_8UC1. Sums are exact 32-bit integers, so at most 2^31 / 255 pixels.
  explicit IntegralImage(const cv::Mat& grey) {
    if (grey.type() != CV_8UC1) throw std::invalid_argument("SURF: need an 8-bit single-channel image");
    if (double(grey.total()) * 255.0 >= 2147483647.0)
      throw std::invalid_argument("SURF: image too large for a 32-bit integral image");
    cv::integral(grey, sum_, CV_32S);
    rows_ = grey.rows;
    cols_ = grey.cols;
  }
  int rows() const { return rows_; }
  int cols() const { return cols_; }

  /// Sum over rows [r0, r0 + h) and columns [c0, c0 + w), no bounds check (caller keeps inside).
  int box(int r0, int c0, int h, int w) const {
    const int* top = sum_.ptr<int>(r0);
    const int* bottom = sum_.ptr<int>(r0 + h);
    return bottom[c0 + w] - bottom[c0] - top[c0 + w] + top[c0];
  }

  /// The same sum with the box clipped to the image (outside counts as zero): for Haar wavelets near
  /// the border during orientation and description.
  int box_clipped(int r0, int c0, int h, int w) const {
    const int r1 = std::clamp(r0 + h, 0, rows_), c1 = std::clamp(c0 + w, 0, cols_);
    r0 = std::clamp(r0, 0, rows_);
    c0 = std::clamp(c0, 0, cols_);
    if (r1 <= r0 || c1 <= c0) return 0;
    return box(r0, c0, r1 - r0, c1 - c0);
  }

  /// Haar wavelet responses of half-width h centred on pixel (r, c), sec. 4.2 Fig. 9: dx = right half
  /// minus left half, dy = bottom half minus top half. Each half is h x (2h + 1) and the centre row /
  /// column is left out, so the wavelet is symmetric about the pixel (side 2h + 1 ~ the paper's 2h):
  /// the responses then turn exactly with the image under 90-degree rotations, which an even-sided
  /// wavelet, off-centre by half a pixel, does not (a whole pixel at the smallest scales).
  void haar(int r, int c, int h, float& dx, float& dy) const {
    const int side = 2 * h + 1, r0 = r - h, c0 = c - h;
    if (r0 >= 0 && c0 >= 0 && r0 + side <= rows_ && c0 + side <= cols_) {
      dx = float(box(r0, c + 1, side, h) - box(r0, c0, side, h));
      dy = float(box(r + 1, c0, h, side) - box(r0, c0, h, side));
    } else {
      dx = float(box_clipped(r0, c + 1, side, h) - box_clipped(r0, c0, side, h));
      dy = float(box_clipped(r + 1, c0, h, side) - box_clipped(r0, c0, h, side));
    }
  }

  const int* row(int r) const { return sum_.ptr<int>(r); }

 private:
  cv::Mat sum_;  // (rows + 1) x (cols + 1), CV_32S
  int rows_ = 0, cols_ = 0;
};

/// Box-filter second derivatives of side L (L = 3 * lobe, lobe odd) along one image row y, sec. 3.2
/// Fig. 1 (9x9: lobes of 3, 5 long). The row pointers are fetched once per row, so evaluating a row of
/// pixels costs 32 integral-image reads each. Centres must be at least L / 2 from every border. Each
/// response is normalised by the filter area (sec. 3.3) so responses compare across scales.
class HessianRow {
 public:
  HessianRow(const IntegralImage& ii, int L, int y)
      : lobe_(L / 3),
        half_(L / 2),
        norm_(1.0f / float(L * L)),
        xx_top_(ii.row(y - lobe_ + 1)),
        xx_bottom_(ii.row(y + lobe_)),
        yy_top_(ii.row(y - half_)),
        yy_bottom_(ii.row(y + half_ + 1)),
        yy_mid_top_(ii.row(y - lobe_ / 2)),
        yy_mid_bottom_(ii.row(y + lobe_ / 2 + 1)),
        xy_top_(ii.row(y - lobe_)),
        xy_centre_(ii.row(y)),
        xy_below_(ii.row(y + 1)),
        xy_bottom_(ii.row(y + lobe_ + 1)) {}

  void at(int x, float& dxx, float& dyy, float& dxy) const {
    const int l = lobe_, m = lobe_ / 2;
    // Dxx: a (2 lobe - 1) x L band weighted +1 -2 +1 across x = the whole band minus 3 x its middle.
    const int xx_whole = box(xx_top_, xx_bottom_, x - half_, x + half_ + 1);
    const int xx_mid = box(xx_top_, xx_bottom_, x - m, x + m + 1);
    // Dyy: the same, transposed.
    const int yy_whole = box(yy_top_, yy_bottom_, x - l + 1, x + l);
    const int yy_mid = box(yy_mid_top_, yy_mid_bottom_, x - l + 1, x + l);
    // Dxy: four lobe x lobe squares around the centre pixel, + top-left and bottom-right (y down).
    const int xy = box(xy_top_, xy_centre_, x - l, x) + box(xy_below_, xy_bottom_, x + 1, x + l + 1) -
                   box(xy_top_, xy_centre_, x + 1, x + l + 1) - box(xy_below_, xy_bottom_, x - l, x);
    dxx = float(xx_whole - 3 * xx_mid) * norm_;
    dyy = float(yy_whole - 3 * yy_mid) * norm_;
    dxy = float(xy) * norm_;
  }

 private:
  /// Sum between two integral rows over columns [c0, c1).
  static int box(const int* top, const int* bottom, int c0, int c1) {
    return bottom[c1] - bottom[c0] - top[c1] + top[c0];
  }
  int lobe_, half_;
  float norm_;
  const int *xx_top_, *xx_bottom_, *yy_top_, *yy_bottom_, *yy_mid_top_, *yy_mid_bottom_;
  const int *xy_top_, *xy_centre_, *xy_below_, *xy_bottom_;
};

/// The three derivatives at one pixel (tests, and the Laplacian sign of keypoints found elsewhere).
inline void second_derivatives(const IntegralImage& ii, int y, int x, int L, float& dxx, float& dyy, float& dxy) {
  HessianRow(ii, L, y).at(x, dxx, dyy, dxy);
}

/// Eq. 4 with w = 0.9 (sec. 3.2): the relative weight that balances the box approximation of Dxy.
inline float hessian_determinant(float dxx, float dyy, float dxy) { return dxx * dyy - 0.81f * dxy * dxy; }

/// Scale s of a keypoint from its filter size (sec. 3.3: the 9x9 filter is s = 1.2).
inline float scale_of_size(float size) { return 1.2f * size / 9.0f; }

}  // namespace rgbd::blocks::surf_detail
