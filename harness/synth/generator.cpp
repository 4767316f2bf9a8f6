#include "harness/synth/generator.hpp"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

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
    for (long k = long(std::floor((t_colour.front() - 0.1) * gt_rate)); double(k) / gt_rate <= t_colour.back() + 0.1;
         ++k)
      gt.push_back({std::stod(stamp_text(double(k) / gt_rate + gt_offset)), pose_at(double(k) / gt_rate)});
  }
  // A motion capture's own errors (KinectSetting::groundtruth_noise_m, calibration_error_m, ...).
  const KinectSetting& k = c.kinect;
  const bool gt_error = kinect && (k.groundtruth_noise_m > 0 || k.groundtruth_noise_deg > 0 ||
                                   k.calibration_error_m > 0 || k.calibration_error_deg > 0);
  if (gt_error)
    gt = with_groundtruth_error(gt,
                                {calibration_error(k.calibration_error_m, k.calibration_error_deg, c.seed),
                                 k.groundtruth_noise_m, k.groundtruth_noise_deg},
                                c.seed);
  write_file_atomic(path,
                    std::string(gt_error ? "# ground truth trajectory (synthetic, with a motion capture's errors)\n"
                                         : "# ground truth trajectory (exact, synthetic)\n") +
                        format_tum_trajectory(gt));
}

void write_intrinsics_file(const Intrinsics& K, const std::string& path) {
  char intr[320];
  std::snprintf(intr, sizeof intr,
                "# fx fy cx cy k1 k2 p1 p2 k3 depth_scale width height\n%.3f %.3f %.3f %.3f %.4f %.4f %.4f %.4f %.4f "
                "%.1f %d %d\n",
                K.fx, K.fy, K.cx, K.cy, K.distortion[0], K.distortion[1], K.distortion[2], K.distortion[3],
                K.distortion[4], K.depth_scale, K.width, K.height);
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
    throw ConfigError("synthetic scene '" + c.scene +
                      "': expected room-WxL[xH], clutter-WxL[xH], desk-WxL[xH] (metres) or mesh:FILE");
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

namespace {

/// What renders a sequence's frames, and what it renders them with: the camera, the landmarks, the path.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Frame i: its colour exposed at t_colour, its depth measured at t_depth, noise drawn from `seed`.
  virtual void render(size_t i, double t_depth, double t_colour, uint64_t seed, cv::Mat& bgr, cv::Mat& depth) const = 0;

  Intrinsics K;
  std::vector<Landmark> landmarks;
  PoseAt pose_at;           ///< the camera path at any time
  std::vector<Pose> poses;  ///< each frame's pose where the source renders frame by frame (else empty)
};

/// Sensor gaussian: the box room analytically, with Gaussian axial noise only (renderer.hpp), frame i at
/// the path's pose i.
class BoxRoomFrames final : public FrameSource {
 public:
  BoxRoomFrames(const SequenceConfig& c, const SceneConfig& room) : scene_(build_scene(room)) {
    K = synthetic_intrinsics();
    landmarks = scene_.landmarks;
    pose_at = [c, room](double t) { return camera_pose_at(c.trajectory, room, t, c.frames, c.fps, c.seed); };
    poses = make_camera_path(c.trajectory, room, c.frames, c.fps, c.seed);
    options_.noise = c.noise;
    options_.lighting = c.lighting;
  }
  void render(size_t i, double, double, uint64_t seed, cv::Mat& bgr, cv::Mat& depth) const override {
    render_view(scene_, K, poses[i], options_, seed, bgr, depth);
  }

 private:
  Scene scene_;
  RenderOptions options_;
};

/// Sensor kinect: any mesh scene by Embree ray casting through the Kinect v1 model (kinect_renderer.hpp),
/// depth and colour each at its own stamp on the path.
class KinectFrames final : public FrameSource {
 public:
  KinectFrames(const SequenceConfig& c, const SceneConfig& room)
      : mesh_(build_mesh_scene(c.scene, room)),
        renderer_(mesh_, synthetic_intrinsics(), c.kinect),
        noise_(c.noise),
        lighting_(c.lighting) {
    K = renderer_.intrinsics();
    landmarks = mesh_.landmarks;
    pose_at = [c, path_room = mesh_.room](double t) {
      return camera_pose_at(c.trajectory, path_room, t, c.frames, c.fps, c.seed);
    };
  }
  void render(size_t, double t_depth, double t_colour, uint64_t seed, cv::Mat& bgr, cv::Mat& depth) const override {
    renderer_.render_depth(pose_at, t_depth, noise_, seed, depth);
    renderer_.render_colour(pose_at, t_colour, lighting_, noise_, seed, bgr);
  }

 private:
  MeshScene mesh_;  ///< before renderer_, which keeps a reference to it
  KinectRenderer renderer_;
  bool noise_;
  double lighting_;
};

/// Whether `dir` already holds the sequence `description` names (its scene.txt's line).
bool holds_sequence(const fs::path& dir, const std::string& description) {
  std::ifstream existing(dir / "scene.txt");
  std::string line;
  return existing && std::getline(existing, line) && line == description;
}

/// rgb.txt and depth.txt: each frame's stamp and image, under a header naming the description.
void write_frame_lists(const fs::path& dir, const std::string& description, const std::vector<double>& t_colour,
                       const std::vector<double>& t_depth) {
  std::string rgb_txt = "# color images\n# synthetic: " + description + "\n# timestamp filename\n";
  std::string depth_txt = "# depth maps\n# synthetic: " + description + "\n# timestamp filename\n";
  for (size_t i = 0; i < t_colour.size(); ++i) {
    rgb_txt += stamp_text(t_colour[i]) + " rgb/" + stamp_text(t_colour[i]) + ".png\n";
    depth_txt += stamp_text(t_depth[i]) + " depth/" + stamp_text(t_depth[i]) + ".png\n";
  }
  write_file_atomic((dir / "rgb.txt").string(), rgb_txt);
  write_file_atomic((dir / "depth.txt").string(), depth_txt);
}

/// Renders frames 0, render_every, 2 render_every, ... (every frame by default) into tmp/rgb and tmp/depth,
/// frames in parallel (the renderers' own loops then run on the calling thread: no nested teams); the render
/// time per rendered frame. Frame i's image depends on i alone (its pose, stamps and noise seed), never on
/// which other frames are rendered.
double render_frames(const SequenceConfig& c, const FrameSource& source, const std::vector<double>& t_depth,
                     const std::vector<double>& t_colour, const fs::path& tmp) {
  double render_ms = 0;
  const std::vector<int> png = {cv::IMWRITE_PNG_COMPRESSION, 1};
  const long every = long(std::max<size_t>(c.render_every, 1));
  const long rendered = (long(c.frames) + every - 1) / every;
#pragma omp parallel for schedule(dynamic) reduction(+ : render_ms)
  for (long r = 0; r < rendered; ++r) {
    const long i = r * every;
    cv::Mat bgr, depth;
    Stopwatch w;
    source.render(size_t(i), t_depth[i], t_colour[i], c.seed * 1000003ULL + uint64_t(i), bgr, depth);
    render_ms += w.elapsed_ms();
    cv::imwrite((tmp / "rgb" / (stamp_text(t_colour[i]) + ".png")).string(), bgr, png);
    cv::imwrite((tmp / "depth" / (stamp_text(t_depth[i]) + ".png")).string(),
                depth_to_raw16(depth, source.K.depth_scale), png);
  }
  return render_ms / double(rendered);
}

/// Moves the finished temporary folder to out_dir; false when another process generated the same sequence
/// there meanwhile (its copy is kept). InputError when out_dir cannot be replaced.
bool replace_folder(const fs::path& tmp, const std::string& out_dir, const std::string& description) {
  if (fs::path(out_dir).has_parent_path()) fs::create_directories(fs::path(out_dir).parent_path());
  std::error_code ec;
  fs::remove_all(out_dir, ec);
  fs::rename(tmp, out_dir, ec);
  if (!ec) return true;
  fs::remove_all(tmp);
  if (holds_sequence(out_dir, description)) return false;
  throw InputError(out_dir + ": cannot replace it with the generated sequence: " + ec.message());
}

}  // namespace

