#include "harness/synth/generator.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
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
#include "harness/synth/groundtruth_error.hpp"
#include "harness/synth/kinect_renderer.hpp"
#include "harness/synth/noise.hpp"

namespace rgbd::synth {
namespace fs = std::filesystem;

Intrinsics synthetic_intrinsics() {
  Intrinsics K;  // defaults: 525, 525, 319.5, 239.5, no distortion, 640x480
  K.depth_scale = 5000.0;
  K.name = "synthetic";
  return K;
}

namespace {

/// A synthetic stamp's text: stamps start at 1 s, written to the microsecond as TUM's are.
std::string stamp_text(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", std::round((1.0 + t) * 1e6) / 1e6);
  return std::string(buf);
}

/// Time on the path of each frame's depth and colour: i / fps, and with the Kinect model the depth stamps'
/// jitter and the colour camera's own offset and jitter (kinect_model.hpp, measured on fr1/xyz).
void frame_times(const SequenceConfig& c, bool kinect, std::vector<double>& t_depth, std::vector<double>& t_colour) {
  t_depth.assign(c.frames, 0.0), t_colour.assign(c.frames, 0.0);
  for (size_t i = 0; i < c.frames; ++i) {
    t_depth[i] = t_colour[i] = double(i) / c.fps;
    if (!kinect || !c.noise) continue;
    double g0, g1;
    gaussian_pair(splitmix64(c.seed * 0x51ed27ULL + 0x7173ULL) ^ uint64_t(i), g0, g1);
    const double clip = 2.5;
    t_depth[i] += c.kinect.depth_jitter_s * std::clamp(g0, -clip, clip);
    t_colour[i] = t_depth[i] + c.kinect.colour_offset_s + c.kinect.colour_jitter_s * std::clamp(g1, -clip, clip);
  }
}

/// groundtruth.txt: each colour frame's pose (mid-exposure) stamped on the ground truth's clock, or the path
/// sampled on a motion capture's own clock (groundtruth_rate_hz), with that capture's errors where set.
void write_ground_truth_file(const SequenceConfig& c, bool kinect, const std::vector<double>& t_colour,
                             const PoseAt& pose_at, const std::vector<Pose>& poses, const std::string& path) {
  const double gt_offset = kinect ? c.kinect.groundtruth_offset_s : 0.0;
  Trajectory gt;
  const double gt_rate = kinect ? c.kinect.groundtruth_rate_hz : 0.0;
  if (gt_rate <= 0) {
    for (size_t i = 0; i < c.frames; ++i)
      gt.push_back({std::stod(stamp_text(t_colour[i] + gt_offset)), kinect ? pose_at(t_colour[i]) : poses[i]});
  } else {  // a motion-capture clock of its own
    for (long k = long(std::floor((t_colour.front() - 0.1) * gt_rate)); double(k) / gt_rate <= t_colour.back() + 0.1; ++k)
      gt.push_back({std::stod(stamp_text(double(k) / gt_rate + gt_offset)), pose_at(double(k) / gt_rate)});
  }
  // A motion capture's own errors (KinectSetting::groundtruth_noise_m, calibration_error_m, ...).
  const KinectSetting& k = c.kinect;
  const bool gt_error = kinect && (k.groundtruth_noise_m > 0 || k.groundtruth_noise_deg > 0 || k.calibration_error_m > 0 ||
                                   k.calibration_error_deg > 0);
  if (gt_error)
    gt = with_groundtruth_error(gt, {calibration_error(k.calibration_error_m, k.calibration_error_deg, c.seed),
                                     k.groundtruth_noise_m, k.groundtruth_noise_deg}, c.seed);
  write_file_atomic(path, std::string(gt_error ? "# ground truth trajectory (synthetic, with a motion capture's errors)\n"
                                               : "# ground truth trajectory (exact, synthetic)\n") +
                              format_tum_trajectory(gt));
}

void write_intrinsics_file(const Intrinsics& K, const std::string& path) {
  char intr[320];
  std::snprintf(intr, sizeof intr, "# fx fy cx cy k1 k2 p1 p2 k3 depth_scale width height\n%.3f %.3f %.3f %.3f %.4f %.4f %.4f %.4f %.4f %.1f %d %d\n",
                K.fx, K.fy, K.cx, K.cy, K.distortion[0], K.distortion[1], K.distortion[2], K.distortion[3], K.distortion[4],
                K.depth_scale, K.width, K.height);
  write_file_atomic(path, intr);
}

/// landmarks.txt and each landmark's image (landmarks/L<id>.png) under `dir`.
void write_landmark_files(const std::vector<Landmark>& landmarks, const fs::path& dir) {
  std::string lm = "# id cx cy cz nx ny nz size_m image (world frame: x width, y length, z up; metres)\n";
  for (const auto& L : landmarks) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%d %.4f %.4f %.4f %.0f %.0f %.0f %.3f landmarks/L%d.png\n", L.id, L.center.x(),
                  L.center.y(), L.center.z(), L.normal.x(), L.normal.y(), L.normal.z(), L.size, L.id);
    lm += buf;
    cv::imwrite((dir / "landmarks" / ("L" + std::to_string(L.id) + ".png")).string(), L.image);
  }
  write_file_atomic((dir / "landmarks.txt").string(), lm);
}

}  // namespace

