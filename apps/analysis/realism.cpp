#include "apps/analysis/realism.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/features/harris.hpp"
#include "algorithms/blocks/features/sift_features.hpp"
#include "algorithms/blocks/features/surf.hpp"
#include "algorithms/blocks/mapping/plane_fit.hpp"
#include "algorithms/blocks/matching/descriptor_matching.hpp"
#include "apps/analysis/realism_motion.hpp"
#include "harness/core/backproject.hpp"
#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/metrics/uncertainty.hpp"

namespace rgbd {
namespace {

int depth_bin(double z) {
  const int b = int(std::floor((z - 0.5) / 0.5));
  return b >= 0 && b < kRealismDepthBins ? b : -1;
}

/// Pixels within 5 px of a depth edge: a valid pixel whose valid neighbour 3 px away (bridging the thin
/// band a sensor leaves empty along an edge) differs by more than 5% of its depth and 3 cm.
cv::Mat near_depth_edges(const cv::Mat& depth) {
  cv::Mat edge(depth.size(), CV_8UC1, cv::Scalar(0));
  const int gap = 3;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      if (z <= 0) continue;
      for (auto [du, dv] : {std::pair{gap, 0}, std::pair{0, gap}}) {
        const int uu = u + du, vv = v + dv;
        if (uu >= depth.cols || vv >= depth.rows) continue;
        const float zn = depth.at<float>(vv, uu);
        if (zn > 0 && std::abs(zn - z) > std::max(0.05f * std::min(z, zn), 0.03f)) edge.at<uchar>(v, u) = 255;
      }
    }
  cv::dilate(edge, edge, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(11, 11)));
  return edge;
}

/// Depth edges against colour edges: the mean colour gradient magnitude at the depth-edge pixels (a
/// valid 4-neighbour differing by more than 5% of the depth) moved by each shift (du, dv) within +-8 px,
/// summed into `sum` / `count` ((2 * 8 + 1)^2 cells, row-major by dv). A depth image registered to its
/// colour image with sharp edges peaks at (0, 0); a blurred or misregistered one is flat.
constexpr int kAlignRadius = 8;
void accumulate_edge_alignment(const cv::Mat& depth, const cv::Mat& gradient, std::vector<double>& sum, double& count) {
  const int R = kAlignRadius, margin = 2 * R;
  for (int v = margin; v < depth.rows - margin; ++v)
    for (int u = margin; u < depth.cols - margin; ++u) {
      const float z = depth.at<float>(v, u), zr = depth.at<float>(v, u + 1), zd = depth.at<float>(v + 1, u);
      const auto jump = [&](float zn) { return z > 0 && zn > 0 && std::abs(zn - z) > 0.05f * std::min(z, zn); };
      if (!jump(zr) && !jump(zd)) continue;
      count += 1;
      for (int dv = -R; dv <= R; ++dv)
        for (int du = -R; du <= R; ++du)
          sum[size_t((dv + R) * (2 * R + 1) + du + R)] += gradient.at<float>(v + dv, u + du);
    }
}

/// Immerkaer, "Fast noise variance estimation", CVIU 1996: sigma = sqrt(pi / 2) / 6 * mean |I * N| with
/// N the difference of two Laplacians, here over the flat pixels only (Sobel magnitude < 4 levels / px) so
/// texture is not counted as noise.
double immerkaer_noise(const cv::Mat& grey, const cv::Mat& gradient) {
  cv::Mat g, r;
  grey.convertTo(g, CV_32F);
  const cv::Matx33f N(1, -2, 1, -2, 4, -2, 1, -2, 1);
  cv::filter2D(g, r, CV_32F, N);
  double sum = 0;
  size_t n = 0;
  for (int v = 1; v + 1 < g.rows; ++v)
    for (int u = 1; u + 1 < g.cols; ++u)
      if (gradient.at<float>(v, u) < 4.f) sum += std::abs(r.at<float>(v, u)), ++n;
  return n ? std::sqrt(M_PI / 2) / 6.0 * sum / double(n) : NAN;
}

