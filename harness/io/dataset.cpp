#include "harness/io/dataset.hpp"

#include <filesystem>

#include "harness/core/error.hpp"
#include "harness/io/image_io.hpp"
#include "harness/io/tum_lists.hpp"

namespace rgbd {

Sequence open_dataset(const std::string& dir, const DatasetOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError("dataset folder " + dir + ": not found");
  if (looks_like_tum(dir)) return open_tum_dataset(dir, options);
  if (looks_like_redwood(dir)) return open_redwood_dataset(dir, options);
  throw InputError("dataset folder " + dir +
                   ": no known layout (TUM: rgb.txt + depth.txt; Redwood: color/ + depth/ + *.log; "
                   "7-Scenes: frame-*.color.png + frame-*.pose.txt)");
}

void select_frames(std::vector<FrameSource>& frames, const DatasetOptions& options) {
  std::vector<FrameSource> kept;
  const size_t stride = options.stride == 0 ? 1 : options.stride;
  const size_t last = std::min(options.last, frames.size());
  for (size_t i = options.first; i < last; i += stride) kept.push_back(std::move(frames[i]));
  frames = std::move(kept);
}

void attach_groundtruth(std::vector<FrameSource>& frames, const Trajectory& gt, const DatasetOptions& o) {
  std::vector<double> frame_stamps, gt_stamps;
  for (const auto& f : frames) frame_stamps.push_back(f.stamp);
  for (const auto& p : gt) gt_stamps.push_back(p.stamp);
  for (auto [i, j] : associate(frame_stamps, gt_stamps, o.offset, o.max_difference)) frames[i].gt_pose = gt[j].pose;
}

RgbdFrame load_frame(const Sequence& seq, size_t i) {
  const FrameSource& src = seq.frames.at(i);
  RgbdFrame f;
  f.stamp = src.stamp;
  f.index = i;
  f.bgr = read_color_image(src.rgb_path, seq.intrinsics, seq.frame_cache.get());
  f.depth = read_depth_image(src.depth_path, seq.intrinsics, seq.depth_invalid_raw, seq.frame_cache.get());
  return f;
}

SequenceInfo sequence_info(const Sequence& seq) {
  SequenceInfo info;
  info.name = seq.name;
  info.root = seq.root;
  info.intrinsics = seq.intrinsics;
  info.frames = seq.frames.size();
  const auto library = std::filesystem::path(seq.root) / "landmarks.txt";
  if (std::filesystem::exists(library)) info.landmark_library = library.string();
  return info;
}

}  // namespace rgbd
