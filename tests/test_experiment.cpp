// Experiment config parsing: datasets, methods, threads, and clear errors for anything unknown.
#include <filesystem>

#include <gtest/gtest.h>

#include "harness/core/error.hpp"
#include "harness/results/experiment.hpp"
#include "harness/results/splits.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {
std::string config_error(const std::string& yaml) {
  try {
    parse_experiment(yaml, "test.yaml", "/data", "/synth");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Experiment, ParsesEverySection) {
  const Experiment ex = parse_experiment(R"(
name: demo
seed: 7
threads: [1, 2]
repeats: 3
success: {max_trans_cm: 3, max_rot_deg: 1.5}
allocator: {trim_threshold: 1000000, mmap_threshold: 2000000}
datasets:
  - data: tum_fr1_xyz
    stride: 5
    frames: "10:100"
  - name: synth
    synthetic: {scene: room-7x10, trajectory: rotate, frames: 30, seed: 4, lighting: 0.35, noise: false}
  - path: ./my_recording
    intrinsics: fr3
methods:
  - method: sift_projection
  - method: sift_projection
    label: sift_projection_rigid
    params: {estimator: rigid, delta: 90}
)",
                                         "demo.yaml", "/data", "/synth");
  EXPECT_EQ(ex.name, "demo");
  EXPECT_EQ(ex.seed, 7u);
  EXPECT_EQ(ex.threads, (std::vector<int>{1, 2}));
  EXPECT_EQ(ex.repeats, 3);
  EXPECT_DOUBLE_EQ(ex.success.max_trans_cm, 3.0);
  EXPECT_EQ(*ex.allocator.mmap_threshold, 2000000);
  ASSERT_EQ(ex.datasets.size(), 3u);
  EXPECT_EQ(ex.datasets[0].path, "/data/tum_fr1_xyz");
  EXPECT_EQ(ex.datasets[0].name, "tum_fr1_xyz");
  EXPECT_EQ(ex.datasets[0].options.stride, 5u);
  EXPECT_EQ(ex.datasets[0].options.first, 10u);
  EXPECT_EQ(ex.datasets[0].options.last, 100u);
  ASSERT_TRUE(ex.datasets[1].synthetic);
  EXPECT_EQ(ex.datasets[1].synthetic->trajectory, "rotate");
  EXPECT_FALSE(ex.datasets[1].synthetic->noise);
  EXPECT_EQ(ex.datasets[1].path.rfind("/synth/scene_room-7x10_trajectory_rotate_frames_30", 0), 0u)
      << ex.datasets[1].path;
  EXPECT_EQ(ex.datasets[2].options.intrinsics->name, "fr3");
  ASSERT_EQ(ex.methods.size(), 2u);
  EXPECT_EQ(ex.methods[1].label, "sift_projection_rigid");
  EXPECT_EQ(ex.methods[1].params.at("delta"), "90");
}

