// Redwood / Augmented ICL-NUIM folders (color/ or image/, depth/, a .log trajectory; Choi et al. 2015)
// and 7-Scenes folders (frame-XXXXXX.{color.png,depth.png,pose.txt}; Shotton et al. 2013). Depth in mm.
// Neither carries timestamps: frame k gets stamp k / 30 s (both were recorded at 30 Hz).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/core/error.hpp"
#include "harness/io/dataset.hpp"

namespace rgbd {
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> sorted_files(const fs::path& dir, const std::string& suffix) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

fs::path colour_dir(const fs::path& root) {
  for (const char* name : {"color", "image", "rgb"})
    if (fs::is_directory(root / name)) return root / name;
  return {};
}

std::optional<fs::path> find_log(const fs::path& root) {
  for (const char* name : {"trajectory.log", "groundtruth.log"})
    if (fs::exists(root / name)) return root / name;
  return std::nullopt;
}

}  // namespace

std::vector<Pose> read_redwood_log(const std::string& file) {
  const fs::path path(file);
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open");
  std::vector<Pose> poses;
  std::string header;
  int line = 0;
  while (std::getline(in, header)) {
    ++line;
    if (header.find_first_not_of(" \t\r") == std::string::npos) continue;
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
      std::string row;
      if (!std::getline(in, row))
        throw InputError(path.string() + ":" + std::to_string(line) + ": truncated 4x4 matrix");
      ++line;
      std::istringstream s(row);
      for (int c = 0; c < 4; ++c) s >> M(r, c);
      if (!s) throw InputError(path.string() + ":" + std::to_string(line) + ": expected 4 numbers");
    }
    Pose T = Pose::Identity();
    T.matrix() = M;
    poses.push_back(T);
  }
  return poses;
}

namespace {

std::optional<Intrinsics> read_open3d_camera_json(const fs::path& path) {
  // camera_primesense.json holds "intrinsic_matrix": [fx,0,0, 0,fy,0, cx,cy,1] (column major).
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  auto key = text.find("\"intrinsic_matrix\"");
  if (key == std::string::npos) return std::nullopt;
  auto open = text.find('[', key), close = text.find(']', key);
  std::string list = text.substr(open + 1, close - open - 1);
  std::replace(list.begin(), list.end(), ',', ' ');
  std::istringstream s(list);
  double m[9];
  for (double& v : m) s >> v;
  if (!s) return std::nullopt;
  Intrinsics K = *intrinsics_preset("primesense");
  K.fx = m[0];
  K.fy = m[4];
  K.cx = m[6];
  K.cy = m[7];
  K.name = path.string();
  auto read_int = [&](const char* name, int& out) {
    auto k = text.find(name);
    if (k == std::string::npos) return;
    try {
      out = std::stoi(text.substr(text.find(':', k) + 1));
    } catch (const std::exception&) {  // std::stoi's invalid_argument / out_of_range: name the file instead
      throw InputError(path.string() + ": " + name + " is not a number");
    }
  };
  read_int("\"width\"", K.width);
  read_int("\"height\"", K.height);
  return K;
}

}  // namespace

bool looks_like_redwood(const std::string& dir) {
  const fs::path root(dir);
  if (!sorted_files(root, ".pose.txt").empty()) return true;  // 7-Scenes
  return !colour_dir(root).empty() && fs::is_directory(root / "depth");
}

Sequence open_redwood_dataset(const std::string& dir, const DatasetOptions& options) {
  const fs::path root(dir);
  Sequence seq;
  seq.root = dir;
  seq.name = fs::weakly_canonical(root).filename().string();
  constexpr double kFrameRate = 30.0;
  std::vector<Pose> poses;

  const auto pose_files = sorted_files(root, ".pose.txt");
  if (!pose_files.empty()) {
    seq.format = "7scenes";
    seq.intrinsics = *intrinsics_preset("7scenes");
    seq.depth_invalid_raw = 65535;
    for (const auto& p : pose_files) {
      const std::string stem = p.string().substr(0, p.string().size() - std::string(".pose.txt").size());
      FrameSource f;
      f.rgb_path = stem + ".color.png";
      f.depth_path = stem + ".depth.png";
      std::ifstream in(p);
      Eigen::Matrix4d M;
      for (int i = 0; i < 16; ++i) in >> M(i / 4, i % 4);
      if (!in) throw InputError(p.string() + ": expected a 4x4 matrix");
      Pose T = Pose::Identity();
      T.matrix() = M;
      poses.push_back(T);
      seq.frames.push_back(std::move(f));
    }
  } else {
    seq.format = "redwood";
    auto colour = sorted_files(colour_dir(root), ".jpg");
    if (colour.empty()) colour = sorted_files(colour_dir(root), ".png");
    const auto depth = sorted_files(root / "depth", ".png");
    if (colour.size() != depth.size())
      throw InputError("dataset folder " + dir + ": " + std::to_string(colour.size()) + " colour images but " +
                       std::to_string(depth.size()) + " depth images");
    for (size_t i = 0; i < colour.size(); ++i) seq.frames.push_back({0.0, colour[i].string(), depth[i].string(), {}});
    if (auto log = find_log(root)) {
      poses = read_redwood_log(log->string());
      if (poses.size() != seq.frames.size())
        throw InputError(log->string() + ": " + std::to_string(poses.size()) + " poses for " +
                         std::to_string(seq.frames.size()) + " frames");
    }
    seq.intrinsics = *intrinsics_preset("primesense");
    for (const fs::path& cam : {root / "camera_primesense.json", root.parent_path() / "camera_primesense.json"})
      if (auto K = read_open3d_camera_json(cam)) {
        seq.intrinsics = *K;
        break;
      }
  }
  if (options.intrinsics) seq.intrinsics = *options.intrinsics;
  if (seq.frames.empty()) throw InputError("dataset folder " + dir + ": no frames");

  for (size_t i = 0; i < seq.frames.size(); ++i) {
    // Stamps rounded to 6 decimals, the precision trajectory files carry.
    seq.frames[i].stamp = std::round(i / kFrameRate * 1e6) / 1e6;
    if (i < poses.size()) seq.groundtruth.push_back({seq.frames[i].stamp, poses[i]});
  }
  select_frames(seq.frames, options);
  attach_groundtruth(seq.frames, seq.groundtruth, options);
  return seq;
}

}  // namespace rgbd
