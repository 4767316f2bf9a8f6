#pragma once
// Internal to apps/analysis's mesh review (mesh_results.cpp): one map meshed by every mesher and judged
// against its references, as mesh_stats.csv rows, mesher comparisons and what the pictures need.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/blocks/meshing/surface_mesh.hpp"
#include "apps/analysis/mesh_results.hpp"
#include "apps/analysis/mesh_review_settings.hpp"
#include "apps/analysis/mesh_scoring.hpp"
#include "harness/io/dataset.hpp"
#include "harness/synth/scene.hpp"

namespace rgbd {

using MeshRow = std::map<std::string, std::string>;

/// One map to mesh: its points and cameras (placed in the truth's frame, or wherever a single cloud is),
/// and for the TSDF the frames and poses it was fused from.
struct MeshInput {
  std::string method, dataset, poses = "estimated", map_path, stem;
  std::vector<ColoredPoint> points;
  std::vector<Pose> cameras;  ///< orient the normals; empty: towards `viewpoint`
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  const Sequence* seq = nullptr;  ///< frames for the TSDF (none: no TSDF)
  std::vector<size_t> frames;
  std::vector<Pose> frame_poses;
  const synth::Scene* box_room = nullptr;  ///< the exact surface of a room-* scene (gt_* columns)
};

/// What mesh_group needs besides the input.
struct MeshContext {
  const MeshOptions* options = nullptr;
  std::optional<blocks::TsdfIntegration::Setting> tsdf;
  ReviewSettings review;
  std::string out_dir;
  int threads = 1;
};

struct MeshedGroup {
  std::vector<MeshRow> rows, comparisons;
  /// algorithm -> {"ply", "error", "status", "note"} for index.json
  std::map<std::string, std::map<std::string, std::string>> files;
  std::optional<blocks::SurfaceMesh> sheet_mesh;  ///< the review's sheet mesher's mesh
  std::vector<float> sheet_error_m;
  std::string sheet_why;  ///< why there is no sheet mesh
  double sheet_fscore_2cm = NAN;
};

/// Meshes `input` with each of `algorithms` ("tsdf" among them: Open3D's TSDF from the frames), judges each
/// mesh against `references` (the first gives the heatmap's error_m), bootstraps the group and compares each
/// deterministic CGAL mesher with the TSDF. A mesher that fails gives a failed row with the reason.
MeshedGroup mesh_group(const MeshInput& input, const std::vector<std::string>& algorithms,
                       const std::vector<JudgeReference>& references, const MeshContext& context);

}  // namespace rgbd
