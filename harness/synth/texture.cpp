#include "harness/synth/texture.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace rgbd::synth {
namespace {

cv::Scalar random_colour(cv::RNG& rng) {
  return cv::Scalar(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256));
}

void draw_random_shape(cv::Mat& img, cv::RNG& rng, double min_px, double max_px) {
  const cv::Point2f c(rng.uniform(0.f, float(img.cols)), rng.uniform(0.f, float(img.rows)));
  const float r = float(min_px + (max_px - min_px) * std::pow(rng.uniform(0.0, 1.0), 2.0)) / 2.f;
  const cv::Scalar colour = random_colour(rng);
  const int shift = 4, scale = 1 << shift;  // sub-pixel vertex positions
  switch (rng.uniform(0, 5)) {
    case 0:
      cv::circle(img, c * scale, int(r * scale), colour, cv::FILLED, cv::LINE_AA, shift);
      break;
    case 1: {
      cv::RotatedRect rect(c, cv::Size2f(2 * r, r * rng.uniform(0.5f, 2.f)), rng.uniform(0.f, 180.f));
      cv::Point2f v[4];
      rect.points(v);
      std::vector<cv::Point> pts;
      for (auto& p : v) pts.emplace_back(p * scale);
      cv::fillConvexPoly(img, pts, colour, cv::LINE_AA, shift);
      break;
    }
    case 2: {
      std::vector<cv::Point> pts;
      for (int k = 0; k < 3; ++k) {
        const double a = rng.uniform(0.0, 2 * CV_PI);
        pts.emplace_back((c + cv::Point2f(float(r * std::cos(a)), float(r * std::sin(a)))) * scale);
      }
      cv::fillConvexPoly(img, pts, colour, cv::LINE_AA, shift);
      break;
    }
    case 3:
      cv::circle(img, c * scale, int(r * scale), colour, std::max(2, int(r / 3)), cv::LINE_AA, shift);
      break;
    default: {
      const double a = rng.uniform(0.0, CV_PI);
      const cv::Point2f d(float(r * std::cos(a)), float(r * std::sin(a)));
      cv::line(img, (c - d) * scale, (c + d) * scale, colour, std::max(2, int(r / 4)), cv::LINE_AA, shift);
    }
  }
}

/// A random word of 2-9 letters (lower case, or capitals when `caps`).
std::string random_word(cv::RNG& rng, bool caps) {
  std::string word(size_t(rng.uniform(2, 10)), ' ');
  for (char& ch : word) ch = char((caps ? 'A' : 'a') + rng.uniform(0, 26));
  return word;
}

/// Hershey font scale whose capital letters are `height_px` tall.
double font_scale(int font, double height_px) {
  int base = 0;
  const cv::Size size = cv::getTextSize("H", font, 1.0, 1, &base);
  return height_px / std::max(1, size.height);
}

/// Lines of random words from (x0, y0) within width `line_w`, `lines` of them, letters `height_px` tall.
void write_lines(cv::Mat& img, cv::RNG& rng, int x0, int y0, int line_w, int lines, double height_px,
                 const cv::Scalar& ink, bool caps = false) {
  const int font = cv::FONT_HERSHEY_SIMPLEX, thick = std::max(1, int(std::lround(height_px / 7)));
  const double scale = font_scale(font, height_px);
  const int pitch = int(std::ceil(1.8 * height_px));
  for (int l = 0; l < lines; ++l) {
    int x = x0;
    const int y = y0 + l * pitch, end = x0 + int(line_w * (l + 1 == lines ? rng.uniform(0.3, 0.8) : 1.0));
    while (true) {
      const std::string word = random_word(rng, caps);
      int base = 0;
      const int ww = cv::getTextSize(word, font, scale, thick, &base).width;
      if (x + ww > end) break;
      cv::putText(img, word, cv::Point(x, y), font, scale, ink, thick, cv::LINE_AA);
      x += ww + int(height_px * 0.8);
    }
  }
}

}  // namespace

cv::Mat make_print_texture(int w, int h, double texel_m, const cv::Scalar& paper, const cv::Scalar& ink,
                           double letter_m, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat img(h, w, CV_8UC3, paper);
  const int margin = int(0.015 / texel_m);
  const double letter = letter_m / texel_m;
  int y = margin + int(2 * letter);
  write_lines(img, rng, margin, y, w - 2 * margin, 1, 2 * letter, ink, true);  // a heading
  y += int(5 * letter);
  while (y < h - margin) {  // paragraphs of 3-8 lines
    const int lines = std::min(rng.uniform(3, 9), int((h - margin - y) / (1.8 * letter)));
    if (lines <= 0) break;
    write_lines(img, rng, margin, y, w - 2 * margin, lines, letter, ink);
    y += int((lines + 1) * 1.8 * letter);
  }
  return img;
}

