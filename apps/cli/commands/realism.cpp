// rgbd-bench realism: a synthetic sequence against a real one on the same statistics.
#include <iostream>
#include <memory>

#include "apps/analysis/realism.hpp"
#include "apps/cli/command.hpp"
#include "harness/results/experiment.hpp"

namespace rgbd::cli {

Command add_realism(CLI::App& app, Context&) {
  struct Options {
    std::string synthetic, real, synthetic_frames, real_frames, out = ".";
    RealismSetting setting;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand(
      "realism",
      "compare a synthetic sequence with a real one (depth, images, keypoints, method rankings): realism.md");
  c->add_option("synthetic", o->synthetic, "synthetic sequence folder (rgbd-bench generate)")->required();
  c->add_option("real", o->real, "real sequence folder (TUM layout)")->required();
  c->add_option("--synthetic-frames", o->synthetic_frames, "frame range A:B of the synthetic sequence");
  c->add_option("--real-frames", o->real_frames,
                "frame range A:B of the real sequence (e.g. 120:240, fr1/xyz's test half)");
  c->add_option("--samples", o->setting.sample_frames, "frames measured per sequence, spread evenly")
      ->capture_default_str();
  c->add_option("--runs", o->setting.runs_dir, "results folder that ran the same methods on both (for the rankings)");
  // Names: one dataset, a comma-separated list, or a prefix ending in '*' (a sequence at each stride-5 offset,
  // as experiments/realism.yaml runs it); a method is ranked by its mean over them.
  c->add_option("--synthetic-name", o->setting.synthetic_name,
                "the synthetic dataset's name in --runs (a list A,B or a prefix P*: the mean over them)")
      ->default_str("synthetic_kinect*");
  c->add_option("--real-name", o->setting.real_name, "the real dataset's name in --runs (a list A,B or a prefix P*)")
      ->default_str("fr1_xyz_test_stride5*");
  c->add_option("--reference-name", o->setting.reference_name,
                "a second real dataset in --runs (other frames of the same recording; a list or prefix P*): how far "
                "two real rankings agree");
  c->add_option("--output", o->out, "folder for realism.md")->capture_default_str();
  return {c, [o] {
            if (o->setting.synthetic_name.empty()) o->setting.synthetic_name = "synthetic_kinect*";
            if (o->setting.real_name.empty()) o->setting.real_name = "fr1_xyz_test_stride5*";
            DatasetOptions so, ro;
            if (!o->synthetic_frames.empty()) parse_frame_range(o->synthetic_frames, so);
            if (!o->real_frames.empty()) parse_frame_range(o->real_frames, ro);
            const Sequence syn = open_dataset(o->synthetic, so), real = open_dataset(o->real, ro);
            realism_report(syn, real, o->setting, o->out);
            std::cout << "wrote " << o->out << "/realism.md\n";
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