TEST(Experiment, UnknownKeysNameWhereAndWhatIsAccepted) {
  std::string msg = config_error("name: x\nthread: 2\ndatasets: [{data: a}]\nmethods: [{method: m}]\n");
  EXPECT_NE(msg.find("test.yaml: unknown key 'thread'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("accepted:"), std::string::npos) << msg;
  msg = config_error("datasets: [{data: a, strid: 2}]\nmethods: [{method: m}]\n");
  EXPECT_NE(msg.find("test.yaml.datasets[0]: unknown key 'strid'"), std::string::npos) << msg;
  msg = config_error("datasets: [{synthetic: {scene: room-7x10, frame: 3}}]\nmethods: [{method: m}]\n");
  EXPECT_NE(msg.find("datasets[0].synthetic: unknown key 'frame'"), std::string::npos) << msg;
  msg = config_error("datasets: [{data: a}]\nmethods: [{method: m, param: {}}]\n");
  EXPECT_NE(msg.find("methods[0]: unknown key 'param'"), std::string::npos) << msg;
}

TEST(Experiment, InvalidValuesAreErrors) {
  EXPECT_NE(config_error("datasets: [{data: a, path: b}]\nmethods: [{method: m}]\n").find("exactly one"),
            std::string::npos);
  EXPECT_NE(config_error("datasets: [{data: a, frames: '9:3'}]\nmethods: [{method: m}]\n").find("empty"),
            std::string::npos);
  EXPECT_NE(config_error("datasets: [{data: a, intrinsics: fr7}]\nmethods: [{method: m}]\n").find("unknown intrinsics"),
            std::string::npos);
  EXPECT_NE(config_error("datasets: [{data: a}]\nmethods: [{method: m}, {method: m}]\n").find("labelled 'm'"),
            std::string::npos);
  EXPECT_NE(config_error("threads: [0]\ndatasets: [{data: a}]\nmethods: [{method: m}]\n").find(">= 1"),
            std::string::npos);
  EXPECT_NE(config_error("datasets: []\nmethods: [{method: m}]\n").find("non-empty"), std::string::npos);
  EXPECT_NE(config_error("seed: [1\n").find("not valid YAML"), std::string::npos);
  EXPECT_NE(
      config_error("seed: abc\ndatasets: [{data: a}]\nmethods: [{method: m}]\n").find("'seed' has the wrong type"),
      std::string::npos);
}

TEST(Experiment, ASweepExpandsIntoOneEntryPerValue) {
  const Experiment ex = parse_experiment(R"(
datasets: [{data: a}]
methods:
  - method: sift_projection
  - method: sift_projection
    label: "sift_projection[rigid]"
    params: {estimator: rigid}
    sweep: {parameter: delta, values: [30, 1e-05]}
)",
                                         "sweep.yaml", "/data", "/synth");
  ASSERT_EQ(ex.methods.size(), 3u);
  EXPECT_TRUE(ex.methods[0].sweep.parameter.empty());
  EXPECT_EQ(ex.methods[1].label, "sift_projection[rigid]@delta=30");
  EXPECT_EQ(ex.methods[2].label, "sift_projection[rigid]@delta=1e-05");  // the value as written
  for (size_t i : {1u, 2u}) {
    EXPECT_EQ(ex.methods[i].key, "sift_projection");
    EXPECT_EQ(ex.methods[i].params.at("estimator"), "rigid");
    EXPECT_EQ(ex.methods[i].params.at("delta"), ex.methods[i].sweep.value);
    EXPECT_EQ(ex.methods[i].sweep.of, "sift_projection[rigid]");
    EXPECT_EQ(ex.methods[i].sweep.parameter, "delta");
  }
  EXPECT_EQ(ex.methods[1].sweep.value, "30");
}

TEST(Experiment, AMalformedSweepIsAConfigError) {
  const std::string head = "datasets: [{data: a}]\nmethods:\n  - {method: m, ";
  EXPECT_NE(config_error(head + "params: {d: 1}, sweep: {parameter: d, values: [1, 2]}}\n").find("also set in params"),
            std::string::npos);
  EXPECT_NE(config_error(head + "sweep: {parameter: d, values: []}}\n").find("non-empty list"), std::string::npos);
  EXPECT_NE(config_error(head + "sweep: {values: [1]}}\n").find("'parameter'"), std::string::npos);
  EXPECT_NE(config_error(head + "sweep: {parameter: d, values: [[1]]}}\n").find("expected scalars"), std::string::npos);
  EXPECT_NE(config_error(head + "sweep: {parameter: d, value: [1]}}\n").find("unknown key 'value'"), std::string::npos);
  EXPECT_NE(config_error(head + "sweep: [d]}\n").find("methods[0].sweep: expected"), std::string::npos);
  // Two sweeps of one label that share a value expand to the same label.
  EXPECT_NE(config_error(head + "sweep: {parameter: d, values: [1, 1]}}\n").find("labelled 'm@d=1'"),
            std::string::npos);
}

// Found by fuzz/fuzz_experiment.cpp: a mapping key that is not a plain word (a list or a map) escaped as
// yaml-cpp's bad-conversion exception and terminated rgbd-bench; it is a ConfigError naming the file.
TEST(Experiment, NonScalarKeysAreConfigErrors) {
  for (const char* yaml : {"? [seed, threads]\n: 1\n", "name: x\ndatasets:\n  - {[a]: 1}\n", "? {a: 1}\n: 2\n"}) {
    try {
      rgbd::parse_experiment(yaml, "fuzzed.yaml", "", "");
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const rgbd::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("fuzzed.yaml"), std::string::npos) << e.what();
    }
  }
}