SceneConfig scene_config(const SequenceConfig& c) {
  SceneConfig sc;
  const std::string sensor = resolved_sensor(c);
  if (sensor != "kinect" && sensor != "gaussian")
    throw ConfigError("synthetic sensor '" + c.sensor + "': expected auto, kinect or gaussian");
  if (!is_mesh_scene_name(c.scene))
    throw ConfigError("synthetic scene '" + c.scene + "': expected room-WxL[xH], clutter-WxL[xH], desk-WxL[xH] (metres) or mesh:FILE");
  if (sensor == "kinect") validate_kinect(c.kinect);
  if (sensor == "gaussian" && !parse_scene_name(c.scene, sc))
    throw ConfigError("synthetic scene '" + c.scene + "': sensor gaussian renders the box room only (room-WxL[xH])");
  std::string room = c.scene;
  if (c.scene.rfind("clutter-", 0) == 0) room = "room-" + c.scene.substr(8);
  if (c.scene.rfind("desk-", 0) == 0) room = "room-" + c.scene.substr(5);
  parse_scene_name(room, sc);  // mesh:FILE keeps the default size until the mesh is loaded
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
    throw ConfigError("synthetic trajectory '" + c.trajectory + "': expected handheld, robot, rotate, desk or scan");
  if (c.frames < 2) throw ConfigError("synthetic sequence: need at least 2 frames");
  // The room's own scenes only: a mesh file's extent is whatever the file holds (an object, a scan).
  if (c.scene.rfind("mesh:", 0) != 0) require_path_inside_room(c.trajectory, sc, c.frames, c.fps, c.seed);
  const bool kinect = resolved_sensor(c) == "kinect";
  // The scene: the box room analytically (sensor gaussian) or any mesh scene through Embree (kinect).
  std::optional<Scene> box;
  std::optional<MeshScene> mesh;
  std::unique_ptr<KinectRenderer> renderer;
  if (kinect) {
    mesh = build_mesh_scene(c.scene, sc);
    renderer = std::make_unique<KinectRenderer>(*mesh, synthetic_intrinsics(), c.kinect);
  } else {
    box = build_scene(sc);
  }
  const SceneConfig& room = kinect ? mesh->room : sc;
  const Intrinsics K = kinect ? renderer->intrinsics() : synthetic_intrinsics();
  const std::vector<Landmark>& landmarks = kinect ? mesh->landmarks : box->landmarks;
  const PoseAt pose_at = [&](double t) { return camera_pose_at(c.trajectory, room, t, c.frames, c.fps, c.seed); };
  // The original renderer's poses, frame by frame (the Kinect path is sampled at each stamp instead).
  const auto poses = kinect ? std::vector<Pose>{} : make_camera_path(c.trajectory, room, c.frames, c.fps, c.seed);
  RenderOptions ro;
  ro.noise = c.noise;
  ro.lighting = c.lighting;

  const fs::path tmp = fs::path(out_dir).string() + ".tmp." + std::to_string(::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp / "rgb");
  fs::create_directories(tmp / "depth");
  fs::create_directories(tmp / "landmarks");

  std::vector<double> t_depth, t_colour;
  frame_times(c, kinect, t_depth, t_colour);
  double render_ms = 0;
  const std::vector<int> png = {cv::IMWRITE_PNG_COMPRESSION, 1};
  // Frames in parallel; the renderers' own loops then run on the calling thread (no nested teams).
#pragma omp parallel for schedule(dynamic) reduction(+ : render_ms)
  for (long i = 0; i < long(c.frames); ++i) {
    cv::Mat bgr, depth;
    Stopwatch w;
    const uint64_t seed = c.seed * 1000003ULL + uint64_t(i);
    if (kinect) {
      renderer->render_depth(pose_at, t_depth[i], c.noise, seed, depth);
      renderer->render_colour(pose_at, t_colour[i], c.lighting, c.noise, seed, bgr);
    } else {
      render_view(*box, K, poses[i], ro, seed, bgr, depth);
    }
    render_ms += w.elapsed_ms();
    cv::imwrite((tmp / "rgb" / (stamp_text(t_colour[i]) + ".png")).string(), bgr, png);
    cv::imwrite((tmp / "depth" / (stamp_text(t_depth[i]) + ".png")).string(), depth_to_raw16(depth, K.depth_scale), png);
  }
  stats.render_ms_per_frame = render_ms / double(c.frames);

  std::string rgb_txt = "# color images\n# synthetic: " + description + "\n# timestamp filename\n";
  std::string depth_txt = "# depth maps\n# synthetic: " + description + "\n# timestamp filename\n";
  for (size_t i = 0; i < c.frames; ++i) {
    rgb_txt += stamp_text(t_colour[i]) + " rgb/" + stamp_text(t_colour[i]) + ".png\n";
    depth_txt += stamp_text(t_depth[i]) + " depth/" + stamp_text(t_depth[i]) + ".png\n";
  }
  write_file_atomic((tmp / "rgb.txt").string(), rgb_txt);
  write_file_atomic((tmp / "depth.txt").string(), depth_txt);
  write_ground_truth_file(c, kinect, t_colour, pose_at, poses, (tmp / "groundtruth.txt").string());
  write_intrinsics_file(K, (tmp / "intrinsics.txt").string());
  write_landmark_files(landmarks, tmp);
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
