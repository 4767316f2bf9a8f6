#include "harness/synth/scene.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include <opencv2/core.hpp>

#include "harness/synth/texture.hpp"

namespace rgbd::synth {
namespace {

Face make_face(int axis, double coord, double u0, double v0, double u1, double v1, double texel_m, uint64_t seed,
               float shade) {
  Face f;
  f.axis = axis;
  f.coord = coord;
  f.u0 = u0;
  f.v0 = v0;
  f.u1 = u1;
  f.v1 = v1;
  f.texel_m = texel_m;
  f.shade = shade;
  const int w = std::max(2, int(std::ceil((u1 - u0) / texel_m))), h = std::max(2, int(std::ceil((v1 - v0) / texel_m)));
  f.texture = make_surface_texture(w, h, texel_m, seed);
  return f;
}

void add_box(Scene& s, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double texel_m, uint64_t& seed) {
  Box box{lo, hi, int(s.faces.size())};
  const float shades[6] = {0.75f, 0.8f, 0.85f, 0.9f, 0.6f, 1.0f};
  for (int k = 0; k < 6; ++k) {
    const int axis = k / 2;
    const double coord = k % 2 ? hi[axis] : lo[axis];
    s.faces.push_back(make_face(axis, coord, lo[u_axis(axis)], lo[v_axis(axis)], hi[u_axis(axis)], hi[v_axis(axis)],
                                texel_m, ++seed, shades[k]));
  }
  s.boxes.push_back(box);
}

}  // namespace

bool parse_scene_name(const std::string& name, SceneConfig& config) {
  double w = 0, l = 0, h = 0;
  char tail = 0;
  if (std::sscanf(name.c_str(), "room-%lfx%lfx%lf%c", &w, &l, &h, &tail) == 3) {
    config.width = w;
    config.length = l;
    config.height = h;
    return w > 1 && l > 1 && h > 1;
  }
  if (std::sscanf(name.c_str(), "room-%lfx%lf%c", &w, &l, &tail) == 2) {
    config.width = w;
    config.length = l;
    return w > 1 && l > 1;
  }
  return false;
}

namespace {

void add_posters(Scene& s, const SceneConfig& c) {
  // Posters at landmark_height (1.6 m unless set), spread over the four walls, 1 mm in front of the wall.
  for (int i = 0; i < c.landmarks; ++i) {
    Landmark L;
    L.id = i + 1;
    L.image = make_poster(L.id, 256, c.seed);
    const int wall = i % 4;
    const double frac = (i / 4 + 1.0) / (c.landmarks / 4 + (wall < c.landmarks % 4 ? 2.0 : 1.0));
    const double z = c.landmark_height, half = L.size / 2, eps = 0.001;
    Face f;
    if (wall < 2) {  // x walls: poster spans y
      const double y = frac * c.length, x = wall == 0 ? eps : c.width - eps;
      L.center = {x, y, z};
      L.normal = {wall == 0 ? 1.0 : -1.0, 0, 0};
      f.axis = 0;
      f.coord = x;
      f.u0 = y - half;
      f.u1 = y + half;
    } else {
      const double x = frac * c.width, y = wall == 2 ? eps : c.length - eps;
      L.center = {x, y, z};
      L.normal = {0, wall == 2 ? 1.0 : -1.0, 0};
      f.axis = 1;
      f.coord = y;
      f.u0 = x - half;
      f.u1 = x + half;
    }
    f.v0 = z - half;
    f.v1 = z + half;
    // Texture rows grow with v (upwards), so the poster is stored flipped vertically to read upright; on
    // the walls where u runs to the viewer's left (x = width, y = 0) it is also flipped horizontally, so
    // every poster reads as printed from inside the room (SURF/SIFT are not mirror invariant).
    cv::flip(L.image, f.texture, wall == 1 || wall == 2 ? -1 : 0);
    f.texel_m = L.size / L.image.cols;
    L.face = int(s.faces.size());
    s.faces.push_back(f);
    s.landmarks.push_back(L);
  }
}

}  // namespace

Scene build_scene(const SceneConfig& c) {
  Scene s;
  s.config = c;
  s.room_max = Eigen::Vector3d(c.width, c.length, c.height);
  const double t = c.texel_m;
  uint64_t seed = c.seed * 1000003ULL;
  // Room faces; shades differ a little so walls, floor and ceiling are distinguishable.
  s.faces.push_back(make_face(0, 0.0, 0, 0, c.length, c.height, t, ++seed, 0.95f));
  s.faces.push_back(make_face(0, c.width, 0, 0, c.length, c.height, t, ++seed, 0.9f));
  s.faces.push_back(make_face(1, 0.0, 0, 0, c.width, c.height, t, ++seed, 0.85f));
  s.faces.push_back(make_face(1, c.length, 0, 0, c.width, c.height, t, ++seed, 1.0f));
  s.faces.push_back(make_face(2, 0.0, 0, 0, c.width, c.length, t, ++seed, 0.8f));
  s.faces.push_back(make_face(2, c.height, 0, 0, c.width, c.length, t, ++seed, 0.7f));

  add_posters(s, c);

  cv::RNG rng(c.seed * 7 + 3);
  // Furniture: boxes against the walls, clear of the centre where the camera moves, and clear of posters.
  for (int b = 0; b < c.boxes; ++b) {
    const double sx = rng.uniform(0.4, 1.2), sy = rng.uniform(0.4, 1.0), sz = rng.uniform(0.4, 1.1);
    const int wall = b % 4;
    Eigen::Vector3d lo, hi;
    if (wall < 2) {
      const double y = rng.uniform(0.3, c.length - 0.3 - sx);
      const double x = wall == 0 ? 0.02 : c.width - 0.02 - sy;
      lo = {x, y, 0};
      hi = {x + sy, y + sx, sz};
    } else {
      const double x = rng.uniform(0.3, c.width - 0.3 - sx);
      const double y = wall == 2 ? 0.02 : c.length - 0.02 - sy;
      lo = {x, y, 0};
      hi = {x + sx, y + sy, sz};
    }
    add_box(s, lo, hi, t, seed);
  }
  // Free-standing furniture towards the four corners (0.6 of the way from the centre), clear of every
  // camera path (camera_paths.cpp keeps hand-held and robot motion nearer the centre).
  for (int b = 0; b < c.free_boxes; ++b) {
    const double sx = rng.uniform(0.3, 0.6), sy = rng.uniform(0.3, 0.6), sz = rng.uniform(0.6, 1.8);
    const double dx = (b % 2 ? 1 : -1) * 0.3 * c.width, dy = ((b / 2) % 2 ? 1 : -1) * 0.3 * c.length;
    const Eigen::Vector3d centre(c.width / 2 + dx + rng.uniform(-0.1, 0.1), c.length / 2 + dy + rng.uniform(-0.1, 0.1),
                                 0);
    add_box(s, centre - Eigen::Vector3d(sx / 2, sy / 2, 0), centre + Eigen::Vector3d(sx / 2, sy / 2, sz), t, seed);
  }
  return s;
}

Eigen::Vector3d desk_centre(const SceneConfig& room) { return {room.width / 2, room.length / 2 + 1.05, 0.74}; }

double distance_to_surface(const Scene& scene, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : scene.faces) {
    const double d = p[f.axis] - f.coord, u = p[u_axis(f.axis)], v = p[v_axis(f.axis)];
    const double du = u < f.u0 ? f.u0 - u : (u > f.u1 ? u - f.u1 : 0.0);
    const double dv = v < f.v0 ? f.v0 - v : (v > f.v1 ? v - f.v1 : 0.0);
    best = std::min(best, d * d + du * du + dv * dv);
  }
  return std::sqrt(best);
}

}  // namespace rgbd::synth