/// Keypoints of frame `to` that frame `from`'s keypoints (with depth) land on, moved by the ground truth
/// (T_to_from) and projected with the pinhole model (both frames share any lens distortion, which over one
/// frame interval moves a point by well under the 2.5 px tolerance).
struct SiftRepeat {
  std::vector<double> repeat_distances;
  double matches = 0, wrong = 0;
};
void accumulate_sift_repeat(const blocks::Features2D& from, const cv::Mat& from_depth, const blocks::Features2D& to,
                            const cv::Mat& to_depth, const Pose& T_to_from, const Intrinsics& K, SiftRepeat& out) {
  const std::vector<Eigen::Vector3d> points = backproject_keypoints(K, from_depth, from.keypoints, false);
  std::vector<cv::Point2f> moved(from.keypoints.size(), cv::Point2f(-1e6f, -1e6f));
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;  // no depth
    const Eigen::Vector3d q = T_to_from * points[i];
    if (q.z() > 0) moved[i] = cv::Point2f(float(K.fx * q.x() / q.z() + K.cx), float(K.fy * q.y() / q.z() + K.cy));
  }
  // Repeated keypoints: a keypoint of `to` within 2.5 px and 25% in size (SIFT often puts several at one
  // place, at other scales or orientations); of those, the one whose descriptor is closest. A grid of 4 px
  // cells for the search.
  std::map<std::pair<int, int>, std::vector<int>> grid;
  for (size_t j = 0; j < to.keypoints.size(); ++j)
    grid[{int(to.keypoints[j].pt.x / 4), int(to.keypoints[j].pt.y / 4)}].push_back(int(j));
  for (size_t i = 0; i < moved.size(); ++i) {
    const cv::Point2f m = moved[i];
    if (m.x < 10 || m.y < 10 || m.x > K.width - 10 || m.y > K.height - 10) continue;
    double best = INFINITY;
    for (int gx = int(m.x / 4) - 1; gx <= int(m.x / 4) + 1; ++gx)
      for (int gy = int(m.y / 4) - 1; gy <= int(m.y / 4) + 1; ++gy)
        if (auto it = grid.find({gx, gy}); it != grid.end())
          for (int j : it->second) {
            const double size_ratio = to.keypoints[j].size / from.keypoints[i].size;
            if (cv::norm(to.keypoints[j].pt - m) > 2.5 || size_ratio > 1.25 || size_ratio < 0.8) continue;
            best = std::min(best, cv::norm(from.descriptors.row(int(i)), to.descriptors.row(j), cv::NORM_L2));
          }
    if (std::isfinite(best)) out.repeat_distances.push_back(best);
  }
  // Threshold matches as sift_projection makes them (paper 002 eq 6, delta = 100), both ends with depth.
  for (const cv::DMatch& mt :
       blocks::ThresholdMatcher{{100.0, false, cv::NORM_L2}}.match(from.descriptors, to.descriptors)) {
    const cv::Point2f m = moved[size_t(mt.queryIdx)];
    const cv::Point2f& t = to.keypoints[size_t(mt.trainIdx)].pt;
    if (m.x < -1e5f || !(depth_at(to_depth, t.x, t.y) > 0)) continue;
    out.matches += 1;
    out.wrong += cv::norm(to.keypoints[size_t(mt.trainIdx)].pt - m) > 4.0 ? 1 : 0;
  }
}

/// Histogram intersection of two histograms of fractions: 1 when they are identical, 0 when disjoint.
template <size_t N>
double intersection(const std::array<double, N>& a, const std::array<double, N>& b) {
  double sum = 0;
  for (size_t k = 0; k < N; ++k) sum += std::min(a[k], b[k]);
  return sum;
}

}  // namespace

double rms_depth_residual(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& inliers,
                          const Eigen::Vector3d& normal, double offset) {
  if (inliers.empty()) return NAN;
  double ss = 0;
  for (int j : inliers) {
    const Eigen::Vector3d& p = points[size_t(j)];
    const double dz = (normal.dot(p) + offset) / std::abs(normal.dot(p / p.z()));
    ss += dz * dz;
  }
  return std::sqrt(ss / double(inliers.size()));
}

