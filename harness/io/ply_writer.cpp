#include "harness/io/ply_writer.hpp"

#include <cstring>

#include "harness/io/atomic_file.hpp"

namespace rgbd {

void write_ply(const std::string& path, const std::vector<ColoredPoint>& points) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment rgbd-bench fused map\nelement vertex " +
                    std::to_string(points.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n"
                    "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  const size_t header = out.size(), stride = 3 * sizeof(float) + 3;
  out.resize(header + stride * points.size());
  char* p = &out[header];
  for (const auto& q : points) {  // x86-64 is little-endian, as the header says
    std::memcpy(p, q.xyz.data(), 3 * sizeof(float));
    p[12] = char(q.r); p[13] = char(q.g); p[14] = char(q.b);
    p += stride;
  }
  write_file_atomic(path, out);
}

}  // namespace rgbd
