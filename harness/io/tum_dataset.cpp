// TUM RGB-D folder: rgb.txt, depth.txt, optional groundtruth.txt (Sturm et al. 2012 file formats).
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/core/error.hpp"
#include "harness/io/dataset.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/io/tum_lists.hpp"

namespace rgbd {
namespace fs = std::filesystem;

bool looks_like_tum(const std::string& dir) {
  return fs::exists(fs::path(dir) / "rgb.txt") && fs::exists(fs::path(dir) / "depth.txt");
}

namespace {

/// intrinsics.txt written by the synthetic generator (or by a user): one line
/// "fx fy cx cy k1 k2 p1 p2 k3 depth_scale width height", '#' comments.
std::optional<Intrinsics> read_intrinsics_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    Intrinsics K;
    K.name = path.string();
    s >> K.fx >> K.fy >> K.cx >> K.cy;
    for (double& d : K.distortion) s >> d;
    s >> K.depth_scale >> K.width >> K.height;
    if (!s || K.fx <= 0 || K.fy <= 0 || K.depth_scale <= 0 || K.width <= 0 || K.height <= 0)
      throw InputError(path.string() + ": expected 'fx fy cx cy k1 k2 p1 p2 k3 depth_scale width height'");
    return K;
  }
  throw InputError(path.string() + ": no intrinsics line");
}

}  // namespace

Sequence open_tum_dataset(const std::string& dir, const DatasetOptions& options) {
  const fs::path root(dir);
  Sequence seq;
  seq.root = dir;
  seq.name = fs::weakly_canonical(root).filename().string();
  seq.format = "tum";

  if (options.intrinsics) {
    seq.intrinsics = *options.intrinsics;
  } else if (auto K = read_intrinsics_file(root / "intrinsics.txt")) {
    seq.intrinsics = *K;
  } else if (auto K = intrinsics_from_sequence_name(seq.name)) {
    seq.intrinsics = *K;
  } else {
    throw InputError("dataset folder " + dir +
                     ": camera unknown; name the folder after its TUM camera (freiburg1/fr1 ...), add an "
                     "intrinsics.txt, or give intrinsics in the experiment config");
  }

  const auto rgb = read_tum_list((root / "rgb.txt").string(), 1);
  const auto depth = read_tum_list((root / "depth.txt").string(), 1);
  if (rgb.empty()) throw InputError((root / "rgb.txt").string() + ": lists no images");
  std::vector<double> rgb_stamps, depth_stamps;
  for (const auto& e : rgb) rgb_stamps.push_back(e.stamp);
  for (const auto& e : depth) depth_stamps.push_back(e.stamp);
  // Colour frames without a depth frame inside max_difference are dropped, as associate.py does.
  for (auto [i, j] : associate(rgb_stamps, depth_stamps, options.offset, options.max_difference)) {
    FrameSource f;
    f.stamp = rgb[i].stamp;
    f.rgb_path = (root / rgb[i].fields[0]).string();
    f.depth_path = (root / depth[j].fields[0]).string();
    seq.frames.push_back(std::move(f));
  }
  if (seq.frames.empty())
    throw InputError("dataset folder " + dir + ": no colour frame has a depth frame within " +
                     std::to_string(options.max_difference) + " s");

  if (fs::exists(root / "groundtruth.txt")) seq.groundtruth = read_tum_trajectory((root / "groundtruth.txt").string());
  select_frames(seq.frames, options);
  attach_groundtruth(seq.frames, seq.groundtruth, options);
  return seq;
}

}  // namespace rgbd