namespace {

/// What measure_sequence sums over the sampled frames before it divides.
struct FrameSums {
  std::array<std::vector<double>, kRealismDepthBins> residuals;  ///< per depth bin, each planar patch's RMS residual
  std::array<std::set<float>, kRealismDepthBins> levels;         ///< per depth bin, the distinct depth values
  std::vector<double> align_sum = std::vector<double>(size_t((2 * kAlignRadius + 1) * (2 * kAlignRadius + 1)), 0.0);
  double align_count = 0;
  double invalid = 0, pixels = 0, edge_invalid = 0, edge_pixels = 0, grad_sum = 0, sift_near_edge = 0,
         sift_no_depth = 0;
  double sift_finest = 0;
  SiftRepeat repeat;
};

/// Missing depth, overall and near depth edges; where the valid depth lies; its distinct levels.
void accumulate_depth(const cv::Mat& d, const cv::Mat& edges, SequenceStats& st, FrameSums& sums) {
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u) {
      const bool missing = !(d.at<float>(v, u) > 0);
      sums.invalid += missing, sums.pixels += 1;
      if (edges.at<uchar>(v, u)) sums.edge_invalid += missing, sums.edge_pixels += 1;
      if (!missing) {
        st.depth_share[size_t(std::min(int(d.at<float>(v, u) / 0.5f), kDepthShareBins - 1))] += 1;
        const int b = depth_bin(d.at<float>(v, u));
        if (b >= 0 && sums.levels[b].size() < 200000) sums.levels[b].insert(d.at<float>(v, u));
      }
    }
}