namespace rgbd {
namespace {

TEST(Experiment, AProfileKeepsWhatItNames) {
  const std::string yaml = R"(
name: q
threads: [1, 2]
repeats: 3
profiles:
  quick: {repeats: 1, threads: [2], datasets: [b], methods: [second], max_frames: 4}
datasets:
  - {name: a, data: tum_fr1_xyz}
  - {name: b, data: tum_fr1_xyz, stride: 5, frames: "10:"}
methods:
  - {method: sift_projection, label: first}
  - {method: sift_projection, label: second}
)";
  Experiment ex = parse_experiment(yaml, "q.yaml", "/data", "/synth");
  EXPECT_EQ(ex.datasets.size(), 2u);  // parsing alone changes nothing
  EXPECT_THROW(apply_profile(ex, "other"), ConfigError);
  apply_profile(ex, "quick");
  ASSERT_EQ(ex.datasets.size(), 1u);
  EXPECT_EQ(ex.datasets[0].name, "b");
  EXPECT_EQ(ex.datasets[0].options.first, 10u);
  EXPECT_EQ(ex.datasets[0].options.last, 30u);  // 4 frames at stride 5 from frame 10
  ASSERT_EQ(ex.methods.size(), 1u);
  EXPECT_EQ(ex.methods[0].label, "second");
  EXPECT_EQ(ex.repeats, 1);
  EXPECT_EQ(ex.threads, std::vector<int>{2});

