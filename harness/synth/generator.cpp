#include "harness/synth/generator.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "harness/core/error.hpp"
#include "harness/core/timing.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/image_io.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/synth/camera_paths.hpp"

namespace rgbd::synth {
namespace fs = std::filesystem;

Intrinsics synthetic_intrinsics() {
  Intrinsics K;  // defaults: 525, 525, 319.5, 239.5, no distortion, 640x480
  K.depth_scale = 5000.0;
  K.name = "synthetic";
  return K;
}

std::string describe(const SequenceConfig& c) {
  std::ostringstream s;
  s << "scene=" << c.scene << " trajectory=" << c.trajectory << " frames=" << c.frames << " fps=" << c.fps
    << " seed=" << c.seed << " lighting=" << c.lighting << " noise=" << (c.noise ? 1 : 0) << " boxes=" << c.boxes
    << " landmarks=" << c.landmarks << " free_boxes=" << c.free_boxes;
  if (c.landmark_height != 1.6) s << " landmark_height=" << c.landmark_height;  // older folders keep their names
  s << " generator=2";
  return s.str();
}

SceneConfig scene_config(const SequenceConfig& c) {
  SceneConfig sc;
  if (!parse_scene_name(c.scene, sc))
    throw ConfigError("synthetic scene '" + c.scene + "': expected room-WxL or room-WxLxH (metres)");
  sc.seed = c.seed;
  sc.boxes = c.boxes;
  sc.free_boxes = c.free_boxes;
  sc.landmarks = c.landmarks;
  sc.landmark_height = c.landmark_height;
  return sc;
}

GenerateStats generate_sequence(const SequenceConfig& c, const std::string& out_dir) {
  GenerateStats stats;
  Stopwatch total;
  const std::string description = describe(c);
  {
    std::ifstream existing(fs::path(out_dir) / "scene.txt");
    std::string line;
    if (existing && std::getline(existing, line) && line == description) {
      stats.reused = true;
      return stats;
    }
  }
  const SceneConfig sc = scene_config(c);
  if (!is_camera_path(c.trajectory))
    throw ConfigError("synthetic trajectory '" + c.trajectory + "': expected handheld, robot or rotate");
  if (c.frames < 2) throw ConfigError("synthetic sequence: need at least 2 frames");
  const Scene scene = build_scene(sc);
  const Intrinsics K = synthetic_intrinsics();
  const auto poses = make_camera_path(c.trajectory, sc, c.frames, c.fps, c.seed);
  RenderOptions ro;
  ro.noise = c.noise;
  ro.lighting = c.lighting;

  const fs::path tmp = fs::path(out_dir).string() + ".tmp." + std::to_string(::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp / "rgb");
  fs::create_directories(tmp / "depth");
  fs::create_directories(tmp / "landmarks");

  std::vector<double> stamps(c.frames);
  std::vector<std::string> names(c.frames);
  for (size_t i = 0; i < c.frames; ++i) {
    stamps[i] = std::round((1.0 + double(i) / c.fps) * 1e6) / 1e6;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6f.png", stamps[i]);
    names[i] = buf;
  }
  double render_ms = 0;
  const std::vector<int> png = {cv::IMWRITE_PNG_COMPRESSION, 1};
  // Frames in parallel; render_view's own loop then runs on the calling thread (no nested teams).
#pragma omp parallel for schedule(dynamic) reduction(+ : render_ms)
  for (long i = 0; i < long(c.frames); ++i) {
    cv::Mat bgr, depth;
    Stopwatch w;
    render_view(scene, K, poses[i], ro, c.seed * 1000003ULL + uint64_t(i), bgr, depth);
    render_ms += w.elapsed_ms();
    cv::imwrite((tmp / "rgb" / names[i]).string(), bgr, png);
    cv::imwrite((tmp / "depth" / names[i]).string(), depth_to_raw16(depth, K.depth_scale), png);
  }
  stats.render_ms_per_frame = render_ms / double(c.frames);

  std::string rgb_txt = "# color images\n# synthetic: " + description + "\n# timestamp filename\n";
  std::string depth_txt = "# depth maps\n# synthetic: " + description + "\n# timestamp filename\n";
  Trajectory gt;
  for (size_t i = 0; i < c.frames; ++i) {
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "%.6f", stamps[i]);
    rgb_txt += std::string(stamp) + " rgb/" + names[i] + "\n";
    depth_txt += std::string(stamp) + " depth/" + names[i] + "\n";
    gt.push_back({stamps[i], poses[i]});
  }
  write_file_atomic((tmp / "rgb.txt").string(), rgb_txt);
  write_file_atomic((tmp / "depth.txt").string(), depth_txt);
  write_file_atomic((tmp / "groundtruth.txt").string(), "# ground truth trajectory (exact, synthetic)\n" +
                                                            format_tum_trajectory(gt));
  char intr[256];
  std::snprintf(intr, sizeof intr, "# fx fy cx cy k1 k2 p1 p2 k3 depth_scale width height\n%.3f %.3f %.3f %.3f 0 0 0 0 0 %.1f %d %d\n",
                K.fx, K.fy, K.cx, K.cy, K.depth_scale, K.width, K.height);
  write_file_atomic((tmp / "intrinsics.txt").string(), intr);
  std::string lm = "# id cx cy cz nx ny nz size_m image (world frame: x width, y length, z up; metres)\n";
  for (const auto& L : scene.landmarks) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%d %.4f %.4f %.4f %.0f %.0f %.0f %.3f landmarks/L%d.png\n", L.id, L.center.x(),
                  L.center.y(), L.center.z(), L.normal.x(), L.normal.y(), L.normal.z(), L.size, L.id);
    lm += buf;
    cv::imwrite((tmp / "landmarks" / ("L" + std::to_string(L.id) + ".png")).string(), L.image);
  }
  write_file_atomic((tmp / "landmarks.txt").string(), lm);
  write_file_atomic((tmp / "scene.txt").string(), description + "\n");

  if (fs::path(out_dir).has_parent_path()) fs::create_directories(fs::path(out_dir).parent_path());
  std::error_code ec;
  fs::remove_all(out_dir, ec);
  fs::rename(tmp, out_dir, ec);
  if (ec) {
    // Another process generated the same folder meanwhile: keep its copy if it is this config.
    std::ifstream other(fs::path(out_dir) / "scene.txt");
    std::string line;
    fs::remove_all(tmp);
    if (other && std::getline(other, line) && line == description) {
      stats.reused = true;
      return stats;
    }
    throw InputError(out_dir + ": cannot replace it with the generated sequence: " + ec.message());
  }
  stats.total_s = total.elapsed_ms() / 1000.0;
  return stats;
}

}  // namespace rgbd::synth
