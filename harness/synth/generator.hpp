#pragma once
// Writes a synthetic RGB-D sequence as a TUM folder (rgb/, depth/, rgb.txt, depth.txt, groundtruth.txt)
// plus intrinsics.txt, landmarks.txt, landmarks/L<id>.png and scene.txt, so every reader path is the
// one real data takes. Deterministic from the seed.
#include <cstdint>
#include <string>

#include "harness/core/intrinsics.hpp"
#include "harness/synth/config/sequence_config.hpp"
#include "harness/synth/kinect_model.hpp"
#include "harness/synth/renderer.hpp"
#include "harness/synth/scene.hpp"

namespace rgbd::synth {

/// Ideal 640x480 camera of the synthetic data (no distortion, TUM depth scale 5000).
Intrinsics synthetic_intrinsics();

/// The scene a sequence config renders (room size from the scene name, furniture and posters from the
/// config, all seeded by config.seed); ConfigError on an unknown scene name.
SceneConfig scene_config(const SequenceConfig& config);

struct GenerateStats {
  double render_ms_per_frame = 0;  ///< ray casting + noise, per frame (summed over threads / frames)
  double total_s = 0;
  bool reused = false;
};

/// Generates into `out_dir` (written to a temporary folder, then renamed: never half a dataset).
/// If `out_dir` already holds the same config, does nothing (reused = true).
GenerateStats generate_sequence(const SequenceConfig& config, const std::string& out_dir);

}  // namespace rgbd::synth