/// Depth noise on planar patches: 24 x 24 px windows almost fully valid, a RANSAC plane holding 90% of
/// their points; the RMS of the inliers' depth residuals to it, by the patch's median depth.
void accumulate_plane_noise(const cv::Mat& d, const Intrinsics& K, blocks::PlaneFit& planes, FrameSums& sums) {
  const int w = 24;
  for (int v0 = 0; v0 + w <= d.rows; v0 += w)
    for (int u0 = 0; u0 + w <= d.cols; u0 += w) {
      std::vector<Eigen::Vector3d> pts;
      std::vector<double> zs;
      for (int v = v0; v < v0 + w; ++v)
        for (int u = u0; u < u0 + w; ++u) {
          const double z = d.at<float>(v, u);
          if (z > 0) pts.emplace_back((u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z), zs.push_back(z);
        }
      if (pts.size() < size_t(0.9 * w * w)) continue;
      const double zm = median_of_finite(zs);
      const int b = depth_bin(zm);
      if (b < 0) continue;
      planes.setting.distance_threshold = std::clamp(0.008 * zm * zm, 0.006, 0.08);  // ~3x the axial noise
      const auto fit = planes.fit(pts);
      if (!fit.ok || fit.inliers.size() < size_t(0.9 * pts.size())) continue;
      if (std::abs(fit.normal.z()) < 0.5) continue;  // steeper than 60 deg to the axis: grazing, not noise
      sums.residuals[b].push_back(rms_depth_residual(pts, fit.inliers, fit.normal, fit.offset));
    }
}

/// Where the SIFT keypoints fall: on a depth edge (within 5 px, where depth is least reliable) or on no
/// depth at all, which is what a method that lifts keypoints to 3D has to cope with; and how the same
/// keypoints look a frame interval later (with ground truth only).
void accumulate_sift(const Sequence& seq, size_t i, const RgbdFrame& fr, const cv::Mat& grey, const cv::Mat& edges,
                     const blocks::SiftDetector& sift, SequenceStats& st, FrameSums& sums) {
  const cv::Mat& d = fr.depth;
  const blocks::Features2D features = sift.detect_and_describe(grey);
  const auto& keys = features.keypoints;
  st.sift += double(keys.size());
  if (i + 1 < seq.frames.size() && seq.frames[i].gt_pose && seq.frames[i + 1].gt_pose) {
    const RgbdFrame next = load_frame(seq, i + 1);
    cv::Mat next_grey;
    cv::cvtColor(next.bgr, next_grey, cv::COLOR_BGR2GRAY);
    accumulate_sift_repeat(features, d, sift.detect_and_describe(next_grey), next.depth,
                           seq.frames[i + 1].gt_pose->inverse() * *seq.frames[i].gt_pose, seq.intrinsics, sums.repeat);
  }
  for (const cv::KeyPoint& kp : keys) {
    sums.sift_finest += kp.size < 3.f ? 1 : 0;
    const int u = std::clamp(int(std::lround(kp.pt.x)), 0, d.cols - 1),
              v = std::clamp(int(std::lround(kp.pt.y)), 0, d.rows - 1);
    sums.sift_near_edge += edges.at<uchar>(v, u) ? 1 : 0;
    sums.sift_no_depth += d.at<float>(v, u) > 0 ? 0 : 1;
  }
}

/// Intensity and gradient histograms, the mean gradient, colour noise and where colour edges meet depth edges.
void accumulate_gradients(const cv::Mat& grey, const cv::Mat& d, SequenceStats& st, FrameSums& sums) {
  cv::Mat gx, gy, mag;
  cv::Sobel(grey, gx, CV_32F, 1, 0, 3, 1.0 / 8);
  cv::Sobel(grey, gy, CV_32F, 0, 1, 3, 1.0 / 8);
  cv::magnitude(gx, gy, mag);
  const float edges_g[8] = {2, 4, 8, 16, 32, 64, 128, 1e9f};
  for (int v = 0; v < grey.rows; ++v)
    for (int u = 0; u < grey.cols; ++u) {
      st.intensity_hist[grey.at<uchar>(v, u) / 32] += 1;
      const float m = mag.at<float>(v, u);
      sums.grad_sum += m;
      st.gradient_hist[std::upper_bound(edges_g, edges_g + 8, m) - edges_g] += 1;
    }
  st.colour_noise += immerkaer_noise(grey, mag);
  accumulate_edge_alignment(d, mag, sums.align_sum, sums.align_count);
}

/// The sums divided into fractions, means and medians.
void finish_stats(const FrameSums& sums, const Intrinsics& K, SequenceStats& st) {
  {  // the alignment's peak against its ring 5-6 px out
    const int R = kAlignRadius;
    double ring = 0, ring_n = 0, peak = -1;
    for (int dv = -R; dv <= R; ++dv)
      for (int du = -R; du <= R; ++du) {
        const double m = sums.align_sum[size_t((dv + R) * (2 * R + 1) + du + R)];
        if (m > peak) peak = m, st.edge_alignment_shift = {du, dv};
        if (const int c = std::max(std::abs(du), std::abs(dv)); c == 5 || c == 6) ring += m, ring_n += 1;
      }
    st.edge_alignment = sums.align_count > 0 && ring > 0 ? peak / (ring / ring_n) : NAN;
  }
  const double frames = double(st.frames), px = frames * double(K.width) * double(K.height);
  st.invalid_fraction = sums.invalid / sums.pixels;
  st.invalid_near_edges = sums.edge_pixels > 0 ? sums.edge_invalid / sums.edge_pixels : NAN;
  st.sift_near_edges = st.sift > 0 ? sums.sift_near_edge / st.sift : NAN;
  st.sift_without_depth = st.sift > 0 ? sums.sift_no_depth / st.sift : NAN;
  st.sift_finest = st.sift > 0 ? sums.sift_finest / st.sift : NAN;
  const auto& repeat = sums.repeat;
  if (!repeat.repeat_distances.empty()) {
    st.sift_repeat_distance = median_of_finite(repeat.repeat_distances);
    st.sift_repeat_below_delta = double(std::count_if(repeat.repeat_distances.begin(), repeat.repeat_distances.end(),
                                                      [](double x) { return x < 100.0; })) /
                                 double(repeat.repeat_distances.size());
  }
  if (repeat.matches > 0) st.sift_wrong_matches = repeat.wrong / repeat.matches;
  st.sift /= frames, st.surf /= frames, st.harris /= frames, st.colour_noise /= frames;
  st.gradient_mean = sums.grad_sum / px;
  for (auto& h : st.intensity_hist) h /= px;
  for (auto& h : st.gradient_hist) h /= px;
  for (auto& h : st.depth_share) h /= std::max(sums.pixels - sums.invalid, 1.0);
  for (int b = 0; b < kRealismDepthBins; ++b) {
    st.noise_patches[b] = sums.residuals[b].size();
    st.noise_patch_rms_m[b] = sums.residuals[b];
    st.noise_m[b] = sums.residuals[b].size() >= 5 ? median_of_finite(sums.residuals[b]) : NAN;
    std::vector<double> gaps;
    float prev = -1;
    for (float z : sums.levels[b]) {
      if (prev > 0) gaps.push_back(double(z) - double(prev));
      prev = z;
    }
    st.step_m[b] = gaps.size() >= 10 ? median_of_finite(gaps) : NAN;
  }
}

}  // namespace

