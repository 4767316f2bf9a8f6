#pragma once
// Procedural, non-repeating, feature-rich textures: SIFT, SURF and Harris all need corners and blobs
// at many scales, and registration needs them to be unique (a repeating pattern makes wrong matches).
#include <cstdint>

#include <opencv2/core.hpp>

namespace rgbd::synth {

/// A w x h BGR texture, one texel = texel_m metres: smooth colour variation plus random filled
/// circles, rotated rectangles, triangles, rings and strokes 2-25 cm across, `density` shapes per m^2.
cv::Mat make_surface_texture(int w, int h, double texel_m, uint64_t seed, double density = 120.0,
                             double min_shape_m = 0.02, double max_shape_m = 0.25);

/// A nearly textureless surface (painted wall, ceiling): `base` BGR with a smooth variation of
/// +-`amplitude` grey levels over ~0.5 m and a faint fine grain; what a real room offers a feature detector
/// on most of its walls.
cv::Mat make_plain_texture(int w, int h, double texel_m, const cv::Scalar& base, double amplitude, uint64_t seed);

/// Wood-like grain: stripes along u of varying width and tone, period ~1-4 cm.
cv::Mat make_grain_texture(int w, int h, double texel_m, const cv::Scalar& base, uint64_t seed);

/// A distinct poster (landmark) image: bold high-contrast pattern, a frame and its id written large.
cv::Mat make_poster(int id, int size_px, uint64_t seed);

}  // namespace rgbd::synth
