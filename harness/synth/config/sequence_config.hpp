#pragma once
// A synthetic sequence as data: the generator's settings (harness/synth/generator.hpp renders them), the
// line that describes them and the folder that line names. An experiment file describes its synthetic
// datasets with these, and the runner calls the generator.
#include <cstdint>
#include <string>

#include "harness/synth/config/kinect_setting.hpp"

namespace rgbd::synth {

struct SequenceConfig {
  std::string scene = "room-7x10";  ///< room-WxL[xH], clutter-WxL[xH] or mesh:FILE (mesh_scene.hpp)
  /// "kinect": Embree ray casting of the scene's mesh with the Kinect v1 model of kinect_model.hpp;
  /// "gaussian": the original analytic box-room renderer with Gaussian axial noise only (renderer.hpp),
  /// room-* scenes only; "auto" (the default): gaussian for room-* (so every config recorded before the
  /// Kinect model means what it meant), kinect for clutter-* and mesh:FILE.
  std::string sensor = "auto";
  KinectSetting kinect;                 ///< the Kinect model's options (sensor kinect)
  std::string trajectory = "handheld";  ///< handheld | robot | rotate
  size_t frames = 120;
  double fps = 30.0;
  uint64_t seed = 1;
  double lighting = 1.0;  ///< 1 standard, < 1 low light
  bool noise = true;      ///< false: exact depth and colour (no sensor effects, colour and depth at one instant)
  int boxes = 8;
  int free_boxes = 4;
  int landmarks = 6;
  double landmark_height = 1.6;  ///< m
  /// Renders frames 0, k, 2k, ... only; the lists still name every frame of the path, and a frame left out
  /// has no image. For an experiment that reads every k-th frame (paper 000's stride 5): the frames it reads
  /// are the ones a full render gives, bit for bit, at 1/k of the cost. Part of the description, so such a
  /// folder is never taken for a full one.
  size_t render_every = 1;
};

/// The sensor a config renders with: "kinect" or "gaussian" ("auto" resolved as above).
std::string resolved_sensor(const SequenceConfig& config);

/// One line describing the config; a folder whose scene.txt holds the same line is reused.
std::string describe(const SequenceConfig& config);

/// The folder name of a generated sequence: describe() with every character other than letters, digits,
/// '.' and '-' as '_', so that datasets sharing a sequence (different frame ranges of it) generate it once.
std::string synthetic_folder_name(const SequenceConfig& config);

}  // namespace rgbd::synth