SequenceStats measure_sequence(const Sequence& seq, size_t sample_frames) {
  if (seq.frames.empty()) throw InputError(seq.root + ": no frames to measure");
  SequenceStats st;
  st.name = seq.name;
  const size_t n = std::min(sample_frames, seq.frames.size());
  FrameSums sums;
  blocks::PlaneFit planes;
  const blocks::SiftDetector sift{};
  const blocks::Surf surf{blocks::Surf::Setting{}};
  const blocks::HarrisDetector harris{};
  for (size_t k = 0; k < n; ++k) {
    const size_t i = n == 1 ? 0 : k * (seq.frames.size() - 1) / (n - 1);
    const RgbdFrame fr = load_frame(seq, i);
    ++st.frames;
    const cv::Mat edges = near_depth_edges(fr.depth);
    accumulate_depth(fr.depth, edges, st, sums);
    accumulate_plane_noise(fr.depth, seq.intrinsics, planes, sums);
    cv::Mat grey;
    cv::cvtColor(fr.bgr, grey, cv::COLOR_BGR2GRAY);
    accumulate_sift(seq, i, fr, grey, edges, sift, st, sums);
    st.surf += double(surf.detect_blobs(grey).size());
    st.harris += double(harris.detect(grey).size());
    accumulate_gradients(grey, fr.depth, st, sums);
  }
  finish_stats(sums, seq.intrinsics, st);
  return st;
}

