#include "harness/synth/kinect_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "harness/core/depth_noise.hpp"
#include "harness/synth/depth_effects.hpp"
#include "harness/synth/noise.hpp"

namespace rgbd::synth {
namespace {

// Purposes of the counter-based draws, so no two effects share a random number.
enum Draw : uint64_t { kLateral = 1, kGrazing, kMaterial, kEdge, kAxial, kColour0, kColour1, kColour2, kCorrelated };

inline uint64_t draw_key(uint64_t seed, uint64_t pixel, Draw what) {
  return splitmix64(seed * 0x100000001b3ULL + what) ^ (pixel * 0x9E3779B97F4A7C15ULL);
}

/// Chance that a return at incidence acos(cos_i) drops out: none below grazing_start_deg, rising linearly to
/// certain at grazing_end_deg.
double grazing_dropout(const KinectSetting& s, double cos_i) {
  const double angle = std::acos(std::min(1.0, cos_i)) * 180 / M_PI;
  return std::clamp((angle - s.grazing_start_deg) / (s.grazing_end_deg - s.grazing_start_deg), 0.0, 1.0);
}

/// Chance that the surface's material loses the return: IR-dark surfaces absorb the pattern; a specular one
/// reflects it away, always within the highlight cone.
double material_dropout(const KinectSetting& s, const Material& mat, double cos_i, double cos_highlight) {
  double p = 0;
  if (mat.ir_dark) p = s.dark_dropout;
  if (mat.specular) p = cos_i > cos_highlight ? 1.0 : std::max(p, s.specular_dropout);
  return p;
}

/// Fixed world light direction for the Lambertian term of the colour (two-sided: |n . l|).
const Eigen::Vector3f kLight = Eigen::Vector3f(0.3f, 0.2f, 0.93f).normalized();

}  // namespace

KinectRenderer::KinectRenderer(const MeshScene& scene, const Intrinsics& K, const KinectSetting& s)
    : scene_(scene), caster_(scene.mesh), K_(K), s_(s) {
  if (s.distortion) K_.distortion = intrinsics_preset("fr1")->distortion;
  rays_.resize(size_t(K_.width) * size_t(K_.height));
  if (s.ir_offset_m > 0) {  // the IR camera: the ideal pinhole of the same focal length
    ir_rays_.resize(rays_.size());
    for (int v = 0; v < K_.height; ++v)
      for (int u = 0; u < K_.width; ++u)
        ir_rays_[size_t(v) * K_.width + u] = Eigen::Vector2f(float((u - K_.cx) / K_.fx), float((v - K_.cy) / K_.fy));
  }
  if (!K_.has_distortion()) {
    for (int v = 0; v < K_.height; ++v)
      for (int u = 0; u < K_.width; ++u)
        rays_[size_t(v) * K_.width + u] = Eigen::Vector2f(float((u - K_.cx) / K_.fx), float((v - K_.cy) / K_.fy));
    return;
  }
  // Each distorted pixel's ray: OpenCV's iterative undistortion of the pixel centre.
  std::vector<cv::Point2f> pixels, normalised;
  pixels.reserve(rays_.size());
  for (int v = 0; v < K_.height; ++v)
    for (int u = 0; u < K_.width; ++u) pixels.emplace_back(float(u), float(v));
  const cv::Matx33d cam(K_.fx, 0, K_.cx, 0, K_.fy, K_.cy, 0, 0, 1);
  const std::vector<double> dist(K_.distortion.begin(), K_.distortion.end());
  cv::undistortPoints(pixels, normalised, cam, dist, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-9));
  for (size_t i = 0; i < rays_.size(); ++i) rays_[i] = Eigen::Vector2f(normalised[i].x, normalised[i].y);
}

