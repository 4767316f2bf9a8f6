#include "harness/io/image_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include <opencv2/imgcodecs.hpp>

#include "harness/core/error.hpp"

namespace rgbd {
namespace {

/// libjpeg decodes a JPEG cut short with only a warning ("Premature end of JPEG file") and fills the
/// missing rows with grey, so OpenCV returns an image; a complete JPEG ends with the EOI marker FF D9
/// (trailing zero padding allowed).
bool jpeg_cut_short(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[2] = {0, 0};
  if (!in.read(reinterpret_cast<char*>(head), 2) || head[0] != 0xFF || head[1] != 0xD8) return false;  // not a JPEG
  in.seekg(0, std::ios::end);
  std::streamoff pos = in.tellg();
  int c = 0;
  do {  // skip trailing zero padding
    if (--pos < 1) return true;
    in.seekg(pos);
    c = in.get();
  } while (c == 0);
  if (c != 0xD9) return true;
  in.seekg(pos - 1);
  return in.get() != 0xFF;
}

/// The decoded image (from `cache` when it holds this file's decode); the checks below decide what is stored.
cv::Mat read_checked(const std::string& path, int flags, const char* what, FrameCache* cache) {
  std::optional<FrameCacheKey> key;
  if (cache && (key = FrameCache::key_of(path, flags)))
    if (auto stored = cache->load(*key)) return *std::move(stored);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(std::string(what) + " image " + path + ": file not found");
  cv::Mat img = cv::imread(path, flags);
  if (img.empty())
    throw InputError(std::string(what) + " image " + path + ": cannot be decoded (corrupt, truncated or not an image)");
  if (jpeg_cut_short(path))
    throw InputError(std::string(what) + " image " + path + ": truncated JPEG (no end-of-image marker)");
  if (key) cache->store(*key, img);
  return img;
}

void check_size(const cv::Mat& img, const std::string& path, const Intrinsics& K, const char* what) {
  if (img.cols != K.width || img.rows != K.height)
    throw InputError(std::string(what) + " image " + path + ": size " + std::to_string(img.cols) + "x" +
                     std::to_string(img.rows) + ", expected " + std::to_string(K.width) + "x" +
                     std::to_string(K.height) + " (camera '" + K.name + "')");
}

}  // namespace

cv::Mat read_color_image(const std::string& path, const Intrinsics& K, FrameCache* cache) {
  cv::Mat img = read_checked(path, cv::IMREAD_COLOR, "colour", cache);
  check_size(img, path, K, "colour");
  return img;
}

cv::Mat read_depth_image(const std::string& path, const Intrinsics& K, int invalid_raw, FrameCache* cache) {
  cv::Mat raw = read_checked(path, cv::IMREAD_UNCHANGED, "depth", cache);
  if (raw.type() != CV_16UC1)
    throw InputError("depth image " + path + ": " +
                     (raw.depth() == CV_8U ? std::string("8-bit") : std::string("not 16-bit")) + " with " +
                     std::to_string(raw.channels()) + " channel(s); expected a 16-bit single-channel depth PNG");
  check_size(raw, path, K, "depth");
  cv::Mat depth(raw.size(), CV_32FC1);
  const float inv_scale = static_cast<float>(1.0 / K.depth_scale);
  for (int y = 0; y < raw.rows; ++y) {
    const uint16_t* r = raw.ptr<uint16_t>(y);
    float* d = depth.ptr<float>(y);
    for (int x = 0; x < raw.cols; ++x)
      d[x] = (r[x] == 0 || r[x] == invalid_raw) ? 0.f : static_cast<float>(r[x]) * inv_scale;
  }
  return depth;
}

cv::Mat depth_to_raw16(const cv::Mat& depth_m, double depth_scale) {
  cv::Mat raw(depth_m.size(), CV_16UC1);
  for (int y = 0; y < depth_m.rows; ++y) {
    const float* d = depth_m.ptr<float>(y);
    uint16_t* r = raw.ptr<uint16_t>(y);
    for (int x = 0; x < depth_m.cols; ++x) {
      const double v = std::isfinite(d[x]) && d[x] > 0 ? std::round(d[x] * depth_scale) : 0.0;
      r[x] = v > 0 && v < 65535 ? static_cast<uint16_t>(v) : 0;
    }
  }
  return raw;
}

}  // namespace rgbd
