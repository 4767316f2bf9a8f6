// rgbd-bench generate: a synthetic RGB-D sequence (TUM layout) with exact ground truth.
#include <iostream>
#include <memory>

#include "harness/cli/command.hpp"
#include "harness/synth/generator.hpp"

namespace rgbd::cli {

Command add_generate(CLI::App& app, Context&) {
  struct Options {
    synth::SequenceConfig sequence;
    std::string out;
    bool no_noise = false;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("generate", "write a synthetic RGB-D sequence (TUM layout) with exact ground truth");
  c->add_option("--output", o->out, "output folder")->required();
  c->add_option("--scene", o->sequence.scene, "room-WxL or room-WxLxH in metres")->capture_default_str();
  c->add_option("--trajectory", o->sequence.trajectory, "handheld | robot | rotate")->capture_default_str();
  c->add_option("--frames", o->sequence.frames, "number of frames")->capture_default_str();
  c->add_option("--seed", o->sequence.seed, "random seed")->capture_default_str();
  c->add_option("--lighting", o->sequence.lighting, "1 = standard light, e.g. 0.35 = low light")->capture_default_str();
  c->add_option("--landmarks", o->sequence.landmarks, "poster landmarks on the walls")->capture_default_str();
  c->add_option("--landmark-height", o->sequence.landmark_height, "poster centres above the floor (m)")->capture_default_str();
  c->add_flag("--no-noise", o->no_noise, "exact depth and colour (no Kinect noise model)");
  return {c, [o] {
            o->sequence.noise = !o->no_noise;
            const auto st = synth::generate_sequence(o->sequence, o->out);
            std::cout << (st.reused ? "up to date: " : "wrote ") << o->out << " (" << o->sequence.frames << " frames";
            if (!st.reused) std::cout << ", rendering " << st.render_ms_per_frame << " ms/frame, " << st.total_s << " s total";
            std::cout << ")\n";
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
