// sift_fpfh_icp (paper 000): its block chain recovers a known transform, results do not depend on the
// thread count, and degenerate input (no keypoints, a single plane) fails the pair with a reason.
#include <gtest/gtest.h>

#include "algorithms/blocks/features/fpfh.hpp"
#include "algorithms/blocks/features/normals.hpp"
#include "algorithms/blocks/features/sift3d.hpp"
#include "algorithms/blocks/filters/voxel_grid.hpp"
#include "algorithms/blocks/matching/nearest_neighbour.hpp"
#include "algorithms/blocks/refine/icp_point_to_point.hpp"
#include "algorithms/blocks/robust/ransac.hpp"
#include "algorithms/methods.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/registry/registry.hpp"
#include "harness/runner/runner.hpp"
#include "harness/synth/camera_paths.hpp"
#include "harness/synth/renderer.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {
RgbdFrame render(const synth::SceneConfig& sc, const Pose& T, bool noise = false) {
  const synth::Scene scene = synth::build_scene(sc);
  synth::RenderOptions opt;
  opt.noise = noise;
  RgbdFrame f;
  synth::render_view(scene, synth::synthetic_intrinsics(), T, opt, 1, f.bgr, f.depth);
  return f;
}
std::unique_ptr<RegistrationMethod> method(const std::map<std::string, std::string>& p = {}) {
  Registry r;
  register_builtin_methods(r);
  return r.create("sift_fpfh_icp", p);
}
}  // namespace

TEST(SiftFpfhIcp, BlockChainRecoversAKnownTransformOfACloud) {
  synth::SceneConfig sc;
  sc.width = 4;
  sc.length = 5;
  sc.seed = 3;
  const RgbdFrame f = render(sc, synth::look_along({2.0, 2.5, 1.4}, {0.6, 1, -0.25}));
  const auto target = blocks::voxel_downsample(blocks::rgbd_to_cloud(f, synth::synthetic_intrinsics(), 4, 4.0), 0.03);
  Pose truth = Pose::Identity();  // target = truth * source
  truth.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.1, 1, 0.2).normalized()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(0.04, -0.02, 0.03);
  blocks::ColorCloud::Ptr source(new blocks::ColorCloud(*target));
  for (auto& p : *source) p.getVector3fMap() = (truth.inverse() * p.getVector3fMap().cast<double>()).cast<float>();

  auto features = [](const blocks::ColorCloud::Ptr& c, blocks::ColorCloud::Ptr& kp) {
    const auto normals = blocks::estimate_normals(c, 0.05);
    kp = blocks::Sift3D{{0.03, 3, 4, 0.25}}.detect(c);
    return blocks::compute_fpfh(kp, c, normals, 0.10);
  };
  blocks::ColorCloud::Ptr ks, kt;
  const auto ds = features(source, ks), dt = features(target, kt);
  ASSERT_GT(ks->size(), 20u);
  const auto corr = blocks::match_fpfh(*ds, *dt, false);
  std::vector<Eigen::Vector3d> src, dst;
  for (const auto& c : corr) {
    src.push_back((*ks)[c.source].getVector3fMap().cast<double>());
    dst.push_back((*kt)[c.target].getVector3fMap().cast<double>());
  }
  const auto guess = blocks::RansacRigid{{0.05, 1000, 0.999}}.estimate(src, dst, 7);
  ASSERT_TRUE(guess.ok);
  blocks::IcpPointToPoint icp;
  icp.setting.max_iterations = 50;
  const auto r =
      icp.align(blocks::IcpCloud(blocks::xyz_of(*source)), blocks::IcpCloud(blocks::xyz_of(*target)), guess.transform);
  EXPECT_LT((r.transform.translation() - truth.translation()).norm(), 0.001);
  EXPECT_LT(rotation_angle(r.transform.inverse() * truth) * 180 / M_PI, 0.1);
}

TEST(SiftFpfhIcp, SameResultsForOneAndTwoThreads) {
  // Real frames (on the synthetic rooms' flat walls FPFH finds few distinctive matches; see the note in
  // experiments/paper000_table1.yaml): every 5th of the first 40.
  REQUIRE_SHARED_DATASET(dir, "tum_fr1_xyz");
  DatasetOptions o;
  o.stride = 5;
  o.last = 40;
  const Sequence seq = open_dataset(dir, o);
  const auto m = method();
  RunOptions one, two;
  two.threads = 2;
  const CellResult a = run_cell(*m, seq, one), b = run_cell(*m, seq, two);
  EXPECT_EQ(format_tum_trajectory(a.trajectory), format_tum_trajectory(b.trajectory));
  ASSERT_EQ(a.pairs.size(), 7u);
  size_t ok = 0;
  for (size_t k = 0; k < a.pairs.size(); ++k) {
    EXPECT_EQ(a.pairs[k].result.inliers, b.pairs[k].result.inliers);
    ok += a.pairs[k].result.ok;
  }
  EXPECT_GE(ok, 6u);
}

