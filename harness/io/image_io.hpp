#pragma once
// Colour and depth image reading with the checks that turn bad files into clear messages.
#include <string>

#include <opencv2/core.hpp>

#include "harness/core/intrinsics.hpp"
#include "harness/io/frame_cache.hpp"

namespace rgbd {

/// 8-bit BGR image of the intrinsics' size. InputError naming the file if it is missing, cannot be
/// decoded (corrupt, truncated, not an image) or has another size. With a cache, a stored decode of the same
/// file is read back instead of decoding, and a fresh decode that passes every check is stored.
cv::Mat read_color_image(const std::string& path, const Intrinsics& K, FrameCache* cache = nullptr);

/// Depth in metres (CV_32F, 0 = invalid) from a 16-bit PNG in units of 1/K.depth_scale m; raw values
/// equal to `invalid_raw` (besides 0) are invalid too. InputError if missing, corrupt, not 16-bit
/// single channel (e.g. an 8-bit PNG), or of the wrong size.
cv::Mat read_depth_image(const std::string& path, const Intrinsics& K, int invalid_raw = 0,
                         FrameCache* cache = nullptr);

/// Inverse of read_depth_image: metres -> 16-bit raw (rounded), 0 for invalid or out of range.
cv::Mat depth_to_raw16(const cv::Mat& depth_m, double depth_scale);

}  // namespace rgbd
