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

/// Printed text, what papers, book covers and keyboards put on a real desk: lines of random words in
/// `ink` on `paper`, the letters `letter_m` tall, a heading twice that, margins of 1.5 cm. Unlike the
/// shapes above, text repeats itself (the same letters over and over, at the scale of a few pixels), and
/// that is what makes descriptor matching on a real desk ambiguous.
cv::Mat make_print_texture(int w, int h, double texel_m, const cv::Scalar& paper, const cv::Scalar& ink,
                           double letter_m, uint64_t seed);

/// A keyboard seen from above: a grid of light key caps at a 19 mm pitch (ISO/IEC 9995), dark gaps, and one
/// glyph on each cap; as regular as a real one.
cv::Mat make_keyboard_texture(int w, int h, double texel_m, uint64_t seed);

/// A book cover: one colour, a picture block of random shapes, a title and an author line.
cv::Mat make_cover_texture(int w, int h, double texel_m, uint64_t seed);

/// A distinct poster (landmark) image: bold high-contrast pattern, a frame and its id written large.
cv::Mat make_poster(int id, int size_px, uint64_t seed);

}  // namespace rgbd::synth
