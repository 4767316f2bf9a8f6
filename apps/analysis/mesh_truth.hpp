#pragma once
// What the harness holds and the methods never saw, for the mesh review of a results folder: each dataset's
// frames with their true poses, and the references built from them.
//   A method's reference: the frames its map fused (paper 000's rule replayed on its estimated trajectory,
//   the same MapFusion as the `map:` step), placed with their true poses, fused with the same settings. It
//   differs from the method's map by the poses alone (fused in the estimate's frame, so even the voxel grid
//   is the map's), so a mesh's distance to it is registration error.
//   The every-frame reference: every frame with a true pose, the same way: what completion is judged on.
//   The visible true surface (synthetic scenes): visible_surface.hpp.
// Every reference, and every map and trajectory placed beside it, is in the ground truth's world frame. A
// method's estimate is placed by GT_0 EST_0^-1 (map_to_scene: anchored at the first frame's true pose, so
// every error accumulated after it shows). Evaluated at time offset 0, like every other number here: on
// TUM fr1 the colour and motion-capture clocks are offset, so the reference itself carries that error.
#include <string>
#include <vector>

#include "apps/analysis/map_fusion.hpp"
#include "harness/core/trajectory.hpp"
#include "harness/io/dataset.hpp"
#include "harness/results/experiment.hpp"
#include "harness/results/result_maps.hpp"

namespace rgbd {

struct DatasetTruth {
  DatasetSpec spec;
  Sequence seq;
  std::vector<size_t> frames;                    ///< sequence indices of the frames with a true pose
  std::vector<Pose> cameras;                     ///< their true poses
  std::vector<ColoredPoint> reference;           ///< the every-frame reference map
  std::vector<Eigen::Vector3d> visible_surface;  ///< synthetic scenes: seen true-surface samples; else empty
  std::string surface_note;                      ///< why there is no true surface, "" when there is one
  double reference_s = 0, surface_s = 0;         ///< time to fuse the reference and to find the visible surface
};

/// Opens (a synthetic one: generates, or reuses) the dataset and builds its every-frame reference and, for a
/// synthetic scene, its visible true surface. InputError when the dataset has no ground truth.
DatasetTruth dataset_truth(const DatasetSpec& spec, const MapSettings& map, double surface_per_m2, uint64_t seed,
                           int threads);

struct MethodFrames {
  std::vector<size_t> frames;   ///< sequence indices of the frames the map fused, in order
  std::vector<Pose> estimated;  ///< their estimated poses, placed in the truth's frame
  std::vector<Pose> truth;      ///< their true poses (a frame without one is left out of the reference)
  Trajectory placed;            ///< the whole estimate, placed
  Trajectory truth_at_stamps;   ///< the true pose at each of its stamps that has one
  Eigen::Isometry3d anchor = Eigen::Isometry3d::Identity();  ///< GT_0 EST_0^-1
  std::vector<ColoredPoint> map;                             ///< the method's map (maps/*.ply), placed
  std::vector<ColoredPoint> reference;  ///< the same frames with their true poses, the same fusion and voxel grid
  std::string note;                     ///< what weakens the comparison ("" when nothing does)
};

/// Replays the map of `map` (its estimated trajectory through the map step's frame rule) and builds its
/// reference. InputError when the trajectory or the map cannot be read or no stamp matches a frame.
MethodFrames method_frames(const MapFile& map, const DatasetTruth& truth, const MapSettings& settings);

}  // namespace rgbd