GenerateStats generate_sequence(const SequenceConfig& c, const std::string& out_dir) {
  GenerateStats stats;
  Stopwatch total;
  const std::string description = describe(c);
  if (holds_sequence(out_dir, description)) {
    stats.reused = true;
    return stats;
  }
  const SceneConfig sc = scene_config(c);
  if (!is_camera_path(c.trajectory))
    throw ConfigError("synthetic trajectory '" + c.trajectory + "': expected handheld, robot, rotate, desk or scan");
  if (c.frames < 2) throw ConfigError("synthetic sequence: need at least 2 frames");
  // The room's own scenes only: a mesh file's extent is whatever the file holds (an object, a scan).
  if (c.scene.rfind("mesh:", 0) != 0) require_path_inside_room(c.trajectory, sc, c.frames, c.fps, c.seed);
  const bool kinect = resolved_sensor(c) == "kinect";
  const std::unique_ptr<FrameSource> source =
      kinect ? std::unique_ptr<FrameSource>(std::make_unique<KinectFrames>(c, sc))
             : std::unique_ptr<FrameSource>(std::make_unique<BoxRoomFrames>(c, sc));

  const fs::path tmp = fs::path(out_dir).string() + ".tmp." + std::to_string(::getpid());
  fs::remove_all(tmp);
  for (const char* sub : {"rgb", "depth", "landmarks"}) fs::create_directories(tmp / sub);
  std::vector<double> t_depth, t_colour;
  frame_times(c, kinect, t_depth, t_colour);
  stats.render_ms_per_frame = render_frames(c, *source, t_depth, t_colour, tmp);
  write_frame_lists(tmp, description, t_colour, t_depth);
  write_ground_truth_file(c, kinect, t_colour, source->pose_at, source->poses, (tmp / "groundtruth.txt").string());
  write_intrinsics_file(source->K, (tmp / "intrinsics.txt").string());
  write_landmark_files(source->landmarks, tmp);
  write_file_atomic((tmp / "scene.txt").string(), description + "\n");
  if (!replace_folder(tmp, out_dir, description)) {
    stats.reused = true;
    return stats;
  }
  stats.total_s = total.elapsed_ms() / 1000.0;
  return stats;
}

}  // namespace rgbd::synth