  Experiment none =
      parse_experiment("name: n\ndatasets: [{name: a, data: x}]\nmethods: [{method: m}]\n", "n.yaml", "", "");
  EXPECT_THROW(apply_profile(none, "quick"), ConfigError);
  Experiment wrong = parse_experiment(
      "name: w\nprofiles: {quick: {datasets: [zz]}}\ndatasets: [{name: a, data: x}]\nmethods: [{method: m}]\n",
      "w.yaml", "", "");
  try {
    apply_profile(wrong, "quick");
    FAIL() << "an unknown dataset in a profile must be an error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no dataset named 'zz'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rgbd

// The tuning protocol's splits: a dataset that shares any frame or seed with the tune split is "tune",
// one that shares frames with both a tune and a test entry is "mixed", one wholly inside a test entry is
// "test", anything else unlisted.
TEST(Splits, DatasetsAreClassifiedByFramesAndSeeds) {
  const Experiment ex = parse_experiment(R"(
datasets:
  - {name: whole, data: tum_fr1_xyz}
  - {name: first_half, data: tum_fr1_xyz, frames: "0:120", stride: 5}
  - {name: second_half, data: tum_fr1_xyz, frames: "120:240"}
  - {name: straddles, data: tum_fr1_xyz, frames: "100:200"}
  - {name: desk, data: tum_fr1_desk_9frames}
  - {name: other, data: somewhere_else}
  - {name: synth_tune, synthetic: {scene: room-4x5, seed: 3}}
  - {name: synth_test, synthetic: {scene: room-6x8, seed: 104}}
  - {name: synth_other, synthetic: {scene: room-6x8, seed: 21}}
methods: [{method: m}]
)",
                                         "splits.yaml", "/data", "/synth");
  Splits s;
  s.tune = {{"tum_fr1_xyz", 0, 120, std::nullopt}, {"", 0, size_t(-1), std::make_pair(uint64_t(1), uint64_t(10))}};
  s.test = {{"tum_fr1_xyz", 120, 240, std::nullopt},
            {"tum_fr1_desk_9frames", 0, size_t(-1), std::nullopt},
            {"", 0, size_t(-1), std::make_pair(uint64_t(100), uint64_t(110))}};
  const std::vector<std::string> expected = {"mixed", "tune", "test", "mixed", "test", "", "tune", "test", ""};
  ASSERT_EQ(ex.datasets.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(dataset_split(ex.datasets[i], s), expected[i]) << ex.datasets[i].name;
  // The project's own file parses and splits the same datasets the same way.
  const Splits project = load_splits(std::string(RGBD_BENCH_SOURCE_DIR) + "/experiments/splits.yaml");
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(dataset_split(ex.datasets[i], project), expected[i]) << "project splits: " << ex.datasets[i].name;
}

// A unit is a synthetic seed or a recording: two folders cut from one recording are one unit, by the
// splits' `recording:`, and a unit is on the test split when a test entry holds it.
TEST(Splits, ChunksOfOneRecordingAreOneUnit) {
  const Experiment ex = parse_experiment(R"(
datasets:
  - {name: a, data: tum_fr1_xyz, frames: "120:240"}
  - {name: b, data: tum_fr1_xyz_240_339}
  - {name: c, data: tum_fr3_cabinet_keyframes}
  - {name: d, synthetic: {scene: room-4x5, seed: 105}}
  - {name: e, data: somewhere/else}
methods: [{method: m}]
)",
                                         "units.yaml", "/data", "/synth");
  Splits s;
  s.tune = {{"tum_fr1_xyz", 0, 120, std::nullopt, "fr1_xyz"}};
  s.test = {{"tum_fr1_xyz", 120, 240, std::nullopt, "fr1_xyz"},
            {"tum_fr1_xyz_240_339", 0, size_t(-1), std::nullopt, "fr1_xyz"},
            {"tum_fr3_cabinet_keyframes", 0, size_t(-1), std::nullopt, ""},
            {"", 0, size_t(-1), std::make_pair(uint64_t(100), uint64_t(110))}};
  const std::vector<std::string> units = {"recording:fr1_xyz", "recording:fr1_xyz",
                                          "recording:tum_fr3_cabinet_keyframes", "synthetic:105", "recording:else"};
  for (size_t i = 0; i < units.size(); ++i) EXPECT_EQ(dataset_unit(ex.datasets[i], s), units[i]) << ex.datasets[i].name;
  EXPECT_TRUE(unit_on_test_split("recording:fr1_xyz", s));
  EXPECT_TRUE(unit_on_test_split("synthetic:109", s));
  EXPECT_FALSE(unit_on_test_split("synthetic:110", s));
  EXPECT_FALSE(unit_on_test_split("synthetic:5", s));
  EXPECT_FALSE(unit_on_test_split("recording:else", s));
  EXPECT_STREQ(split_mark("mixed"), "\u2021");
  EXPECT_STREQ(split_mark("test"), "");
}

TEST(Experiment, ALongSyntheticDescriptionGetsAShortUniqueFolder) {
  // Many Kinect options make a description longer than a file name may be: the folder keeps its first 160
  // characters and a hash of the whole, distinct for distinct configs; a short description is unchanged.
  const std::string many =
      "distortion: true, rolling_shutter: true, groundtruth_offset_s: -0.03, groundtruth_rate_hz: 100, "
      "ir_offset_m: 0.025, registration_dx_px: -4, registration_dy_px: 4, depth_rolling_shutter: true, "
      "depth_scale_error: 0.003, depth_radial_error: 0.01, correlated_noise_fraction: 0.8";
  auto folder = [](const std::string& kinect) {
    const Experiment ex = parse_experiment(
        "datasets:\n  - synthetic: {scene: desk-7x6.5, sensor: kinect, trajectory: desk, "
        "frames: 20, kinect: {" +
            kinect + "}}\nmethods: [{method: m}]\n",
        "long.yaml", "/data", "/synth");
    return std::filesystem::path(ex.datasets.at(0).path).filename().string();
  };
  const std::string a = folder(many), b = folder(many + ", noise_correlation_px: 3"),
                    plain = folder("distortion: true");
  EXPECT_LE(a.size(), 200u);
  EXPECT_EQ(a.size(), 177u);
  EXPECT_NE(a, b);
  EXPECT_EQ(a.substr(0, 160), b.substr(0, 160));
  EXPECT_NE(plain.find("_distortion_true_generator_"), std::string::npos);
  EXPECT_LT(plain.size(), 160u);
}

// synthetic.render_every k renders every k-th frame only: a dataset that would read another frame is refused
// when the file is read, and the folder's name says what it holds, so a full render is never taken for it.
TEST(Experiment, RenderEveryIsRefusedWhereTheDatasetReadsAFrameItLeavesOut) {
  const auto yaml = [](const std::string& dataset) {
    return "datasets:\n  - {synthetic: {scene: room-4x5, frames: 40, render_every: 5}, " + dataset +
           "}\nmethods: [{method: m}]\n";
  };
  EXPECT_NE(config_error(yaml("stride: 2")).find("render_every 5 leaves unrendered"), std::string::npos);
  EXPECT_NE(config_error(yaml("stride: 5, frames: '3:40'")).find("multiples of 5"), std::string::npos);
  EXPECT_NE(config_error(yaml("stride: 1")).find("leaves unrendered"), std::string::npos);
  EXPECT_NE(config_error("datasets: [{synthetic: {render_every: 0}}]\nmethods: [{method: m}]\n").find(">= 1"),
            std::string::npos);
  EXPECT_EQ(config_error(yaml("stride: 10, frames: '5:40'")).find("leaves unrendered"), std::string::npos);  // 5 | 5
  const Experiment ex = parse_experiment(yaml("stride: 5, frames: '10:40'"), "r.yaml", "/data", "/synth");
  const Experiment full =
      parse_experiment("datasets: [{synthetic: {scene: room-4x5, frames: 40}, stride: 5}]\nmethods: [{method: m}]\n",
                       "f.yaml", "/data", "/synth");
  EXPECT_EQ(ex.datasets.at(0).synthetic->render_every, 5u);
  EXPECT_NE(ex.datasets.at(0).path, full.datasets.at(0).path);
  EXPECT_NE(ex.datasets.at(0).path.find("_render_every_5_"), std::string::npos) << "the folder names the rendering";
  EXPECT_EQ(full.datasets.at(0).path.find("render_every"), std::string::npos);
}

// `run --method` builds its experiment in memory; the YAML it records as config.yaml is the same experiment.
TEST(Experiment, ASingleRunIsBuiltInMemoryAndRecordsItselfAsYaml) {
  const Experiment ex = single_run_experiment(
      {"exec:python3 my method.py", "/data/tum_fr1_xyz", "10:40", {"voxel=0.05", "mode=fast"}, 2, 7});
  EXPECT_EQ(ex.name, "method_adhoc");
  EXPECT_EQ(ex.seed, 7u);
  ASSERT_EQ(ex.datasets.size(), 1u);
  EXPECT_EQ(ex.datasets[0].name, "tum_fr1_xyz");
  EXPECT_EQ(ex.datasets[0].options.first, 10u);
  EXPECT_EQ(ex.datasets[0].options.last, 40u);
  ASSERT_EQ(ex.methods.size(), 1u);
  EXPECT_EQ(ex.methods[0].params.at("voxel"), "0.05");
  const Experiment back = parse_experiment(ex.source_text, "config.yaml", "", "");
  EXPECT_EQ(back.name, ex.name);
  EXPECT_EQ(back.seed, ex.seed);
  EXPECT_EQ(back.datasets[0].path, ex.datasets[0].path);
  EXPECT_EQ(back.datasets[0].options.stride, 2u);
  EXPECT_EQ(back.datasets[0].options.first, 10u);
  EXPECT_EQ(back.methods[0].key, ex.methods[0].key);
  EXPECT_EQ(back.methods[0].label, ex.methods[0].label);
  EXPECT_EQ(back.methods[0].params, ex.methods[0].params);
  EXPECT_NE(test::config_error_message([] {
              single_run_experiment({"micp", "/d", "", {"voxel"}, 1, 1});
            }).find("--param 'voxel': expected NAME=VALUE"),
            std::string::npos);
}
