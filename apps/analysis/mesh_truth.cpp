#include "apps/analysis/mesh_truth.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/blocks/mapping/fuse_map.hpp"
#include "algorithms/blocks/meshing/cloud_io.hpp"
#include "apps/analysis/visible_surface.hpp"
#include "harness/core/error.hpp"
#include "harness/core/timing.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/synth/generator.hpp"
#include "harness/synth/mesh_scene.hpp"

namespace rgbd {
namespace {

/// The map step's fusion (map_fusion.cpp) with another frame rule: min_translation < 0 inserts every frame.
blocks::MapFusion fusion_with(const MapSettings& m, double min_translation) {
  return blocks::MapFusion{{min_translation, m.voxel, m.pixel_stride, m.max_depth}};
}

/// The scene the generator rendered the sequence from, as triangles.
synth::TriangleMesh true_scene(const synth::SequenceConfig& c) {
  const synth::SceneConfig sc = synth::scene_config(c);
  if (synth::resolved_sensor(c) == "kinect") return synth::build_mesh_scene(c.scene, sc).mesh;
  return synth::box_room_mesh(synth::build_scene(sc)).mesh;  // the analytic renderer's box room
}

/// The sequence frame of each estimated pose (the estimate carries the frames' colour stamps); -1 for none.
std::vector<long> frames_of(const Trajectory& estimate, const Sequence& seq) {
  std::vector<std::pair<double, size_t>> stamps;
  for (size_t i = 0; i < seq.frames.size(); ++i) stamps.emplace_back(seq.frames[i].stamp, i);
  std::sort(stamps.begin(), stamps.end());
  std::vector<long> out;
  for (const auto& p : estimate) {
    auto it = std::lower_bound(stamps.begin(), stamps.end(), std::make_pair(p.stamp - 5e-4, size_t(0)));
    out.push_back(it != stamps.end() && std::abs(it->first - p.stamp) < 5e-4 ? long(it->second) : -1);
  }
  return out;
}

std::vector<ColoredPoint> placed(std::vector<ColoredPoint> points, const Eigen::Isometry3d& T) {
  const Eigen::Isometry3f Tf = T.cast<float>();
  for (auto& p : points) p.xyz = Tf * p.xyz;
  return points;
}

}  // namespace

DatasetTruth dataset_truth(const DatasetSpec& spec, const MapSettings& map, double surface_per_m2, uint64_t seed,
                           int threads) {
  DatasetTruth t;
  t.spec = spec;
  if (spec.synthetic) synth::generate_sequence(*spec.synthetic, spec.path);  // reused when it is there
  t.seq = open_dataset(spec.path, spec.options);
  for (size_t i = 0; i < t.seq.frames.size(); ++i)
    if (t.seq.frames[i].gt_pose) {
      t.frames.push_back(i);
      t.cameras.push_back(*t.seq.frames[i].gt_pose);
    }
  if (t.frames.empty()) throw InputError(spec.name + ": no frame has a true pose, so there is no reference");
  Stopwatch watch;
  t.reference = fusion_with(map, -1)
                    .fuse(
                        t.cameras, [&](size_t i) { return load_frame(t.seq, t.frames[i]); }, t.seq.intrinsics)
                    .points;
  t.reference_s = watch.elapsed_ms() / 1000;
  if (!spec.synthetic) {
    t.surface_note = "a recording: its true surface is unknown";
    return t;
  }
  watch.restart();
  t.visible_surface = visible_surface_samples(true_scene(*spec.synthetic), t.cameras, t.seq.intrinsics, map.max_depth,
                                              surface_per_m2, seed, threads);
  t.surface_s = watch.elapsed_ms() / 1000;
  return t;
}

MethodFrames method_frames(const MapFile& map, const DatasetTruth& truth, const MapSettings& settings) {
  MethodFrames m;
  const Trajectory estimate = read_tum_trajectory(map.trajectory);
  m.anchor = map_to_scene(truth.spec, estimate);
  const std::vector<long> frame_of = frames_of(estimate, truth.seq);
  std::vector<Pose> poses;
  std::vector<size_t> frames;
  for (size_t i = 0; i < estimate.size(); ++i) {
    if (frame_of[i] < 0) continue;
    poses.push_back(estimate[i].pose);
    frames.push_back(size_t(frame_of[i]));
    m.placed.push_back({estimate[i].stamp, m.anchor * estimate[i].pose});
    if (const auto& gt = truth.seq.frames[size_t(frame_of[i])].gt_pose)
      m.truth_at_stamps.push_back({estimate[i].stamp, *gt});
  }
  if (frames.empty()) throw InputError(map.trajectory + ": no stamp matches a frame of " + truth.spec.name);
  auto load = [&](const std::vector<size_t>& of) {
    return [&truth, &of](size_t i) { return load_frame(truth.seq, of[i]); };
  };
  // The map step's frame rule on the same poses: the frames the method's map holds.
  const auto replay = fusion_with(settings, settings.min_translation).fuse(poses, load(frames), truth.seq.intrinsics);
  m.map = placed(blocks::read_colored_cloud(map.map), m.anchor);
  if (replay.points.size() != m.map.size())
    m.note = "the replayed map has " + std::to_string(replay.points.size()) + " points, " + map.map + " " +
             std::to_string(m.map.size()) + ": the data or the map step changed since the run";
  std::vector<size_t> with_truth;
  for (size_t k : replay.fused) {
    m.frames.push_back(frames[k]);
    m.estimated.push_back(m.anchor * poses[k]);
    if (const auto& gt = truth.seq.frames[frames[k]].gt_pose) {
      with_truth.push_back(frames[k]);
      m.truth.push_back(*gt);
    }
  }
  if (with_truth.size() < m.frames.size())
    m.note += std::string(m.note.empty() ? "" : "; ") + std::to_string(m.frames.size() - with_truth.size()) +
              " fused frame(s) without a true pose are not in the reference";
  // Fused in the estimate's frame, then placed: its voxel grid is the map's, so with perfect poses the two
  // would be the same points.
  std::vector<Pose> truth_in_map;
  for (const auto& gt : m.truth) truth_in_map.push_back(m.anchor.inverse() * gt);
  m.reference =
      placed(fusion_with(settings, -1).fuse(truth_in_map, load(with_truth), truth.seq.intrinsics).points, m.anchor);
  return m;
}

}  // namespace rgbd
