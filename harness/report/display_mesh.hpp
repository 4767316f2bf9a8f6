#pragma once
// The display copies of the review page's meshes (harness/report/html_report.hpp): decimated with
// meshoptimizer's edge-collapse simplifier to a face budget, quantised (positions to 16 bits over the
// mesh's box, colours to 8, the per-vertex error to 16 bits over its range) and compressed with
// meshoptimizer's vertex and index codecs, whose decoder ships in the page's script (npm `meshoptimizer`).
// Each copy is a classic script beside the page, because a page opened from file:// may not fetch() a file
// but may load a <script src>.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rgbd {

struct DisplayMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<std::array<uint8_t, 3>> colours;  ///< one per vertex, or empty
  std::vector<float> error_m;                   ///< one per vertex (NaN: none there), or empty
  std::vector<uint32_t> indices;                ///< three per triangle; empty: a point cloud
  size_t faces() const { return indices.size() / 3; }
};

/// At most `face_budget` triangles (a cloud: at most `point_budget` points, every k-th), with no unused
/// vertex. Quadric simplification keeps the shape where it can; a mesh it cannot bring under the budget
/// (many small components and borders, which it will not collapse) falls back to meshoptimizer's sloppy
/// simplifier, which always can.
DisplayMesh decimate_for_display(const DisplayMesh& mesh, size_t face_budget, size_t point_budget);

/// The compressed copy as a classic script that stores it under window.rgbdReviewData[key]: a JSON header
/// (counts, the quantisation's offsets and steps, each stream's byte length) and the streams in base64.
std::string display_mesh_script(const DisplayMesh& mesh, const std::string& key);

}  // namespace rgbd