namespace {

double ratio(double x, double y) { return y != 0 && std::isfinite(x) && std::isfinite(y) ? x / y : NAN; }

std::string comma_list(const std::vector<std::string>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return v.empty() ? std::string("none") : out;
}

/// Missing depth, edges, keypoints, gradients, colour noise and image motion, synthetic beside real.
std::string image_statistics_table(const SequenceStats& a, const SequenceStats& b, const MotionStats& ma,
                                   const MotionStats& mb) {
  MarkdownTable t({"statistic", "synthetic", "real", "ratio"}, "lrrr");
  // The print score (experiments/tuning/kinect_speed_optics.yaml's optics rule): the mean |log(ratio)| over
  // the keypoint and image rows marked *, 0 when the synthetic sequence matches the real one on all of them.
  double log_sum = 0;
  int scored_rows = 0;
  auto row = [&](const std::string& what, double x, double y, int digits, bool scored = false) {
    t.row({what + (scored ? " *" : ""), format_cell(x, digits), format_cell(y, digits), format_cell(ratio(x, y), 2)});
    if (scored) {
      log_sum += std::abs(std::log(ratio(x, y)));
      ++scored_rows;
    }
  };
  row("missing depth, all pixels", a.invalid_fraction, b.invalid_fraction, 4);
  row("missing depth, within 5 px of a depth edge", a.invalid_near_edges, b.invalid_near_edges, 4);
  row("depth edges on colour edges: gradient at the best shift over the 5-6 px ring", a.edge_alignment,
      b.edge_alignment, 2);
  row("SIFT keypoints / frame", a.sift, b.sift, 0, true);
  row("SIFT keypoints within 5 px of a depth edge (fraction)", a.sift_near_edges, b.sift_near_edges, 3);
  row("SIFT keypoints without depth (fraction)", a.sift_without_depth, b.sift_without_depth, 3);
  row("SIFT keypoints at the finest scale, size < 3 px (fraction)", a.sift_finest, b.sift_finest, 3, true);
  row("same SIFT keypoint one frame later (ground truth): median descriptor distance", a.sift_repeat_distance,
      b.sift_repeat_distance, 0, true);
  row("same SIFT keypoint one frame later: fraction with distance < 100 (paper 002's delta)", a.sift_repeat_below_delta,
      b.sift_repeat_below_delta, 3, true);
  row("SIFT matches below delta 100 to the next frame more than 4 px off the ground truth (fraction)",
      a.sift_wrong_matches, b.sift_wrong_matches, 3, true);
  row("SURF keypoints / frame (own SURF, Hessian 100)", a.surf, b.surf, 0, true);
  row("Harris corners / frame (max 500)", a.harris, b.harris, 0, true);
  row("mean gradient [grey levels / px]", a.gradient_mean, b.gradient_mean, 2, true);
  row("colour noise, flat regions [grey levels] (Immerkaer)", a.colour_noise, b.colour_noise, 2, true);
  // Over every frame with ground truth, not the sample: apps/analysis/realism_motion.hpp.
  row("image motion per frame (ground truth, pixels with depth): median px", ma.motion_1_px, mb.motion_1_px, 2);
  row("image motion between frames 5 apart (a stride-5 pair): median px", ma.motion_5_px, mb.motion_5_px, 1);
  row("sharpness (Laplacian variance) of the fastest third of frames over the slowest third",
      ma.sharpness_fast_over_slow, mb.sharpness_fast_over_slow, 2);
  return t.str() + "\nPrint score: " + format_cell(log_sum / scored_rows, 3) + ", the mean |log(ratio)| over the " +
         std::to_string(scored_rows) + " rows marked *.\n";
}

/// The intensity and gradient histograms with their intersections, and where colour meets depth edges.
std::string histogram_section(const SequenceStats& a, const SequenceStats& b) {
  std::string md = "\nHistogram intersection (1 = identical): intensity " +
                   format_cell(intersection(a.intensity_hist, b.intensity_hist), 3) + ", gradient magnitude " +
                   format_cell(intersection(a.gradient_hist, b.gradient_hist), 3) + ".\n";
  auto shift = [](const SequenceStats& x) {
    return "(" + std::to_string(x.edge_alignment_shift[0]) + ", " + std::to_string(x.edge_alignment_shift[1]) + ") px";
  };
  md += "The colour gradient on depth edges peaks with colour moved by " + shift(a) +
        " from depth in the synthetic sequence, " + shift(b) + " in the real one.\n\n";
  MarkdownTable t(
      {"bin", "intensity syn", "intensity real", "gradient bin [levels/px]", "gradient syn", "gradient real"},
      "lrrlrr");
  const char* gb[8] = {"0-2", "2-4", "4-8", "8-16", "16-32", "32-64", "64-128", ">128"};
  for (int k = 0; k < 8; ++k)
    t.row({std::to_string(32 * k) + "-" + std::to_string(32 * k + 31), format_cell(a.intensity_hist[k], 3),
           format_cell(b.intensity_hist[k], 3), gb[k], format_cell(a.gradient_hist[k], 3),
           format_cell(b.gradient_hist[k], 3)});
  return md + t.str();
}

/// The depth-noise curve: per depth bin the ratio and its interval; which bins lie surely inside or
/// outside 0.7-1.3.
struct NoiseCurve {
  std::string markdown;
  std::vector<double> ratios;
  std::vector<std::string> surely_outside, surely_inside;
};

NoiseCurve noise_section(const SequenceStats& a, const SequenceStats& b) {
  NoiseCurve c;
  MarkdownTable t({"depth [m]", "noise syn [mm]", "noise real [mm]", "ratio", "ratio 95% interval",
                   "patches syn / real", "step syn [mm]", "step real [mm]"},
                  "lrrrllrr");
  for (int k = 0; k < kRealismDepthBins; ++k) {
    const double r = ratio(a.noise_m[k], b.noise_m[k]);
    Interval ci{NAN, NAN};
    if (std::isfinite(r)) {
      c.ratios.push_back(r);
      ci = median_ratio_interval(a.noise_patch_rms_m[k], b.noise_patch_rms_m[k], 1);
      const std::string bin = format_cell(realism_bin_centre(k), 2) + " m";
      if (ci.lo > 1.3 || ci.hi < 0.7) c.surely_outside.push_back(bin);
      if (ci.lo >= 0.7 && ci.hi <= 1.3) c.surely_inside.push_back(bin);
    }
    t.row({format_cell(realism_bin_centre(k), 2), format_cell(a.noise_m[k] * 1000, 2),
           format_cell(b.noise_m[k] * 1000, 2), format_cell(r, 2),
           std::isfinite(ci.lo) ? "[" + format_cell(ci.lo, 2) + ", " + format_cell(ci.hi, 2) + "]" : std::string("–"),
           std::to_string(a.noise_patches[k]) + " / " + std::to_string(b.noise_patches[k]),
           format_cell(a.step_m[k] * 1000, 2), format_cell(b.step_m[k] * 1000, 2)});
  }
  c.markdown =
      "\n## Depth noise and depth steps against depth\n\nNoise: median over 24 x 24 px planar patches (a RANSAC "
      "plane holding >= 90% of the patch, facing the camera within 60 deg) of the RMS depth residual to the "
      "plane (along each pixel's ray, so a tilted surface does not shrink it); "
      "steps: median gap between distinct depth values in the bin. The ratio's interval: 95% percentile "
      "bootstrap over each side's patches (2000 resamples, seed 1).\n\n" +
      t.str();
  c.markdown += "\nBins whose whole 95% interval lies within 0.7-1.3: " + comma_list(c.surely_inside) +
                "; wholly outside it: " + comma_list(c.surely_outside) +
                "; the rest cannot be placed on either side with these patches.\n";
  return c;
}

std::string depth_share_section(const SequenceStats& a, const SequenceStats& b) {
  MarkdownTable t({"depth [m]", "synthetic", "real"}, "lrr");
  for (int k = 0; k < kDepthShareBins; ++k)
    t.row({k + 1 < kDepthShareBins ? format_cell(0.5 * k, 1) + "-" + format_cell(0.5 * (k + 1), 1)
                                   : ">= " + format_cell(0.5 * k, 1),
           format_cell(a.depth_share[size_t(k)], 3), format_cell(b.depth_share[size_t(k)], 3)});
  return "\nWhere the depth lies: of the valid pixels, the fraction in each 0.5 m of depth. Histogram intersection " +
         format_cell(intersection(a.depth_share, b.depth_share), 3) + " (1 = identical).\n\n" + t.str();
}

/// The targets that need no runs (missing depth, the noise curve); the ranking's rows join them.
MarkdownTable targets_without_runs(const SequenceStats& a, const SequenceStats& b, const NoiseCurve& noise) {
  const double inv_ratio = ratio(a.invalid_fraction, b.invalid_fraction);
  double worst_noise = 0;
  for (double r : noise.ratios) worst_noise = std::max(worst_noise, std::abs(r - 1));
  MarkdownTable targets({"target", "measured", "met"}, "lll");
  auto met = [](bool ok) { return ok ? std::string("yes") : std::string("**no**"); };
  targets.row({"missing-depth fraction within 30% of the real one", "ratio " + format_cell(inv_ratio, 2),
               met(std::isfinite(inv_ratio) && std::abs(inv_ratio - 1) <= 0.3)});
  targets.row({"depth-noise curve within 30% in every bin measured on both",
               std::to_string(noise.ratios.size()) + " bins, worst ratio off by " + format_cell(100 * worst_noise, 0) +
                   "%; wholly outside 0.7-1.3 by its 95% interval: " + comma_list(noise.surely_outside),
               met(!noise.ratios.empty() && worst_noise <= 0.3)});
  return targets;
}

}  // namespace

