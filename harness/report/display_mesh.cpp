#include "harness/report/display_mesh.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

namespace rgbd {
namespace {

/// Keeps the vertices the indices use, in the order the (cache-optimised) triangles first use them:
/// the order meshoptimizer's codecs compress best.
DisplayMesh compact(const DisplayMesh& in, std::vector<uint32_t> indices) {
  const size_t n = in.positions.size();
  if (!indices.empty()) meshopt_optimizeVertexCache(indices.data(), indices.data(), indices.size(), n);
  std::vector<uint32_t> remap(n, ~0u);
  size_t kept = 0;
  if (indices.empty()) {
    for (size_t i = 0; i < n; ++i) remap[i] = uint32_t(i);
    kept = n;
  } else {
    kept = meshopt_optimizeVertexFetchRemap(remap.data(), indices.data(), indices.size(), n);
  }
  DisplayMesh out;
  out.positions.resize(kept);
  if (!in.colours.empty()) out.colours.resize(kept);
  if (!in.error_m.empty()) out.error_m.resize(kept);
  for (size_t i = 0; i < n; ++i) {
    if (remap[i] == ~0u) continue;
    out.positions[remap[i]] = in.positions[i];
    if (!in.colours.empty()) out.colours[remap[i]] = in.colours[i];
    if (!in.error_m.empty()) out.error_m[remap[i]] = in.error_m[i];
  }
  out.indices.resize(indices.size());
  for (size_t i = 0; i < indices.size(); ++i) out.indices[i] = remap[indices[i]];
  return out;
}

DisplayMesh every_kth_point(const DisplayMesh& in, size_t budget) {
  DisplayMesh out;
  const size_t n = in.positions.size();
  for (size_t k = 0; k < budget; ++k) {
    const size_t i = size_t(double(k) * double(n) / double(budget));
    out.positions.push_back(in.positions[i]);
    if (!in.colours.empty()) out.colours.push_back(in.colours[i]);
    if (!in.error_m.empty()) out.error_m.push_back(in.error_m[i]);
  }
  return out;
}

const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64(const std::vector<unsigned char>& b) {
  std::string out;
  out.reserve((b.size() + 2) / 3 * 4);
  for (size_t i = 0; i < b.size(); i += 3) {
    const uint32_t v = uint32_t(b[i]) << 16 | (i + 1 < b.size() ? uint32_t(b[i + 1]) << 8 : 0) |
                       (i + 2 < b.size() ? uint32_t(b[i + 2]) : 0);
    out += kBase64[v >> 18 & 63];
    out += kBase64[v >> 12 & 63];
    out += i + 1 < b.size() ? kBase64[v >> 6 & 63] : '=';
    out += i + 2 < b.size() ? kBase64[v & 63] : '=';
  }
  return out;
}

/// Appends one vertex stream (`size` bytes per vertex) compressed by meshoptimizer's vertex codec; returns
/// its length in bytes.
size_t append_vertex_stream(std::vector<unsigned char>& out, const std::vector<unsigned char>& raw, size_t count,
                            size_t size) {
  std::vector<unsigned char> buf(meshopt_encodeVertexBufferBound(count, size));
  const size_t n = meshopt_encodeVertexBuffer(buf.data(), buf.size(), raw.data(), count, size);
  out.insert(out.end(), buf.begin(), buf.begin() + long(n));
  return n;
}

}  // namespace

DisplayMesh decimate_for_display(const DisplayMesh& mesh, size_t face_budget, size_t point_budget) {
  if (mesh.indices.empty()) return mesh.positions.size() > point_budget ? every_kth_point(mesh, point_budget) : mesh;
  if (mesh.faces() <= face_budget) return compact(mesh, mesh.indices);
  const size_t target = face_budget * 3;
  std::vector<uint32_t> out(mesh.indices.size());
  const float* xyz = mesh.positions.front().data();
  // Error bound 1% of the mesh's extent: a collapse larger than that would show; the budget decides first.
  size_t n = meshopt_simplify(out.data(), mesh.indices.data(), mesh.indices.size(), xyz, mesh.positions.size(),
                              sizeof(Eigen::Vector3f), target, 0.01f, 0, nullptr);
  if (n > target)
    n = meshopt_simplifySloppy(out.data(), mesh.indices.data(), mesh.indices.size(), xyz, mesh.positions.size(),
                               sizeof(Eigen::Vector3f), target, 1.0f, nullptr);
  out.resize(n);
  return compact(mesh, out);
}

std::string display_mesh_script(const DisplayMesh& m, const std::string& key) {
  const size_t n = m.positions.size();
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(0), hi = Eigen::Vector3f::Constant(0);
  if (n) lo = hi = m.positions.front();
  for (const auto& p : m.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector3f step = ((hi - lo) / 65535.0f).cwiseMax(1e-9f);
  std::vector<unsigned char> raw(n * 8, 0), data;
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const auto q = uint16_t(std::lround(std::clamp((m.positions[i][k] - lo[k]) / step[k], 0.0f, 65535.0f)));
      std::memcpy(&raw[i * 8 + k * 2], &q, 2);
    }
  nlohmann::json head{{"vertices", n}, {"indices", m.indices.size()}};
  head["position"] = {{"offset", {lo.x(), lo.y(), lo.z()}},
                      {"step", {step.x(), step.y(), step.z()}},
                      {"bytes", append_vertex_stream(data, raw, n, 8)}};
  if (!m.colours.empty()) {
    raw.assign(n * 4, 255);
    for (size_t i = 0; i < n; ++i) std::copy(m.colours[i].begin(), m.colours[i].end(), &raw[i * 4]);
    head["colour"] = {{"bytes", append_vertex_stream(data, raw, n, 4)}};
  }
  if (!m.error_m.empty()) {  // 16 bits over the finite range; 65535 marks a vertex without an error
    float elo = INFINITY, ehi = -INFINITY;
    for (float e : m.error_m)
      if (std::isfinite(e)) elo = std::min(elo, e), ehi = std::max(ehi, e);
    if (!std::isfinite(elo)) elo = ehi = 0;
    const float estep = std::max((ehi - elo) / 65534.0f, 1e-12f);
    raw.assign(n * 4, 0);
    for (size_t i = 0; i < n; ++i) {
      const float e = m.error_m[i];
      const auto q =
          std::isfinite(e) ? uint16_t(std::lround(std::clamp((e - elo) / estep, 0.0f, 65534.0f))) : uint16_t(65535);
      std::memcpy(&raw[i * 4], &q, 2);
    }
    head["error"] = {{"lo", elo}, {"step", estep}, {"bytes", append_vertex_stream(data, raw, n, 4)}};
  }
  if (!m.indices.empty()) {
    std::vector<unsigned char> buf(meshopt_encodeIndexBufferBound(m.indices.size(), n));
    const size_t bytes = meshopt_encodeIndexBuffer(buf.data(), buf.size(), m.indices.data(), m.indices.size());
    data.insert(data.end(), buf.begin(), buf.begin() + long(bytes));
    head["index"] = {{"bytes", bytes}};
  }
  return "(window.rgbdReviewData = window.rgbdReviewData || {})[" + nlohmann::json(key).dump() +
         "] = {\"head\": " + head.dump() + ",\n\"data\": \"" + base64(data) + "\"};\n";
}

}  // namespace rgbd
