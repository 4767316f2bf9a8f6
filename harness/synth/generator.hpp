#pragma once
// Writes a synthetic RGB-D sequence as a TUM folder (rgb/, depth/, rgb.txt, depth.txt, groundtruth.txt)
// plus intrinsics.txt, landmarks.txt, landmarks/L<id>.png and scene.txt, so every reader path is the
// one real data takes. Deterministic from the seed.
#include <cstdint>
#include <string>

#include "harness/core/intrinsics.hpp"
#include "harness/synth/kinect_model.hpp"
#include "harness/synth/renderer.hpp"
#include "harness/synth/scene.hpp"

namespace rgbd::synth {

struct SequenceConfig {
  std::string scene = "room-7x10";  ///< room-WxL[xH], clutter-WxL[xH] or mesh:FILE (mesh_scene.hpp)
  /// "kinect": Embree ray casting of the scene's mesh with the Kinect v1 model of kinect_model.hpp;
  /// "gaussian": the original analytic box-room renderer with Gaussian axial noise only (renderer.hpp),
  /// room-* scenes only; "auto" (the default): gaussian for room-* (so every config recorded before the
  /// Kinect model means what it meant), kinect for clutter-* and mesh:FILE.
  std::string sensor = "auto";
  KinectSetting kinect;  ///< the Kinect model's options (sensor kinect)
  std::string trajectory = "handheld";  ///< handheld | robot | rotate
  size_t frames = 120;
  double fps = 30.0;
  uint64_t seed = 1;
  double lighting = 1.0;  ///< 1 standard, < 1 low light
  bool noise = true;  ///< false: exact depth and colour (no sensor effects, colour and depth at one instant)
  int boxes = 8;
  int free_boxes = 4;
  int landmarks = 6;
  double landmark_height = 1.6;  ///< m
};

/// The sensor a config renders with: "kinect" or "gaussian" ("auto" resolved as above).
std::string resolved_sensor(const SequenceConfig& config);

/// Ideal 640x480 camera of the synthetic data (no distortion, TUM depth scale 5000).
Intrinsics synthetic_intrinsics();

/// The scene a sequence config renders (room size from the scene name, furniture and posters from the
/// config, all seeded by config.seed); ConfigError on an unknown scene name.
SceneConfig scene_config(const SequenceConfig& config);

/// One line describing the config; a folder whose scene.txt holds the same line is reused.
std::string describe(const SequenceConfig& config);

struct GenerateStats {
  double render_ms_per_frame = 0;  ///< ray casting + noise, per frame (summed over threads / frames)
  double total_s = 0;
  bool reused = false;
};

/// Generates into `out_dir` (written to a temporary folder, then renamed: never half a dataset).
/// If `out_dir` already holds the same config, does nothing (reused = true).
GenerateStats generate_sequence(const SequenceConfig& config, const std::string& out_dir);

}  // namespace rgbd::synth
