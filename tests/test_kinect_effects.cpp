// The effects of the synthetic Kinect's depth path and ground truth, each against its known answer:
// correlated noise has its set correlation length, a point seen by the IR camera lands where the
// baseline says, a depth distortion and the IR camera's rolling shutter move depth by their formulas, and
// a planted motion-capture calibration error moves the RPE and the ATE by the expected amounts.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "harness/io/trajectory_io.hpp"
#include "harness/metrics/ate.hpp"
#include "harness/metrics/rpe.hpp"
#include "harness/synth/depth_effects.hpp"
#include "harness/synth/generator.hpp"
#include "harness/synth/groundtruth_error.hpp"
#include "harness/synth/kinect_renderer.hpp"
#include "harness/synth/mesh_scene.hpp"

using namespace rgbd;
using namespace rgbd::synth;

namespace {

/// Every random effect off, no projector shadow: only the geometry under test is left.
KinectSetting geometry_only() {
  KinectSetting s;
  s.quantise = false, s.axial_noise = false, s.lateral_px = 0, s.projector_shadow = false;
  s.grazing_start_deg = 89.9, s.grazing_end_deg = 90;
  s.dark_dropout = s.specular_dropout = 0, s.edge_dropout = 0, s.fattening_px = 0;
  return s;
}

/// A wall at z = `wall` and, with `box`, a box 60 cm wide whose front face is at z = 1.45 m.
MeshScene wall_scene(float wall, bool box) {
  MeshScene scene;
  const int mat = scene.mesh.add_material(Material{});
  add_quad(scene.mesh, {-4, -4, wall}, {4, -4, wall}, {4, 4, wall}, {-4, 4, wall}, mat);
  if (box) add_box(scene.mesh, Eigen::Isometry3f(Eigen::Translation3f(0, 0, 1.5f)), {0.3f, 0.3f, 0.05f}, mat);
  return scene;
}

cv::Mat render(
    const MeshScene& scene, const KinectSetting& s, const PoseAt& pose_at = [](double) { return Pose::Identity(); }) {
  cv::Mat depth;
  KinectRenderer(scene, synthetic_intrinsics(), s).render_depth(pose_at, 0.0, true, 7, depth);
  return depth;
}

/// Correlation between a field and itself shifted by (du, dv), over the overlap.
double lag_correlation(const cv::Mat& f, int du, int dv) {
  double sab = 0, saa = 0, sbb = 0, sa = 0, sb = 0;
  long n = 0;
  for (int v = 0; v + dv < f.rows; ++v)
    for (int u = 0; u + du < f.cols; ++u) {
      const double a = f.at<float>(v, u), b = f.at<float>(v + dv, u + du);
      sab += a * b, saa += a * a, sbb += b * b, sa += a, sb += b, ++n;
    }
  const double cov = sab / n - sa / n * sb / n;
  return cov / std::sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n));
}

}  // namespace

TEST(DepthEffects, CorrelatedFieldHasUnitVarianceAndFallsTo1OverEAtItsLength) {
  const double L = 4.0;
  const cv::Mat f = correlated_normal_field(512, 512, L, 11);
  cv::Scalar mean, sd;
  cv::meanStdDev(f, mean, sd);
  EXPECT_NEAR(mean[0], 0.0, 0.05);
  EXPECT_NEAR(sd[0], 1.0, 0.05);
  // rho(d) = exp(-d^2 / L^2): 0.939 at 1 px, 1/e at L, e^-4 at 2 L; along both axes.
  for (auto [du, dv] : {std::pair{1, 0}, std::pair{0, 1}}) {
    EXPECT_NEAR(lag_correlation(f, du, dv), std::exp(-1.0 / 16), 0.02);
    EXPECT_NEAR(lag_correlation(f, 4 * du, 4 * dv), std::exp(-1.0), 0.05);
    EXPECT_NEAR(lag_correlation(f, 8 * du, 8 * dv), std::exp(-4.0), 0.05);
  }
  // Length 0: white noise, neighbours uncorrelated.
  EXPECT_NEAR(lag_correlation(correlated_normal_field(512, 512, 0, 11), 1, 0), 0.0, 0.02);
}

TEST(KinectRenderer, CorrelatedNoiseKeepsTheAxialSigmaAndCorrelatesNeighbours) {
  const MeshScene scene = wall_scene(1.5f, false);
  KinectSetting white = geometry_only();
  white.axial_noise = true;
  KinectSetting correlated = white;
  correlated.correlated_noise_fraction = 1.0, correlated.noise_correlation_px = 4.0;
  const cv::Rect inside(100, 100, 400, 300);
  const cv::Mat a = render(scene, white)(inside) - 1.5f, b = render(scene, correlated)(inside) - 1.5f;
  cv::Scalar m, sd_white, sd_correlated;
  cv::meanStdDev(a, m, sd_white);
  cv::meanStdDev(b, m, sd_correlated);
  EXPECT_NEAR(sd_correlated[0] / sd_white[0], 1.0, 0.1);
  EXPECT_NEAR(lag_correlation(a, 4, 0), 0.0, 0.03);
  EXPECT_NEAR(lag_correlation(b, 4, 0), std::exp(-1.0), 0.1);
}

