#pragma once
// A sequence of RGB-D frames on disk, whatever the folder layout: the runner sees only this.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/core/frame.hpp"
#include "harness/core/intrinsics.hpp"
#include "harness/core/sequence_info.hpp"
#include "harness/core/trajectory.hpp"
#include "harness/io/frame_cache.hpp"

namespace rgbd {

struct FrameSource {
  double stamp = 0.0;  ///< colour stamp: the stamp the estimated trajectory carries
  std::string rgb_path, depth_path;
  std::optional<Pose> gt_pose;  ///< ground truth nearest in time (within max_difference), if any
};

struct Sequence {
  std::string name;    ///< folder name
  std::string root;    ///< folder path
  std::string format;  ///< "tum", "redwood" or "7scenes"
  Intrinsics intrinsics;
  int depth_invalid_raw = 0;  ///< raw value meaning "no depth" besides 0 (7-Scenes: 65535)
  std::vector<FrameSource> frames;
  Trajectory groundtruth;  ///< the complete ground truth, as the TUM tools read it; may be empty
  /// Where load_frame finds frames decoded before (harness/io/frame_cache.hpp); null: every load decodes.
  std::shared_ptr<FrameCache> frame_cache;
};

struct DatasetOptions {
  size_t stride = 1;  ///< every stride-th associated frame (paper 000 uses 5)
  size_t first = 0;   ///< frame range [first, last) over the associated frames
  size_t last = static_cast<size_t>(-1);
  std::optional<Intrinsics> intrinsics;  ///< overrides what the folder / its name implies
  double max_difference = 0.02;          ///< associate.py defaults
  double offset = 0.0;
};

/// Detects the layout (TUM lists; Redwood color/ + depth/ + .log; 7-Scenes frame-*.pose.txt) and
/// opens it. InputError naming the folder if it is missing or matches no layout.
Sequence open_dataset(const std::string& dir, const DatasetOptions& options = {});

/// Loads frame i as the sensor gave it (colour, depth in metres; its truth stays in seq.frames[i]).
/// InputError naming the file at fault.
RgbdFrame load_frame(const Sequence& seq, size_t i);

/// What a method is told of the sequence (begin_sequence): name, folder, calibration, frame count and
/// the folder's landmarks.txt if it has one.
SequenceInfo sequence_info(const Sequence& seq);

/// Applies range and stride to an already associated frame list (shared by every layout).
void select_frames(std::vector<FrameSource>& frames, const DatasetOptions& options);

/// Attaches to each frame the ground-truth pose associated to its stamp (associate.py rules).
void attach_groundtruth(std::vector<FrameSource>& frames, const Trajectory& gt, const DatasetOptions& o);

Sequence open_tum_dataset(const std::string& dir, const DatasetOptions& options);
Sequence open_redwood_dataset(const std::string& dir, const DatasetOptions& options);
/// Redwood / Open3D .log trajectory: per pose a line "id id frame", then 4 rows of the 4x4
/// camera-to-world matrix. InputError naming the file and line on a truncated matrix or a bad number.
std::vector<Pose> read_redwood_log(const std::string& path);
bool looks_like_tum(const std::string& dir);
bool looks_like_redwood(const std::string& dir);

}  // namespace rgbd
