#pragma once
// Does a synthetic sequence look, to the methods, like a real one? (`rgbd-bench realism`.)
// The same statistics on both: missing depth overall and near depth edges, depth noise against depth on
// planar patches (PCL RANSAC planes), depth step sizes, keypoints per frame (SIFT, the project's SURF,
// Harris), intensity and gradient histograms, colour noise in flat regions (Immerkaer 1996), image motion
// and its blur (realism_motion.hpp); and, from a results folder that ran the same methods on both,
// Spearman's rank correlation of the two success-rate rankings and of the two ATE rankings. Writes
// realism.md.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "apps/analysis/realism_ranking.hpp"
#include "harness/io/dataset.hpp"

namespace rgbd {

/// Depth bins of the noise and step curves: [0.5, 1), [1, 1.5), ... [4, 4.5) m.
constexpr int kRealismDepthBins = 8;
inline double realism_bin_centre(int b) { return 0.75 + 0.5 * b; }
/// Bins of where the valid depth lies: [0, 0.5), [0.5, 1), ... [4, 4.5), >= 4.5 m.
constexpr int kDepthShareBins = 10;

struct SequenceStats {
  std::string name;
  size_t frames = 0;              ///< frames measured
  double invalid_fraction = 0;    ///< of all pixels, no depth
  double invalid_near_edges = 0;  ///< of the pixels within 5 px of a depth edge, no depth
  std::array<double, kRealismDepthBins>
      noise_m{};  ///< median over planar patches of the residual RMS (NaN: < 5 patches)
  std::array<size_t, kRealismDepthBins> noise_patches{};
  /// The patches' residual RMS, per bin: the noise ratio's interval (median_ratio_interval of
  /// harness/metrics/uncertainty.hpp) rests on them, so 7 patches give a wide one and 700 a narrow one.
  std::array<std::vector<double>, kRealismDepthBins> noise_patch_rms_m;
  std::array<double, kRealismDepthBins> step_m{};  ///< median gap between distinct depth values (NaN: too few)
  /// Of the valid pixels, the fraction in each 0.5 m of depth (kDepthShareBins): how far away the scene is.
  /// The noise grows with z^2, and a method's far points carry it, so two sequences that agree bin by bin on
  /// the noise can still hand the methods very different clouds.
  std::array<double, kDepthShareBins> depth_share{};
  double sift = 0, surf = 0, harris = 0;               ///< keypoints per frame (means)
  double sift_near_edges = 0, sift_without_depth = 0;  ///< fractions of the SIFT keypoints
  double sift_finest = 0;  ///< fraction of the SIFT keypoints at the finest scale (size < 3 px: print, cables, noise)
  /// The same SIFT keypoint in consecutive frames (a keypoint of the next frame within 2.5 px of where the
  /// ground truth moves one with depth, and within 25% of its size; the closest descriptor of those):
  /// median descriptor distance, and the fraction below paper 002's
  /// delta = 100 (what a threshold matcher can find); NaN without ground truth.
  double sift_repeat_distance = NAN, sift_repeat_below_delta = NAN;
  /// Of the nearest-descriptor matches below delta = 100 between consecutive frames (both with depth), the
  /// fraction more than 4 px from where the ground truth puts them: wrong matches a method must reject.
  double sift_wrong_matches = NAN;
  /// Mean colour gradient on the depth edges at the best shift (within +-8 px) over its mean 5-6 px away:
  /// ~1 when depth edges do not follow colour edges, larger the sharper and better registered they are.
  double edge_alignment = 0;
  std::array<int, 2> edge_alignment_shift{};  ///< (du, dv) of that best shift (colour relative to depth)
  std::array<double, 8> intensity_hist{};     ///< grey levels in 8 bins of 32, fractions
  std::array<double, 8> gradient_hist{};      ///< Sobel magnitude (grey levels / px): 0,2,4,8,16,32,64,128,inf
  double gradient_mean = 0;
  double colour_noise = 0;  ///< grey levels, Immerkaer's estimate over flat pixels
};

/// RMS depth residual of camera-frame points to the plane normal . x + offset = 0 (unit normal), over
/// `inliers`: each point's distance to the plane along its own ray, in depth (the perpendicular distance
/// over |normal . (x/z, y/z, 1)|). The sensor's noise is axial, and the perpendicular distance would
/// shrink it by the surface's tilt (by cos 60 deg = 0.5 on fr1/xyz's desk top), so a statistic in it
/// would follow the scene's surface orientations rather than the sensor.
double rms_depth_residual(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& inliers,
                          const Eigen::Vector3d& normal, double offset);

/// The statistics over `sample_frames` frames spread evenly over the sequence.
SequenceStats measure_sequence(const Sequence& seq, size_t sample_frames);

struct RealismSetting : RankingSetting {  // runs_dir and the dataset names: realism_ranking.hpp
  size_t sample_frames = 12;
};

/// Writes OUT_DIR/realism.md; returns its text.
std::string realism_report(const Sequence& synthetic, const Sequence& real, const RealismSetting& setting,
                           const std::string& out_dir);

}  // namespace rgbd