TEST(KinectRenderer, IrCameraDepthLandsWhereTheBaselineSays) {
  // The box of the shadow test, seen by an IR camera 2.5 cm to the colour camera's -x and registered to
  // the colour camera at the origin: the box lands where the colour camera sees it, and the wall the IR
  // camera cannot see past the box's right edge (f b (1/1.45 - 1/3) = 525 x 0.025 x 0.345 = 4.5 px)
  // is a hole on that side only.
  const MeshScene scene = wall_scene(3.f, true);
  KinectSetting ir = geometry_only();
  ir.ir_offset_m = 0.025;
  const cv::Mat colour_view = render(scene, geometry_only()), ir_view = render(scene, ir);
  const int v = 240;
  const int left_edge = int(319.5 - 525 * 0.3 / 1.45), right_edge = int(319.5 + 525 * 0.3 / 1.45) + 1;
  int box_a = 0, box_b = 0, left_missing = 0, right_missing = 0;
  for (int u = 0; u < 640; ++u) {
    box_a += std::abs(colour_view.at<float>(v, u) - 1.45f) < 1e-3f;
    box_b += std::abs(ir_view.at<float>(v, u) - 1.45f) < 1e-3f;
  }
  for (int u = left_edge - 20; u < left_edge - 1; ++u) left_missing += ir_view.at<float>(v, u) == 0;
  for (int u = right_edge - 1; u < right_edge + 20; ++u) right_missing += ir_view.at<float>(v, u) == 0;
  EXPECT_NEAR(box_b, box_a, 2);
  EXPECT_EQ(left_missing, 0);
  EXPECT_NEAR(right_missing, 525 * 0.025 * (1 / 1.45 - 1 / 3.0), 1.5);
  EXPECT_NEAR(ir_view.at<float>(v, 320), 1.45f, 1e-4f);
  EXPECT_NEAR(ir_view.at<float>(v, 580), 3.0f, 1e-4f);
  // The registration's own error moves every depth by its shift: the box's left edge 4 px to the right.
  KinectSetting shifted = ir;
  shifted.registration_dx_px = 4;
  const cv::Mat moved = render(scene, shifted);
  auto first_box_pixel = [&](const cv::Mat& d) {
    for (int u = 0; u < 640; ++u)
      if (std::abs(d.at<float>(v, u) - 1.45f) < 1e-3f) return u;
    return -1;
  };
  EXPECT_EQ(first_box_pixel(moved), first_box_pixel(ir_view) + 4);
}

TEST(KinectRenderer, DepthDistortionScalesDepthByItsFormula) {
  const MeshScene scene = wall_scene(2.f, false);
  KinectSetting s = geometry_only();
  s.depth_scale_error = 0.01, s.depth_radial_error = 0.02;
  const cv::Mat d = render(scene, s);
  const Intrinsics K = synthetic_intrinsics();
  for (auto [u, v] : {std::pair{320, 240}, std::pair{60, 60}, std::pair{560, 420}}) {
    const double x = (u - K.cx) / K.fx, y = (v - K.cy) / K.fy;
    EXPECT_NEAR(d.at<float>(v, u), 2.0 * (1 + 0.01 + 0.02 * (x * x + y * y)), 1e-5) << u << "," << v;
  }
}

TEST(KinectRenderer, DepthRollingShutterExposesEachRowAtItsOwnTime) {
  // The camera moves toward a wall at 3 m at 1 m/s: row v sees the wall from 1 m/s x readout x (v/H - 1/2)
  // nearer than the stamp's pose.
  const MeshScene scene = wall_scene(3.f, false);
  KinectSetting s = geometry_only();
  s.depth_rolling_shutter = true, s.depth_readout_s = 0.03;
  const cv::Mat d = render(scene, s, [](double t) { return Pose(Eigen::Translation3d(0, 0, t)); });
  for (int v : {60, 240, 420}) EXPECT_NEAR(d.at<float>(v, 320), 3.0 - 0.03 * (v / 480.0 - 0.5), 1e-5) << v;
  s.depth_rolling_shutter = false;
  EXPECT_NEAR(render(scene, s, [](double t) { return Pose(Eigen::Translation3d(0, 0, t)); }).at<float>(60, 320), 3.0,
              1e-5);
}