cv::Mat make_keyboard_texture(int w, int h, double texel_m, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(150, 152, 155));  // the case between the keys
  const double pitch = 0.019 / texel_m, cap = 0.0155 / texel_m;
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double glyph = 0.004 / texel_m, scale = font_scale(font, glyph);
  for (int row = 0; (row + 1) * pitch <= h; ++row)
    for (int col = 0; (col + 1) * pitch + (row % 3) * 0.3 * pitch <= w; ++col) {  // staggered rows
      const double x = col * pitch + (row % 3) * 0.3 * pitch + (pitch - cap) / 2, y = row * pitch + (pitch - cap) / 2;
      cv::rectangle(img, cv::Point2d(x, y), cv::Point2d(x + cap, y + cap), cv::Scalar(215, 218, 220), cv::FILLED,
                    cv::LINE_AA);
      const std::string g(1, char(rng.uniform(0, 3) ? 'A' + rng.uniform(0, 26) : '0' + rng.uniform(0, 10)));
      cv::putText(img, g, cv::Point2d(x + cap * 0.2, y + cap * 0.2 + glyph), font, scale, cv::Scalar(60, 60, 60),
                  std::max(1, int(glyph / 6)), cv::LINE_AA);
    }
  return img;
}

cv::Mat make_cover_texture(int w, int h, double texel_m, uint64_t seed) {
  cv::RNG rng(seed);
  const cv::Scalar base = random_colour(rng);
  cv::Mat img(h, w, CV_8UC3, base);
  const cv::Scalar ink = (base[0] + base[1] + base[2]) / 3 > 128 ? cv::Scalar(25, 25, 25) : cv::Scalar(240, 240, 240);
  const int margin = int(0.01 / texel_m);
  cv::Mat picture = img(cv::Rect(margin, h / 3, w - 2 * margin, h / 3));
  for (int i = 0; i < 25; ++i) draw_random_shape(picture, rng, 0.01 / texel_m, 0.06 / texel_m);
  write_lines(img, rng, margin, margin + int(0.012 / texel_m), w - 2 * margin, 2, 0.008 / texel_m, ink, true);
  write_lines(img, rng, margin, h - margin - int(0.01 / texel_m), w - 2 * margin, 1, 0.004 / texel_m, ink);
  return img;
}

cv::Mat make_surface_texture(int w, int h, double texel_m, uint64_t seed, double density, double min_shape_m,
                             double max_shape_m) {
  cv::RNG rng(seed);
  // Smooth colour variation: a coarse random image (one value per ~40 cm) upsampled bicubically.
  const int cw = std::max(2, int(w * texel_m / 0.4)), ch = std::max(2, int(h * texel_m / 0.4));
  cv::Mat coarse(ch, cw, CV_8UC3);
  rng.fill(coarse, cv::RNG::UNIFORM, cv::Scalar::all(60), cv::Scalar::all(200));
  cv::Mat img;
  cv::resize(coarse, img, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
  const double area_m2 = w * texel_m * h * texel_m;
  const int shapes = int(area_m2 * density);
  for (int i = 0; i < shapes; ++i) draw_random_shape(img, rng, min_shape_m / texel_m, max_shape_m / texel_m);
  return img;
}

cv::Mat make_plain_texture(int w, int h, double texel_m, const cv::Scalar& base, double amplitude, uint64_t seed) {
  cv::RNG rng(seed);
  const int cw = std::max(2, int(w * texel_m / 0.5)), ch = std::max(2, int(h * texel_m / 0.5));
  cv::Mat coarse(ch, cw, CV_32FC1), smooth, grain(h, w, CV_32FC1);
  rng.fill(coarse, cv::RNG::UNIFORM, -amplitude, amplitude);
  cv::resize(coarse, smooth, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
  rng.fill(grain, cv::RNG::NORMAL, 0, 1.0);
  cv::GaussianBlur(grain, grain, cv::Size(0, 0), 1.0);
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = smooth.at<float>(y, x) + grain.at<float>(y, x);
      for (int c = 0; c < 3; ++c) img.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(base[c] + d);
    }
  return img;
}

cv::Mat make_grain_texture(int w, int h, double texel_m, const cv::Scalar& base, uint64_t seed) {
  cv::RNG rng(seed);
  std::vector<float> tone(static_cast<size_t>(h));
  for (int y = 0; y < h;) {  // stripes along x (u), 1-4 cm wide, each its own tone
    const int width = std::max(1, int(rng.uniform(0.01, 0.04) / texel_m));
    const float t = float(rng.uniform(-28.0, 28.0));
    for (int k = 0; k < width && y < h; ++k, ++y) tone[size_t(y)] = t;
  }
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float wave = 6.f * std::sin(float(x) * 0.05f + float(y) * 0.3f + tone[size_t(y)]);
      for (int c = 0; c < 3; ++c)
        img.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(base[c] + tone[size_t(y)] + wave);
    }
  return img;
}

cv::Mat make_poster(int id, int size_px, uint64_t seed) {
  cv::RNG rng(seed * 7919 + id);
  cv::Mat img(size_px, size_px, CV_8UC3, cv::Scalar(245, 245, 245));
  for (int i = 0; i < 60; ++i) draw_random_shape(img, rng, size_px * 0.04, size_px * 0.3);
  const int border = size_px / 20;
  cv::rectangle(img, cv::Rect(0, 0, size_px, size_px), cv::Scalar(20, 20, 20), border);
  const std::string label = "L" + std::to_string(id);
  cv::putText(img, label, cv::Point(size_px / 8, size_px * 3 / 4), cv::FONT_HERSHEY_DUPLEX, size_px / 80.0,
              cv::Scalar(0, 0, 0), size_px / 25, cv::LINE_AA);
  return img;
}

}  // namespace rgbd::synth
