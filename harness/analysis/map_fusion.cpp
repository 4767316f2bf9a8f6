#include "harness/analysis/map_fusion.hpp"

#include "algorithms/blocks/mapping/fuse_map.hpp"
#include "algorithms/blocks/mapping/greedy_triangulation.hpp"
#include "harness/io/ply_writer.hpp"

namespace rgbd {

void write_fused_map(const MapSettings& m, const Sequence& seq, CellResult& cell, const std::string& path) {
  std::vector<size_t> frame_of_pose;  // trajectory entries are the frames that prepared, in order
  for (const auto& f : cell.frames)
    if (f.ok) frame_of_pose.push_back(f.index);
  std::vector<Pose> poses;
  for (const auto& p : cell.trajectory) poses.push_back(p.pose);
  blocks::MapFusion fusion{{m.min_translation, m.voxel, m.pixel_stride, m.max_depth}};
  const auto r = fusion.fuse(poses, [&](size_t i) { return load_frame(seq, frame_of_pose.at(i)); }, seq.intrinsics);
  write_ply(path, r.points);
  cell.map_points = r.points.size();
  cell.map_frames = r.frames_fused;
  if (m.mesh == "greedy_projection") {
    blocks::GreedyTriangulation mesher;
    mesher.setting.search_radius = m.mesh_radius;
    const auto faces = mesher.triangulate(r.points);
    write_ply_mesh(path.substr(0, path.size() - 4) + "_mesh.ply", r.points, faces);
    cell.map_triangles = faces.size();
  }
}

}  // namespace rgbd