void KinectRenderer::fatten_foreground(cv::Mat& exact, cv::Mat& dropped) const {
  // The nearest returned depth within the radius is a grey erosion (a min filter) of the depth with the
  // pixels that returned none set to +inf, over a disc-shaped kernel: OpenCV's vectorised erode, not a
  // neighbourhood loop per pixel (which cost ~40 ms a VGA frame at 4 px).
  const int r = int(std::floor(s_.fattening_px));
  cv::Mat kernel(2 * r + 1, 2 * r + 1, CV_8UC1, cv::Scalar(0));
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du)
      if (du * du + dv * dv <= s_.fattening_px * s_.fattening_px) kernel.at<uchar>(dv + r, du + r) = 1;
  cv::Mat returned = exact.clone(), nearest;
  returned.setTo(std::numeric_limits<float>::infinity(), dropped != 0);
  cv::erode(returned, nearest, kernel);  // the default border never wins a min
#pragma omp parallel for schedule(static)
  for (int v = 0; v < exact.rows; ++v) {
    float* z = exact.ptr<float>(v);
    uchar* why = dropped.ptr<uchar>(v);
    const float* zn = nearest.ptr<float>(v);
    for (int u = 0; u < exact.cols; ++u) {
      if (!std::isfinite(zn[u])) continue;  // nothing returned depth within the radius
      // A shadowed pixel takes any returned depth; a returned one only a depth nearer by the jump.
      if ((why[u] == kShadowed) || (why[u] == 0 && z[u] > 0 && zn[u] < float(z[u] * (1.0 - s_.edge_jump))))
        z[u] = zn[u], why[u] = 0;
    }
  }
}

void KinectRenderer::render_depth(const PoseAt& pose_at, double t_depth, bool effects, uint64_t seed,
                                  cv::Mat& depth) const {
  const int W = K_.width, H = K_.height;
  cv::Mat exact(H, W, CV_32FC1), dropped(H, W, CV_8UC1, cv::Scalar(0));
  gaussian_table();
  cast_depth(pose_at, t_depth, effects, seed, exact, dropped);
  if (effects && s_.fattening_px > 0) fatten_foreground(exact, dropped);
  measure_depth(exact, dropped, effects, seed, depth);
  if (!registers(effects)) return;
  Intrinsics ir = K_;
  ir.distortion = {0, 0, 0, 0, 0};
  depth = register_depth_to_colour(depth, ir, K_, s_.ir_offset_m, s_.registration_dx_px, s_.registration_dy_px,
                                   s_.edge_jump);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u)
      if (outside_border(u, v)) depth.at<float>(v, u) = 0.f;
}

bool KinectRenderer::registers(bool effects) const { return effects && s_.ir_offset_m > 0; }

