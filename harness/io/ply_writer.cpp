#include "harness/io/ply_writer.hpp"

#include <cstring>

#include "harness/io/atomic_file.hpp"

namespace rgbd {

namespace {

/// Header + vertex block; faces (if any) are appended by the caller. x86-64 is little-endian, as the
/// header says.
std::string ply_with_vertices(const std::vector<ColoredPoint>& points, const char* comment, size_t faces) {
  std::string out = std::string("ply\nformat binary_little_endian 1.0\ncomment ") + comment + "\nelement vertex " +
                    std::to_string(points.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n"
                    "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (faces) out += "element face " + std::to_string(faces) + "\nproperty list uchar uint vertex_indices\n";
  out += "end_header\n";
  const size_t header = out.size(), stride = 3 * sizeof(float) + 3;
  out.resize(header + stride * points.size());
  char* p = &out[header];
  for (const auto& q : points) {
    std::memcpy(p, q.xyz.data(), 3 * sizeof(float));
    p[12] = char(q.r); p[13] = char(q.g); p[14] = char(q.b);
    p += stride;
  }
  return out;
}

}  // namespace

void write_ply(const std::string& path, const std::vector<ColoredPoint>& points) {
  write_file_atomic(path, ply_with_vertices(points, "rgbd-bench fused map", 0));
}

void write_ply_mesh(const std::string& path, const std::vector<ColoredPoint>& vertices, const std::vector<Triangle>& faces) {
  std::string out = ply_with_vertices(vertices, "rgbd-bench mesh", faces.size());
  const size_t start = out.size(), stride = 1 + 3 * sizeof(uint32_t);
  out.resize(start + stride * faces.size());
  char* p = &out[start];
  for (const auto& f : faces) {
    p[0] = 3;
    std::memcpy(p + 1, f.v.data(), 3 * sizeof(uint32_t));
    p += stride;
  }
  write_file_atomic(path, out);
}

}  // namespace rgbd
