// rgbd-bench generate: a synthetic RGB-D sequence (TUM layout) with exact ground truth.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli/command.hpp"
#include "harness/core/error.hpp"
#include "harness/synth/generator.hpp"

namespace rgbd::cli {

Command add_generate(CLI::App& app, Context&) {
  struct Options {
    synth::SequenceConfig sequence;
    std::string out;
    bool no_noise = false;
    std::vector<std::string> kinect;
  };
  auto o = std::make_shared<Options>();
  // The embedded default: a hand-held walk around an office desk in a furnished room (fr1/desk's motion and
  // viewing distance, camera_paths.hpp) through the Kinect model.
  o->sequence.scene = "desk-7x10";
  o->sequence.trajectory = "scan";
  auto* c = app.add_subcommand("generate", "write a synthetic RGB-D sequence (TUM layout) with exact ground truth");
  c->add_option("--output", o->out, "output folder")->required();
  c->add_option("--scene", o->sequence.scene,
                "room-WxL[xH] (box room), clutter-WxL[xH] (furnished room), desk-WxL[xH] (furnished room with an "
                "office desk) in metres, or mesh:FILE (PLY, OBJ, ...)")
      ->capture_default_str();
  c->add_option("--sensor", o->sequence.sensor,
                "auto (gaussian for room-*, else kinect) | kinect (ray-traced, Kinect v1 model) | gaussian (original "
                "box-room renderer)")
      ->capture_default_str();
  c->add_option("--kinect", o->kinect, "a Kinect model option NAME=VALUE (harness/synth/kinect_model.hpp), repeatable");
  c->add_option("--trajectory", o->sequence.trajectory,
                "handheld | robot | rotate | desk | scan (harness/synth/camera_paths.hpp)")
      ->capture_default_str();
  c->add_option("--frames", o->sequence.frames, "number of frames")->capture_default_str();
  c->add_option("--seed", o->sequence.seed, "random seed")->capture_default_str();
  c->add_option("--lighting", o->sequence.lighting, "1 = standard light, e.g. 0.35 = low light")->capture_default_str();
  c->add_option("--landmarks", o->sequence.landmarks, "poster landmarks on the walls")->capture_default_str();
  c->add_option("--boxes", o->sequence.boxes, "furniture boxes against the walls")->capture_default_str();
  c->add_option("--free-boxes", o->sequence.free_boxes, "free-standing furniture boxes")->capture_default_str();
  c->add_option("--landmark-height", o->sequence.landmark_height, "poster centres above the floor (m)")
      ->capture_default_str();
  c->add_flag("--no-noise", o->no_noise, "exact depth and colour (no Kinect noise model)");
  return {c, [o] {
            o->sequence.noise = !o->no_noise;
            for (const std::string& kv : o->kinect) {
              const auto eq = kv.find('=');
              if (eq == std::string::npos) throw ConfigError("--kinect " + kv + ": expected NAME=VALUE");
              synth::set_kinect_option(o->sequence.kinect, kv.substr(0, eq), kv.substr(eq + 1));
            }
            const auto st = synth::generate_sequence(o->sequence, o->out);
            std::cout << (st.reused ? "up to date: " : "wrote ") << o->out << " (" << o->sequence.frames << " frames";
            if (!st.reused)
              std::cout << ", rendering " << st.render_ms_per_frame << " ms/frame, " << st.total_s << " s total";
            std::cout << ")\n";
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
