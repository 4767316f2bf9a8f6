#include "harness/synth/renderer.hpp"

#include "harness/synth/noise.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace rgbd::synth {
namespace {

inline cv::Vec3f sample_bilinear(const cv::Mat& tex, double x, double y) {
  x = std::min(std::max(x - 0.5, 0.0), double(tex.cols - 1));
  y = std::min(std::max(y - 0.5, 0.0), double(tex.rows - 1));
  const int x0 = int(x), y0 = int(y), x1 = std::min(x0 + 1, tex.cols - 1), y1 = std::min(y0 + 1, tex.rows - 1);
  const float fx = float(x - x0), fy = float(y - y0);
  const cv::Vec3b* r0 = tex.ptr<cv::Vec3b>(y0);
  const cv::Vec3b* r1 = tex.ptr<cv::Vec3b>(y1);
  cv::Vec3f out;
  for (int c = 0; c < 3; ++c)
    out[c] = (1 - fy) * ((1 - fx) * r0[x0][c] + fx * r0[x1][c]) + fy * ((1 - fx) * r1[x0][c] + fx * r1[x1][c]);
  return out;
}

}  // namespace

void render_view(const Scene& scene, const Intrinsics& K, const Pose& T_world_cam, const RenderOptions& opt,
                 uint64_t noise_seed, cv::Mat& bgr, cv::Mat& depth) {
  bgr.create(K.height, K.width, CV_8UC3);
  depth.create(K.height, K.width, CV_32FC1);
  const Eigen::Matrix3d R = T_world_cam.linear();
  const Eigen::Vector3d o = T_world_cam.translation();
  const size_t first_poster = 6, end_poster = 6 + scene.landmarks.size();
  const double inf = std::numeric_limits<double>::infinity();
  gaussian_table();  // build once, outside the parallel loop

#pragma omp parallel for schedule(static)
  for (int v = 0; v < K.height; ++v) {
    cv::Vec3b* colour_row = bgr.ptr<cv::Vec3b>(v);
    float* depth_row = depth.ptr<float>(v);
    for (int u = 0; u < K.width; ++u) {
      // Ray with unit z in the camera frame: the hit distance t is the depth z itself.
      const Eigen::Vector3d d = R * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      double best = inf;
      int face = -1;
      for (int a = 0; a < 3; ++a) {  // exit through the room's inner faces
        if (std::abs(d[a]) < 1e-12) continue;
        const bool positive = d[a] > 0;
        const double tt = ((positive ? scene.room_max[a] : scene.room_min[a]) - o[a]) / d[a];
        if (tt < best) best = tt, face = 2 * a + (positive ? 1 : 0);
      }
      for (const Box& b : scene.boxes) {  // slab test, entering face only (the camera is never inside)
        double t_enter = -inf, t_exit = inf;
        int enter_face = -1;
        for (int a = 0; a < 3; ++a) {
          if (std::abs(d[a]) < 1e-12) {
            if (o[a] < b.min[a] || o[a] > b.max[a]) t_enter = inf;
            continue;
          }
          double t0 = (b.min[a] - o[a]) / d[a], t1 = (b.max[a] - o[a]) / d[a];
          int f0 = 2 * a;
          if (t0 > t1) std::swap(t0, t1), f0 = 2 * a + 1;
          if (t0 > t_enter) t_enter = t0, enter_face = f0;
          t_exit = std::min(t_exit, t1);
        }
        if (t_enter <= t_exit && t_enter > 0 && t_enter < best) best = t_enter, face = b.first_face + enter_face;
      }
      for (size_t p = first_poster; p < end_poster; ++p) {  // posters hang just in front of a wall
        const Face& f = scene.faces[p];
        if (std::abs(d[f.axis]) < 1e-12) continue;
        const double tt = (f.coord - o[f.axis]) / d[f.axis];
        if (tt <= 0 || tt >= best) continue;
        const double pu = o[u_axis(f.axis)] + tt * d[u_axis(f.axis)], pv = o[v_axis(f.axis)] + tt * d[v_axis(f.axis)];
        if (pu >= f.u0 && pu <= f.u1 && pv >= f.v0 && pv <= f.v1) best = tt, face = int(p);
      }

      const Face& f = scene.faces[face];
      const Eigen::Vector3d hit = o + best * d;
      const double tu = (hit[u_axis(f.axis)] - f.u0) / f.texel_m, tv = (hit[v_axis(f.axis)] - f.v0) / f.texel_m;
      cv::Vec3f c = sample_bilinear(f.texture, tu, tv) * float(f.shade * opt.lighting);

      double z = best;
      if (opt.noise) {
        double g0, g1;
        const uint64_t key = noise_seed * 0x100000001b3ULL + uint64_t(v) * uint64_t(K.width) + uint64_t(u);
        gaussian_pair(key, g0, g1);
        z += kinect_axial_sigma(z) * g0;
        const float n = float(opt.colour_noise * g1);  // one draw for all channels: luminance noise
        c += cv::Vec3f(n, n, n);
      }
      depth_row[u] = (z >= opt.min_depth && z <= opt.max_depth) ? float(z) : 0.f;
      for (int k = 0; k < 3; ++k) colour_row[u][k] = cv::saturate_cast<uchar>(c[k]);
    }
  }
}

}  // namespace rgbd::synth