void KinectRenderer::cast_depth(const PoseAt& pose_at, double t_depth, bool effects, uint64_t seed, cv::Mat& exact,
                                cv::Mat& dropped) const {
  const int W = K_.width, H = K_.height;
  const Pose T_stamp = pose_at(t_depth);
  const double cos_highlight = std::cos(s_.highlight_deg * M_PI / 180);
  // The IR camera (KinectSetting::ir_offset_m): its own undistorted pinhole beside the colour camera.
  const bool ir_view = registers(effects);
  const std::vector<Eigen::Vector2f>& pixel_rays = ir_view ? ir_rays_ : rays_;
  const bool depth_shutter = effects && s_.depth_rolling_shutter;

#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < H; ++v) {
    // Row v's pose: the stamp's, or with the IR camera's rolling shutter the row's own exposure time.
    const Pose T = depth_shutter ? pose_at(t_depth + s_.depth_readout_s * (double(v) / H - 0.5)) : T_stamp;
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f o = ir_view ? Eigen::Vector3f((T * Eigen::Vector3d(-s_.ir_offset_m, 0, 0)).cast<float>())
                                      : Eigen::Vector3f(T.translation().cast<float>());
    const Eigen::Vector3f projector = o + R * Eigen::Vector3f(float(s_.baseline_m), 0, 0);
    std::vector<Ray> rays(W), shadow(W);
    std::vector<Eigen::Vector3f> centre(W);
    std::vector<RayHit> hits(W);
    std::vector<uint8_t> blocked(W, 0);
    float* z_row = exact.ptr<float>(v);
    uchar* drop_row = dropped.ptr<uchar>(v);
    for (int u = 0; u < W; ++u) {
      Eigen::Vector2f xy = pixel_rays[size_t(v) * W + u];
      centre[u] = R * Eigen::Vector3f(xy.x(), xy.y(), 1.f);
      if (effects && s_.lateral_px > 0) {  // lateral noise: the jittered ray picks the surface the pixel sees
        double gx, gy;
        gaussian_pair(draw_key(seed, uint64_t(v) * W + u, kLateral), gx, gy);
        xy += Eigen::Vector2f(float(gx * s_.lateral_px / K_.fx), float(gy * s_.lateral_px / K_.fy));
      }
      rays[u].origin = o;
      rays[u].direction = R * Eigen::Vector3f(xy.x(), xy.y(), 1.f);  // unit camera z: t is the depth
      rays[u].t_near = 0.01f;
    }
    caster_.intersect(rays.data(), hits.data(), size_t(W));
    int shadows = 0;
    std::vector<int> shadow_pixel(W);
    for (int u = 0; u < W; ++u) {
      const RayHit& h = hits[u];
      if (h.triangle < 0) {
        z_row[u] = 0.f, drop_row[u] = 1;
        continue;
      }
      z_row[u] = h.t;
      if (!effects) continue;
      const uint64_t pixel = uint64_t(v) * W + u;
      const Eigen::Vector3f n = triangle_normal(scene_.mesh, h.triangle);
      // The depth is that surface's along the pixel's own ray: Nguyen et al. 2012 measure the lateral
      // noise at edges (sec. 4.2) and find the axial noise flat over 10-60 deg (fig. 7), which a jitter of
      // every ray over a tilted surface (depth scatter ~ z tan(theta) sigma_L / f) would contradict; so
      // the jitter moves edges, and inside a surface sigma_z alone (drawn below) is the scatter.
      const float n_jit = n.dot(rays[u].direction), n_centre = n.dot(centre[u]);
      if (std::abs(n_centre) > 1e-3f * centre[u].norm() && n_jit * n_centre > 0) z_row[u] = h.t * n_jit / n_centre;
      const Eigen::Vector3f d = centre[u], p = o + z_row[u] * d;
      const double cos_i = std::abs(double(n.dot(d)) / double(d.norm()));
      const Material& mat = scene_.mesh.materials[scene_.mesh.material[h.triangle]];
      if (uniform01(draw_key(seed, pixel, kGrazing)) < grazing_dropout(s_, cos_i) ||
          uniform01(draw_key(seed, pixel, kMaterial)) < material_dropout(s_, mat, cos_i, cos_highlight)) {
        drop_row[u] = 1;
        continue;
      }
      if (s_.projector_shadow) {  // can the projector light this point? (a ray from it to the projector)
        const Eigen::Vector3f to = projector - p;
        const float len = to.norm();
        shadow[shadows] = Ray{p, to, 0.002f / len, 1.f - 0.002f / len};
        shadow_pixel[shadows++] = u;
      }
    }
    if (shadows > 0) {
      caster_.occluded(shadow.data(), blocked.data(), size_t(shadows));
      for (int k = 0; k < shadows; ++k)
        if (blocked[k]) drop_row[shadow_pixel[k]] = kShadowed;
    }
  }
}

