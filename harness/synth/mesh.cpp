#include "harness/synth/mesh.hpp"

#include <cmath>

namespace rgbd::synth {
namespace {

int push_vertex(TriangleMesh& m, const Eigen::Vector3f& v) {
  m.vertices.push_back(v);
  return int(m.vertices.size()) - 1;
}

void push_triangle(TriangleMesh& m, int a, int b, int c, int mat) {
  m.triangles.emplace_back(a, b, c);
  m.material.push_back(mat);
}

/// Bilinear texture lookup with wrap-around (planar mapping repeats a texture over a large surface).
cv::Vec3f sample_wrapped(const cv::Mat& tex, double x, double y) {
  x -= 0.5, y -= 0.5;
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  // i mod n in [0, n); most lookups fall inside one repeat, where no division is needed.
  auto wrap = [](long i, int n) { return i >= 0 && i < n ? int(i) : int(((i % n) + n) % n); };
  auto next = [](int i, int n) { return i + 1 == n ? 0 : i + 1; };  // (i + 1) mod n for i in [0, n)
  const int x0 = wrap(long(fx0), tex.cols), x1 = next(x0, tex.cols);
  const int y0 = wrap(long(fy0), tex.rows), y1 = next(y0, tex.rows);
  const float ax = float(x - fx0), ay = float(y - fy0);
  const cv::Vec3b* r0 = tex.ptr<cv::Vec3b>(y0);
  const cv::Vec3b* r1 = tex.ptr<cv::Vec3b>(y1);
  cv::Vec3f out;
  for (int c = 0; c < 3; ++c)
    out[c] = (1 - ay) * ((1 - ax) * r0[x0][c] + ax * r0[x1][c]) + ay * ((1 - ax) * r1[x0][c] + ax * r1[x1][c]);
  return out;
}

}  // namespace

void add_quad(TriangleMesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
              const Eigen::Vector3f& d, int mat) {
  const int ia = push_vertex(m, a), ib = push_vertex(m, b), ic = push_vertex(m, c), id = push_vertex(m, d);
  push_triangle(m, ia, ib, ic, mat);
  push_triangle(m, ia, ic, id, mat);
}

void add_box(TriangleMesh& m, const Eigen::Isometry3f& T, const Eigen::Vector3f& h, int mat) {
  auto p = [&](float sx, float sy, float sz) {
    return Eigen::Vector3f(T * Eigen::Vector3f(sx * h.x(), sy * h.y(), sz * h.z()));
  };
  add_quad(m, p(-1, -1, -1), p(-1, 1, -1), p(1, 1, -1), p(1, -1, -1), mat);  // -z
  add_quad(m, p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1), mat);      // +z
  add_quad(m, p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1), mat);  // -y
  add_quad(m, p(-1, 1, -1), p(-1, 1, 1), p(1, 1, 1), p(1, 1, -1), mat);      // +y
  add_quad(m, p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1), p(-1, 1, -1), mat);  // -x
  add_quad(m, p(1, -1, -1), p(1, 1, -1), p(1, 1, 1), p(1, -1, 1), mat);      // +x
}

void add_cylinder(TriangleMesh& m, const Eigen::Isometry3f& T, float r, float height, int segments, int mat) {
  const int bottom = push_vertex(m, T * Eigen::Vector3f(0, 0, 0)),
            top = push_vertex(m, T * Eigen::Vector3f(0, 0, height));
  const int first = int(m.vertices.size());
  for (int k = 0; k < segments; ++k) {
    const float a = float(2 * M_PI * k / segments);
    push_vertex(m, T * Eigen::Vector3f(r * std::cos(a), r * std::sin(a), 0));
    push_vertex(m, T * Eigen::Vector3f(r * std::cos(a), r * std::sin(a), height));
  }
  for (int k = 0; k < segments; ++k) {
    const int b0 = first + 2 * k, t0 = b0 + 1, b1 = first + 2 * ((k + 1) % segments), t1 = b1 + 1;
    push_triangle(m, b0, b1, t1, mat);
    push_triangle(m, b0, t1, t0, mat);
    push_triangle(m, bottom, b1, b0, mat);
    push_triangle(m, top, t0, t1, mat);
  }
}

void add_sphere(TriangleMesh& m, const Eigen::Vector3f& c, float r, int rings, int segments, int mat) {
  const int first = int(m.vertices.size());
  for (int i = 0; i <= rings; ++i) {
    const float theta = float(M_PI * i / rings);
    for (int k = 0; k < segments; ++k) {
      const float phi = float(2 * M_PI * k / segments);
      push_vertex(m, c + r * Eigen::Vector3f(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                             std::cos(theta)));
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      const int a = first + i * segments + k, b = first + i * segments + (k + 1) % segments;
      const int c2 = b + segments, d = a + segments;
      if (i > 0) push_triangle(m, a, d, b, mat);  // skip the degenerate ones at the poles
      if (i < rings - 1) push_triangle(m, b, d, c2, mat);
    }
}

Eigen::Vector3f triangle_normal(const TriangleMesh& m, int tri) {
  const Eigen::Vector3i& t = m.triangles[tri];
  const Eigen::Vector3f n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
  const float len = n.norm();
  return len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f(0, 0, 1);
}

cv::Vec3f surface_colour(const TriangleMesh& m, int tri, const Eigen::Vector3f& p, const Eigen::Vector3f& n, float b1,
                         float b2) {
  const Material& mat = m.materials[m.material[tri]];
  const Eigen::Vector3i& t = m.triangles[tri];
  const float b0 = 1.f - b1 - b2;
  if (!mat.texture.empty()) {
    if (mat.uv_mapped && !m.uvs.empty()) {
      const Eigen::Vector2f uv = b0 * m.uvs[t[0]] + b1 * m.uvs[t[1]] + b2 * m.uvs[t[2]];
      return sample_wrapped(mat.texture, uv.x() * mat.texture.cols, (1.f - uv.y()) * mat.texture.rows);
    }
    // Planar mapping on the dominant axis of the normal, as the box room's faces are mapped (u, v =
    // the other two axes in increasing order, so an axis-aligned face reads exactly as before).
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    if (mat.sides_upright && axis != 2) {
      // The face's right as seen from outside: up x normal, horizontal. v runs up, as the rows run along
      // +v on the top face (printed textures are stored with their first row at -v).
      const Eigen::Vector2d right = Eigen::Vector2d(-n.y(), n.x()).normalized();
      const double du = right.x() * (p.x() - mat.u0) + right.y() * (p.y() - mat.v0);
      return sample_wrapped(mat.texture, du / mat.texel_m, p.z() / mat.texel_m);
    }
    const int ua = axis == 0 ? 1 : 0, va = axis == 2 ? 1 : 2;
    const double du = p[ua] - mat.u0, dv = p[va] - mat.v0;
    if (mat.turn == 0) return sample_wrapped(mat.texture, du / mat.texel_m, dv / mat.texel_m);
    const double c = std::cos(mat.turn), s = std::sin(mat.turn);  // into the turned texture axes
    return sample_wrapped(mat.texture, (c * du + s * dv) / mat.texel_m, (-s * du + c * dv) / mat.texel_m);
  }
  if (!m.vertex_colours.empty())
    return b0 * m.vertex_colours[t[0]] + b1 * m.vertex_colours[t[1]] + b2 * m.vertex_colours[t[2]];
  return mat.colour;
}

}  // namespace rgbd::synth
