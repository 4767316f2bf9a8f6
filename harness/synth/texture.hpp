#pragma once
// Procedural, non-repeating, feature-rich textures: SIFT, SURF and Harris all need corners and blobs
// at many scales, and registration needs them to be unique (a repeating pattern makes wrong matches).
#include <cstdint>

#include <opencv2/core.hpp>

namespace rgbd::synth {

/// A w x h BGR texture, one texel = texel_m metres: smooth colour variation plus random filled
/// circles, rotated rectangles, triangles, rings and strokes 2-25 cm across, `density` shapes per m^2.
cv::Mat make_surface_texture(int w, int h, double texel_m, uint64_t seed, double density = 120.0);

/// A distinct poster (landmark) image: bold high-contrast pattern, a frame and its id written large.
cv::Mat make_poster(int id, int size_px, uint64_t seed);

}  // namespace rgbd::synth