void KinectRenderer::measure_depth(const cv::Mat& exact, const cv::Mat& dropped, bool effects, uint64_t seed,
                                   cv::Mat& depth) const {
  const int W = K_.width, H = K_.height;
  const double fb = s_.ir_focal_px * s_.baseline_m;  // disparity in IR pixels
  const std::vector<Eigen::Vector2f>& pixel_rays = registers(effects) ? ir_rays_ : rays_;
  depth.create(H, W, CV_32FC1);
  const int r = int(std::ceil(s_.edge_px));
  // With the registration the border is the colour image's, so it is cut after registering.
  const bool registering = registers(effects);
  const bool distorting = effects && (s_.depth_scale_error != 0 || s_.depth_radial_error != 0);
  const double correlated = effects && s_.axial_noise ? s_.correlated_noise_fraction : 0.0;
  const cv::Mat field = correlated > 0
                            ? correlated_normal_field(W, H, s_.noise_correlation_px, draw_key(seed, 0, kCorrelated))
                            : cv::Mat();
  const double white_share = std::sqrt(1.0 - correlated), field_share = std::sqrt(correlated);
#pragma omp parallel for schedule(static)
  for (int v = 0; v < H; ++v) {
    const float* z_row = exact.ptr<float>(v);
    const uchar* drop_row = dropped.ptr<uchar>(v);
    float* out = depth.ptr<float>(v);
    for (int u = 0; u < W; ++u) {
      double z = z_row[u];
      if (drop_row[u] || z <= 0) {
        out[u] = 0.f;
        continue;
      }
      if (!effects) {
        out[u] = float(z);
        continue;
      }
      if (!registering && outside_border(u, v)) {
        out[u] = 0.f;  // outside the registered depth camera's view
        continue;
      }
      const uint64_t pixel = uint64_t(v) * W + u;
      if (s_.edge_dropout > 0 && r > 0) {  // a correlation window across a depth jump
        bool edge = false;
        for (int dv = -r; dv <= r && !edge; ++dv)
          for (int du = -r; du <= r && !edge; ++du) {
            const int vv = v + dv, uu = u + du;
            if (vv < 0 || vv >= H || uu < 0 || uu >= W || du * du + dv * dv > s_.edge_px * s_.edge_px) continue;
            const float zn = exact.at<float>(vv, uu);
            edge = zn <= 0 || std::abs(zn - z) > s_.edge_jump * z;
          }
        if (edge && uniform01(draw_key(seed, pixel, kEdge)) < s_.edge_dropout) {
          out[u] = 0.f;
          continue;
        }
      }
      if (distorting) {  // the sensor's systematic error, seen along the IR pixel's ray
        const Eigen::Vector2f& xy = pixel_rays[size_t(v) * W + u];
        z *= depth_distortion_factor(xy.x(), xy.y(), s_.depth_scale_error, s_.depth_radial_error);
      }
      if (s_.axial_noise) {  // in disparity: sigma_d = sigma_z f b / z^2
        double g0, g1;
        gaussian_pair(draw_key(seed, pixel, kAxial), g0, g1);
        if (correlated > 0) g0 = white_share * g0 + field_share * field.at<float>(v, u);
        const double d = fb / z + pre_quantisation_sigma(z, s_) * fb / (z * z) * g0;
        z = d > 0 ? fb / d : 0.0;
      }
      if (s_.quantise) z = quantise_depth(z, s_);
      out[u] = (z >= s_.min_depth && z <= s_.max_depth) ? float(z) : 0.f;
    }
  }
}

bool KinectRenderer::outside_border(int u, int v) const {
  return v < s_.border_top_px || v >= K_.height - s_.border_bottom_px || u < s_.border_left_px ||
         u >= K_.width - s_.border_right_px;
}

int KinectRenderer::blur_samples(const PoseAt& pose_at, double t, double exposure_s) const {
  if (!s_.motion_blur || exposure_s <= 0) return 1;
  const Pose a = pose_at(t - exposure_s / 2), b = pose_at(t + exposure_s / 2);
  double motion = 0;
  for (const Eigen::Vector2d q : {Eigen::Vector2d(0, 0), Eigen::Vector2d(-0.55, -0.42), Eigen::Vector2d(0.55, 0.42),
                                  Eigen::Vector2d(0.55, -0.42), Eigen::Vector2d(-0.55, 0.42)}) {
    const Eigen::Vector3d world = a * Eigen::Vector3d(2 * q.x(), 2 * q.y(), 2.0);
    const Eigen::Vector3d in_b = b.inverse() * world;
    if (in_b.z() <= 0) continue;
    const double du = K_.fx * (in_b.x() / in_b.z() - q.x()), dv = K_.fy * (in_b.y() / in_b.z() - q.y());
    motion = std::max(motion, std::hypot(du, dv));
  }
  return std::clamp(int(std::ceil(motion / std::max(s_.blur_sample_px, 1e-3))), 1, 12);
}