std::string realism_report(const Sequence& syn, const Sequence& real, const RealismSetting& s,
                           const std::string& out_dir) {
  const SequenceStats a = measure_sequence(syn, s.sample_frames), b = measure_sequence(real, s.sample_frames);
  const MotionStats ma = measure_motion(syn), mb = measure_motion(real);
  std::string md = "# Realism: " + a.name + " (synthetic) vs " + b.name +
                   " (real)\n\n"
                   "Written by `rgbd-bench realism` (apps/analysis/realism.cpp) over " +
                   std::to_string(a.frames) + " and " + std::to_string(b.frames) +
                   " frames spread evenly over the two sequences.\n\n"
                   "## Depth, images and keypoints\n\n" +
                   image_statistics_table(a, b, ma, mb);
  md += histogram_section(a, b);
  const NoiseCurve noise = noise_section(a, b);
  md += noise.markdown + depth_share_section(a, b);
  MarkdownTable targets = targets_without_runs(a, b, noise);
  if (!s.runs_dir.empty()) {  // the ranking of methods
    const RankingSection ranking = rank_methods(s);
    md += ranking.markdown;
    for (const auto& row : ranking.target_rows) targets.row(row);
  }
  md += "\n## Targets\n\n" + targets.str();
  std::filesystem::create_directories(out_dir);
  write_file_atomic((std::filesystem::path(out_dir) / "realism.md").string(), md);
  return md;
}

}  // namespace rgbd
