#include "harness/io/ply_writer.hpp"

#include <cstring>
#include <stdexcept>

#include "harness/io/atomic_file.hpp"

namespace rgbd {

namespace {

/// Header + vertex block (position, colour, then each property's float); faces (if any) are appended by
/// the caller. x86-64 is little-endian, as the header says.
std::string ply_with_vertices(const std::vector<ColoredPoint>& points, const char* comment, size_t faces,
                              const std::vector<VertexProperty>& properties = {}) {
  std::string out = std::string("ply\nformat binary_little_endian 1.0\ncomment ") + comment + "\nelement vertex " +
                    std::to_string(points.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n"
                    "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  for (const auto& property : properties) {
    if (property.values.size() != points.size())
      throw std::invalid_argument("ply: vertex property '" + property.name + "' has " +
                                  std::to_string(property.values.size()) + " values for " +
                                  std::to_string(points.size()) + " vertices");
    out += "property float " + property.name + "\n";
  }
  if (faces) out += "element face " + std::to_string(faces) + "\nproperty list uchar uint vertex_indices\n";
  out += "end_header\n";
  const size_t header = out.size(), stride = 3 * sizeof(float) + 3 + sizeof(float) * properties.size();
  out.resize(header + stride * points.size());
  char* p = &out[header];
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& q = points[i];
    std::memcpy(p, q.xyz.data(), 3 * sizeof(float));
    p[12] = char(q.r);
    p[13] = char(q.g);
    p[14] = char(q.b);
    for (size_t k = 0; k < properties.size(); ++k) std::memcpy(p + 15 + 4 * k, &properties[k].values[i], sizeof(float));
    p += stride;
  }
  return out;
}

}  // namespace

void write_ply(const std::string& path, const std::vector<ColoredPoint>& points) {
  write_file_atomic(path, ply_with_vertices(points, "rgbd-bench fused map", 0));
}

void write_ply_mesh(const std::string& path, const std::vector<ColoredPoint>& vertices,
                    const std::vector<Triangle>& faces, const std::vector<VertexProperty>& properties) {
  std::string out = ply_with_vertices(vertices, "rgbd-bench mesh", faces.size(), properties);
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