void KinectRenderer::render_colour(const PoseAt& pose_at, double t_colour, double lighting, bool effects, uint64_t seed,
                                   cv::Mat& bgr) const {
  const int W = K_.width, H = K_.height;
  const Exposure e = auto_exposure(lighting, s_);
  const int samples = effects ? blur_samples(pose_at, t_colour, e.time_s) : 1;
  cv::Mat radiance(H, W, CV_32FC3, cv::Scalar::all(0));
  float lut[256];  // texture value -> linear reflectance
  for (int i = 0; i < 256; ++i) lut[i] = float(to_linear(i, s_));
  auto linear = [&](float value) {
    const float x = std::clamp(value, 0.f, 255.f);
    const int i = std::min(int(x), 254);
    return lut[i] + (x - float(i)) * (lut[i + 1] - lut[i]);
  };
  gaussian_table();

#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < H; ++v) {
    std::vector<Ray> rays(W);
    std::vector<RayHit> hits(W);
    cv::Vec3f* acc = radiance.ptr<cv::Vec3f>(v);
    const double row_time = effects && s_.rolling_shutter ? s_.readout_s * (double(v) / H - 0.5) : 0.0;
    for (int s = 0; s < samples; ++s) {
      const double t = t_colour + row_time + (samples > 1 ? ((s + 0.5) / samples - 0.5) * e.time_s : 0.0);
      const Pose T = pose_at(t);
      const Eigen::Matrix3f R = T.linear().cast<float>();
      const Eigen::Vector3f o = T.translation().cast<float>();
      for (int u = 0; u < W; ++u) {
        const Eigen::Vector2f& xy = rays_[size_t(v) * W + u];
        rays[u] = Ray{o, R * Eigen::Vector3f(xy.x(), xy.y(), 1.f), 0.01f, 1e30f};
      }
      caster_.intersect(rays.data(), hits.data(), size_t(W));
      for (int u = 0; u < W; ++u) {
        const RayHit& h = hits[u];
        if (h.triangle < 0) continue;  // nothing there: black
        const Eigen::Vector3f p = o + h.t * rays[u].direction;
        const Eigen::Vector3f n = triangle_normal(scene_.mesh, h.triangle);
        const cv::Vec3f c = surface_colour(scene_.mesh, h.triangle, p, n, h.b1, h.b2);
        const float shade =
            scene_.mesh.materials[scene_.mesh.material[h.triangle]].shade * (0.55f + 0.45f * std::abs(n.dot(kLight)));
        for (int k = 0; k < 3; ++k) acc[u][k] += shade * linear(c[k]) / float(samples);
      }
    }
  }

  // The lens and the pixel's area act on the light before it is sensed (KinectSetting::optical_blur_px).
  if (effects && s_.optical_blur_px > 0) cv::GaussianBlur(radiance, radiance, cv::Size(), s_.optical_blur_px);
  const bool mosaic = effects && s_.bayer;
  bgr.create(H, W, CV_8UC3);
  cv::Mat raw(mosaic ? H : 0, mosaic ? W : 0, CV_8UC1);
  const Exposure ideal{s_.reference_exposure_s, 1.0};
#pragma omp parallel for schedule(static)
  for (int v = 0; v < H; ++v) {
    const cv::Vec3f* acc = radiance.ptr<cv::Vec3f>(v);
    cv::Vec3b* out = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < W; ++u) {
      const uint64_t pixel = uint64_t(v) * W + u;
      // Channel k of this pixel as the sensor reports it (with its own shot and read noise draws).
      auto sensed = [&](int k) {
        if (!effects) return cv::saturate_cast<uchar>(sensor_value(acc[u][k], 1.0, ideal, s_, 0, 0));
        double shot = 0, read = 0;
        gaussian_pair(draw_key(seed, pixel, Draw(kColour0 + k)), shot, read);
        return cv::saturate_cast<uchar>(sensor_value(acc[u][k], lighting, e, s_, shot, read));
      };
      if (mosaic)  // RGGB: red on even rows and columns, blue on odd ones (BGR channel index)
        raw.at<uchar>(v, u) = sensed((v % 2 == 0 && u % 2 == 0) ? 2 : (v % 2 == 1 && u % 2 == 1) ? 0 : 1);
      else
        for (int k = 0; k < 3; ++k) out[u][k] = sensed(k);
    }
  }
  // OpenCV names the RGGB layout above BayerBG (its code reads the second row's pattern).
  if (mosaic) cv::demosaicing(raw, bgr, cv::COLOR_BayerBG2BGR);
}

}  // namespace rgbd::synth