TEST(GroundTruthError, CalibrationRotationShowsInTheRpeByTheChordOfItsAngle) {
  // A camera translating 10 cm a frame along x, its ground truth through a calibration rotated 2 deg about
  // z: each relative motion is seen as X^-1 A X, a translation R^T t, off by 2 |t| sin(1 deg).
  Trajectory exact;
  for (int i = 0; i < 20; ++i) exact.push_back({1.0 + i / 30.0, Pose(Eigen::Translation3d(0.1 * i, 0, 0))});
  GroundTruthError e;
  e.calibration = Pose(Eigen::AngleAxisd(2 * M_PI / 180, Eigen::Vector3d::UnitZ()));
  const RpeResult rpe = compute_rpe(with_groundtruth_error(exact, e, 1), exact, 1, DeltaUnit::Frames);
  for (const RpePair& p : rpe.pairs) {
    EXPECT_NEAR(p.trans_error, 2 * 0.1 * std::sin(M_PI / 180), 1e-9);
    EXPECT_NEAR(p.rot_error, 0.0, 1e-9);  // a rotation about z commutes with a rotation about z
  }
}

TEST(GroundTruthError, CalibrationOffsetOnACircleMovesTheAteByItsRadialPart) {
  // A camera on a 1 m circle, its x axis pointing outward: a calibration offset of 3 cm along camera x puts
  // every ground-truth position 3 cm farther out, which no rigid alignment removes: ATE = 3 cm. Along
  // camera z (the circle's axis) the offset is a rigid shift of the whole circle: ATE = 0.
  Trajectory exact;
  for (int i = 0; i < 36; ++i) {
    const double a = i * 2 * M_PI / 36;
    Pose p(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
    p.translation() = Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    exact.push_back({1.0 + i / 30.0, p});
  }
  GroundTruthError radial, axial;
  radial.calibration = Pose(Eigen::Translation3d(0.03, 0, 0));
  axial.calibration = Pose(Eigen::Translation3d(0, 0, 0.03));
  EXPECT_NEAR(compute_ate(with_groundtruth_error(exact, radial, 1), exact).error.rmse, 0.03, 1e-9);
  EXPECT_NEAR(compute_ate(with_groundtruth_error(exact, axial, 1), exact).error.rmse, 0.0, 1e-9);
}

TEST(GroundTruthError, NoiseHasItsSigmaAndTheCalibrationItsMagnitudes) {
  Trajectory exact(4000);
  for (size_t i = 0; i < exact.size(); ++i) exact[i].stamp = 1.0 + i * 0.01;
  GroundTruthError e;
  e.noise_m = 0.002, e.noise_deg = 0.1;
  const Trajectory noisy = with_groundtruth_error(exact, e, 3);
  double ss_pos = 0, ss_rot = 0;
  for (const StampedPose& p : noisy) {
    ss_pos += p.pose.translation().squaredNorm();
    ss_rot += std::pow(Eigen::AngleAxisd(p.pose.linear()).angle(), 2);
  }
  EXPECT_NEAR(std::sqrt(ss_pos / (3 * noisy.size())), 0.002, 0.0001);
  EXPECT_NEAR(std::sqrt(ss_rot / (3 * noisy.size())) * 180 / M_PI, 0.1, 0.005);
  const Pose X = calibration_error(0.005, 0.5, 9);
  EXPECT_NEAR(X.translation().norm(), 0.005, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(X.linear()).angle() * 180 / M_PI, 0.5, 1e-9);
  EXPECT_TRUE(X.isApprox(calibration_error(0.005, 0.5, 9)));
  EXPECT_FALSE(X.isApprox(calibration_error(0.005, 0.5, 10)));
}

TEST(Generator, GroundTruthErrorReachesOnlyTheWrittenGroundTruth) {
  SequenceConfig c;
  c.scene = "room-4x5", c.sensor = "kinect", c.frames = 2;
  c.noise =
      false;  // the images do not matter here, and noise-free ones render fastest (this test also runs under ASan)
  const auto dir = std::filesystem::temp_directory_path() / "rgbd_gt_error_test";
  auto ground_truth = [&](const SequenceConfig& cfg) {
    std::filesystem::remove_all(dir);
    generate_sequence(cfg, dir.string());
    return read_tum_trajectory((dir / "groundtruth.txt").string());
  };
  const Trajectory exact = ground_truth(c);
  c.kinect.calibration_error_m = 0.01;
  const Trajectory shifted = ground_truth(c);
  ASSERT_EQ(exact.size(), shifted.size());
  for (size_t i = 0; i < exact.size(); ++i)  // written to the nanometre
    EXPECT_NEAR((exact[i].pose.translation() - shifted[i].pose.translation()).norm(), 0.01, 1e-8);
  EXPECT_NE(describe(c).find("calibration_error_m=0.01"), std::string::npos);
  std::filesystem::remove_all(dir);
}