TEST(SiftFpfhIcp, NoKeypointsAndASinglePlaneFailWithAReason) {
  const auto m = method();
  const Intrinsics K = synth::synthetic_intrinsics();
  StageTimes t;
  synth::SceneConfig wall;
  wall.width = 4;
  wall.length = 5;
  wall.boxes = 0;
  wall.free_boxes = 0;
  wall.landmarks = 0;
  // Facing the x = 0 wall straight on from 1.5 m: only the wall is in view.
  const RgbdFrame a = render(wall, synth::look_along({1.5, 2.5, 1.6}, {-1, 0, 0}));
  const RgbdFrame b = render(wall, synth::look_along({1.5, 2.55, 1.6}, {-1, 0, 0}));
  const auto pa = m->prepare(a, K, t), pb = m->prepare(b, K, t);
  PairResult r = m->register_pair(*pa, *pb, PairContext{0, 1, 1, &K});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure.find("single plane"), std::string::npos) << r.failure;

  // A textureless room: geometry but uniform intensity, so 3D SIFT finds no keypoints.
  RgbdFrame flat = render(synth::SceneConfig{}, synth::look_along({3.5, 5, 1.4}, {1, 1, -0.3}));
  flat.bgr.setTo(cv::Scalar(128, 128, 128));
  const auto pf = m->prepare(flat, K, t);
  EXPECT_EQ(pf->keypoints, 0u);
  r = m->register_pair(*pf, *pf, PairContext{0, 1, 1, &K});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure.find("only 0 correspondences"), std::string::npos) << r.failure;
}

TEST(SiftFpfhIcp, TheIdentityGuessRunsIcpAloneWithoutMatching) {
  // Sec. VII's comparison (ransac_guess_helps): initial_guess identity skips modules 5's matching and
  // RANSAC and starts ICP at the identity; under a 2 cm motion ICP alone still finds it.
  synth::SceneConfig sc;
  sc.width = 4;
  sc.length = 5;
  sc.seed = 3;
  const Pose a = synth::look_along({2.0, 2.5, 1.4}, {0.6, 1, -0.25});
  Pose b = a;
  b.translation() += Eigen::Vector3d(0.02, 0.0, -0.01);
  const auto m = method({{"initial_guess", "identity"}});
  const Intrinsics K = synth::synthetic_intrinsics();
  StageTimes t;
  const auto pa = m->prepare(render(sc, a), K, t), pb = m->prepare(render(sc, b), K, t);
  const PairResult r = m->register_pair(*pa, *pb, PairContext{0, 1, 1, &K});
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(r.matches, 0);
  for (const auto& [stage, ms] : r.times.ms) EXPECT_TRUE(stage != "match" && stage != "ransac") << stage;
  for (const auto& [stage, ms] : t.ms) EXPECT_TRUE(stage != "sift3d" && stage != "fpfh") << stage;  // nor keypoints
  EXPECT_EQ(pa->keypoints, 0u);
  const Pose truth = a.inverse() * b;  // target a, source b: p_a = truth * p_b
  EXPECT_LT((r.T_target_source.translation() - truth.translation()).norm(), 0.01);
}

TEST(SiftFpfhIcp, TumFr1XyzEveryFifthFrameUnderFiveCentimetres) {
  REQUIRE_SHARED_DATASET(dir, "tum_fr1_xyz");
  DatasetOptions o;
  o.stride = 5;
  const Sequence seq = open_dataset(dir, o);
  RunOptions opt;
  opt.threads = 2;
  const CellResult r = run_cell(*method(), seq, opt);
  ASSERT_TRUE(r.ate) << r.metrics_note;
  std::cout << "fr1/xyz every 5th frame (" << seq.frames.size() << "): ATE RMSE " << r.ate->error.rmse * 100
            << " cm, RPE/frame trans mean " << r.rpe_frame->trans.mean * 100 << " cm, " << r.total_s << " s\n";
  EXPECT_EQ(seq.frames.size(), 47u);
  EXPECT_LT(r.ate->error.rmse, 0.05);
}
