// The realism report's rank statistics (apps/analysis/realism_ranking.hpp) against hand-computed values, and its
// keypoint-repeat statistics on a pair of frames whose motion is known.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/analysis/realism.hpp"
#include "apps/analysis/realism_agreement.hpp"
#include "apps/analysis/realism_motion.hpp"
#include "test_support.hpp"

using namespace rgbd;

TEST(Realism, SpearmanRhoUsesAverageRanksForTies) {
  // b's ranks with the tie of the two 7s shared: 1, 2, 3.5, 5, 3.5. Pearson against 1..5: 8 / sqrt(10 * 9.5),
  // which is scipy.stats.spearmanr's 0.8207826816681233.
  EXPECT_NEAR(spearman_rho({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}), 0.8207826816681233, 1e-12);
  EXPECT_NEAR(spearman_rho({1, 2, 3, 4}, {40, 30, 20, 10}), -1.0, 1e-12);
  EXPECT_NEAR(spearman_rho({0.1, 5, 7, 1e9}, {1, 2, 3, 4}), 1.0, 1e-12);  // ranks, not values
  EXPECT_TRUE(std::isnan(spearman_rho({1, 2}, {1, 2})));                  // too few
  EXPECT_TRUE(std::isnan(spearman_rho({3, 3, 3}, {1, 2, 3})));            // constant
  EXPECT_TRUE(std::isnan(spearman_rho({1, 2, 3}, {1, 2})));               // lengths differ
}

TEST(Realism, SpearmanIntervalIsFishersZWithTheFiellerVariance) {
  // z = atanh(rho), se = sqrt(1.06 / (n - 3)), bounds tanh(z -+ 1.96 se); numpy gives these for n = 5.
  const auto ci = spearman_interval(0.8207826816681233, 5);
  EXPECT_NEAR(ci[0], -0.2614742947740347, 1e-9);
  EXPECT_NEAR(ci[1], 0.9887201168980254, 1e-9);
  EXPECT_TRUE(std::isnan(spearman_interval(0.5, 4)[0]));
}

TEST(Realism, DepthResidualIsAlongTheRayWhateverTheSurfacesTilt) {
  // Points of the plane z = 2 + x tan(theta) (normal (-sin, 0, cos) theta), each moved +-3 mm along its own
  // ray in depth: the depth residual is 3 mm for a surface facing the camera and for one tilted 60 deg, where
  // the perpendicular distance would be 1.5 mm.
  for (const double theta : {0.0, M_PI / 3}) {
    const Eigen::Vector3d n(-std::sin(theta), 0, std::cos(theta));
    const double offset = -2 * std::cos(theta);
    std::vector<Eigen::Vector3d> pts;
    std::vector<int> all;
    for (int k = 0; k < 40; ++k) {
      const double x = -0.2 + 0.01 * k, y = 0.1 * (k % 3);
      const Eigen::Vector3d ray(x, y, 1.0);                              // direction with unit z
      const double z = -offset / n.dot(ray) + (k % 2 ? 0.003 : -0.003);  // plane depth along the ray +- 3 mm
      pts.push_back(z * ray), all.push_back(k);
    }
    EXPECT_NEAR(rms_depth_residual(pts, all, n, offset), 0.003, 1e-12) << "tilt " << theta;
  }
  EXPECT_TRUE(std::isnan(rms_depth_residual({}, {}, Eigen::Vector3d::UnitZ(), -1)));
}

namespace {

/// A two-frame TUM folder: a textured image and, as frame 2, the same image moved `shift_px` to the left, at
/// a constant depth of 1 m; the ground truth moves the camera by `gt_x_m` along x.
std::string two_frame_sequence(const std::string& dir, int shift_px, double gt_x_m) {
  cv::RNG rng(7);
  cv::Mat big(480, 700, CV_8UC3, cv::Scalar(128, 128, 128));
  for (int i = 0; i < 600; ++i)
    cv::circle(big, cv::Point(rng.uniform(0, 700), rng.uniform(0, 480)), rng.uniform(3, 20),
               cv::Scalar::all(rng.uniform(0, 256)), cv::FILLED, cv::LINE_AA);
  std::filesystem::create_directories(dir + "/rgb"), std::filesystem::create_directories(dir + "/depth");
  const cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(5000));
  cv::imwrite(dir + "/rgb/1.000000.png", big(cv::Rect(0, 0, 640, 480)));
  cv::imwrite(dir + "/rgb/1.033333.png", big(cv::Rect(shift_px, 0, 640, 480)));
  cv::imwrite(dir + "/depth/1.000000.png", depth), cv::imwrite(dir + "/depth/1.033333.png", depth);
  std::ofstream(dir + "/rgb.txt") << "1.000000 rgb/1.000000.png\n1.033333 rgb/1.033333.png\n";
  std::ofstream(dir + "/depth.txt") << "1.000000 depth/1.000000.png\n1.033333 depth/1.033333.png\n";
  std::ofstream(dir + "/groundtruth.txt") << "1.000000 0 0 0 0 0 0 1\n1.033333 " << gt_x_m << " 0 0 0 0 0 1\n";
  return dir;
}

}  // namespace

TEST(Realism, TheSameKeypointOneFrameLaterIsFoundWhereTheGroundTruthMovesIt) {
  // A point at 1 m seen from a camera 10 / 525 m further along x is 10 px further left (fx = 525).
  DatasetOptions o;
  o.intrinsics = Intrinsics{};
  const std::string dir = rgbd::test::scratch_dir("repeat");
  const Sequence moved = open_dataset(two_frame_sequence(dir + "/moved", 10, 10.0 / 525.0), o);
  const SequenceStats st = measure_sequence(moved, 1);
  EXPECT_GT(st.sift, 100);
  EXPECT_LT(st.sift_repeat_distance, 5.0);  // the same pixels, so the same descriptors
  EXPECT_GT(st.sift_repeat_below_delta, 0.95);
  EXPECT_LT(st.sift_wrong_matches, 0.05);
  EXPECT_GE(st.sift_finest, 0.0);
  EXPECT_LE(st.sift_finest, 1.0);
  // The same images with a ground truth that says the camera stood still: every match is 10 px off.
  const Sequence still = open_dataset(two_frame_sequence(dir + "/still", 10, 0.0), o);
  const SequenceStats wrong = measure_sequence(still, 1);
  EXPECT_GT(wrong.sift_wrong_matches, 0.95);
  EXPECT_GT(wrong.sift_repeat_distance, 100.0);  // what lies 10 px away is another keypoint, if any
}

TEST(Realism, ReportsHowWellTwoRealRankingsAgreeBesideTheSyntheticOne) {
  // Five methods. Success: the synthetic ranking equals the real one (rho 1); the reference swaps the first two
  // and the next two (rank differences 1, 1, 1, 1, 0: rho = 1 - 6 * 4 / (5 * 24) = 0.8). ATE in the opposite
  // order of success everywhere, so the same rhos. Interval: tanh(atanh(0.8) -+ 1.96 sqrt(1.06 / 2)) (numpy).
  DatasetOptions o;
  o.intrinsics = Intrinsics{};
  const std::string dir = rgbd::test::scratch_dir("reference_ranking");
  std::filesystem::create_directories(dir + "/few");
  const Sequence seq = open_dataset(two_frame_sequence(dir + "/seq", 10, 10.0 / 525.0), o);
  const std::vector<std::array<double, 3>> success = {
      {0.9, 0.9, 0.8}, {0.8, 0.8, 0.9}, {0.6, 0.6, 0.4}, {0.4, 0.4, 0.6}, {0.1, 0.1, 0.1}};
  {
    std::ofstream runs(dir + "/runs.csv");
    runs << "method,dataset,repeat,success_rate,ate_rmse_m\n";
    const char* names[3] = {"syn", "real", "ref"};
    for (size_t m = 0; m < success.size(); ++m)
      for (int k = 0; k < 3; ++k)
        runs << "m" << m << "," << names[k] << ",0," << success[m][k] << "," << 1.0 - success[m][k] << "\n";
  }
  RealismSetting s;
  s.sample_frames = 1, s.runs_dir = dir, s.synthetic_name = "syn", s.real_name = "real", s.reference_name = "ref";
  const std::string md = realism_report(seq, seq, s, dir + "/out");
  EXPECT_NE(md.find("synthetic against real, over 5 methods (95% interval, Fisher z with variance 1.06 / (n - 3)): "
                    "success rate 1.000"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("between the two real datasets (the same sensor and room, other frames), over 5 methods (95% "
                    "interval, Fisher z "
                    "with variance 1.06 / (n - 3)): success rate 0.800 [-0.32, 0.99], ATE 0.800 [-0.32, 0.99]"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("The synthetic rho lies above this interval for the success rates and above it for the ATEs."),
            std::string::npos);
  EXPECT_NE(md.find("| (for scale) Spearman rho between the two real datasets: success rate, ATE | 0.800, 0.800 |"),
            std::string::npos);
  // With 4 methods there is no interval to place the synthetic rho in, and the report says so.
  {
    std::ofstream runs(dir + "/few/runs.csv");
    runs << "method,dataset,repeat,success_rate,ate_rmse_m\n";
    for (int m = 0; m < 4; ++m)
      for (const char* d : {"syn", "real", "ref"})
        runs << "m" << m << "," << d << ",0," << 0.2 * m << "," << 1 - 0.2 * m << "\n";
  }
  RealismSetting few = s;
  few.runs_dir = dir + "/few";
  const std::string few_md = realism_report(seq, seq, few, dir + "/out_few");
  EXPECT_NE(few_md.find("the synthetic rho is not placed against them"), std::string::npos) << few_md;
  EXPECT_EQ(few_md.find("The synthetic rho lies"), std::string::npos);
  // A reference name that runs.csv lacks is an input error naming the datasets it has.
  s.reference_name = "fr1_desk";
  EXPECT_THROW(realism_report(seq, seq, s, dir + "/out"), InputError);
}

TEST(Realism, ARoleOfSeveralDatasetsRanksEachMethodByItsMeanOverThem) {
  // syn = s1, s2: m0's mean success (0.9 + 0.5) / 2 = 0.7 falls below m1's 0.9, the only swap against the real
  // ranking: rho = 1 - 6 * 2 / (5 * 24) = 0.9. m5 ran on s1 only, so it is not ranked.
  DatasetOptions o;
  o.intrinsics = Intrinsics{};
  const std::string dir = rgbd::test::scratch_dir("pooled_ranking");
  const Sequence seq = open_dataset(two_frame_sequence(dir + "/seq", 10, 10.0 / 525.0), o);
  {
    std::ofstream runs(dir + "/runs.csv");
    runs << "method,dataset,repeat,success_rate,ate_rmse_m\n";
    const double s1[6] = {0.9, 0.8, 0.6, 0.4, 0.1, 0.5}, s2[5] = {0.5, 1.0, 0.6, 0.4, 0.1},
                 real[6] = {0.9, 0.8, 0.6, 0.4, 0.1, 0.3};
    for (int m = 0; m < 6; ++m) {
      runs << "m" << m << ",s1,0," << s1[m] << "," << 1 - s1[m] << "\n";
      if (m < 5) runs << "m" << m << ",s2,0," << s2[m] << "," << 1 - s2[m] << "\n";
      runs << "m" << m << ",real,0," << real[m] << "," << 1 - real[m] << "\n";
      runs << "m" << m << ",real,1,0,1\n";  // another repeat: not ranked
    }
  }
  RealismSetting s;
  s.sample_frames = 1, s.runs_dir = dir, s.synthetic_name = "s1,s2", s.real_name = "real";
  const std::string md = realism_report(seq, seq, s, dir + "/out");
  EXPECT_NE(md.find("| m0 | 0.700 | 0.900 | 30.00 | 10.00 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| m5 |"), std::string::npos);
  EXPECT_NE(md.find("over 5 methods (95% interval, Fisher z with variance 1.06 / (n - 3)): success rate 0.900"),
            std::string::npos);
  s.synthetic_name = "s*";  // a prefix stands for s1 and s2
  const std::string by_prefix = realism_report(seq, seq, s, dir + "/out");
  EXPECT_NE(by_prefix.find("| m0 | 0.700 | 0.900 | 30.00 | 10.00 |"), std::string::npos) << by_prefix;
  EXPECT_NE(by_prefix.find("success rate 0.900"), std::string::npos);
  s.synthetic_name = "s1,s3";  // a named dataset without runs is an input error
  EXPECT_THROW(realism_report(seq, seq, s, dir + "/out"), InputError);
}

// A wall 2 m ahead, the camera 2 cm further along x: every pixel with depth moves fx 0.02 / 2 = 5.25 px.
// Pixels without depth do not count; a frame without any has no motion (NaN), not zero.
TEST(RealismMotion, ImageMotionIsTheReprojectedDisplacementOfThePixelsWithDepth) {
  const Intrinsics K{};  // fx = fy = 525
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(2.0f));
  depth(cv::Rect(0, 0, 320, 480)).setTo(0.0f);
  Pose moved = Pose::Identity();
  moved.translation() = Eigen::Vector3d(-0.02, 0, 0);  // T_to_from: the camera 2 cm along +x
  EXPECT_NEAR(image_motion_px(depth, moved, K), 5.25, 1e-9);
  EXPECT_NEAR(image_motion_px(depth, Pose::Identity(), K), 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(image_motion_px(cv::Mat(480, 640, CV_32F, cv::Scalar(0.0f)), moved, K)));
}

// A 1 px checkerboard of +-10 grey levels: the Laplacian (4 neighbours minus 4 x the centre) is -+80 at
// every pixel (OpenCV's reflected border continues the pattern), so its variance is 6400; a flat image 0.
TEST(RealismMotion, LaplacianVarianceOfACheckerboardIsSixtyFourTimesItsAmplitudeSquared) {
  cv::Mat checker(48, 64, CV_8UC1);
  for (int v = 0; v < checker.rows; ++v)
    for (int u = 0; u < checker.cols; ++u) checker.at<uchar>(v, u) = (u + v) % 2 ? 138 : 118;
  EXPECT_NEAR(laplacian_variance(checker), 6400.0, 1e-6);
  EXPECT_NEAR(laplacian_variance(cv::Mat(48, 64, CV_8UC1, cv::Scalar(90))), 0.0, 1e-12);
}

// Six frames: the two slowest have sharpness 10 and 20 (median 15), the two fastest 4 and 6 (median 5):
// 1/3, whatever order the frames come in. Fewer than six frames give no thirds to compare.
TEST(RealismMotion, FastOverSlowComparesTheMedianSharpnessOfTheFastestAndSlowestThirds) {
  EXPECT_NEAR(fast_over_slow({6, 1, 3, 5, 2, 4}, {4, 10, 7, 6, 20, 9}), 1.0 / 3.0, 1e-12);
  EXPECT_TRUE(std::isnan(fast_over_slow({1, 2, 3, 4, 5}, {1, 1, 1, 1, 1})));
}

// Twelve frames of a wall 1 m ahead, the camera 1 cm further along x each frame (the ground truth says so):
// 5.25 px per frame and 26.25 px between frames 5 apart, measured through the dataset reader.
TEST(RealismMotion, MeasuresASequencesImageMotionFromItsGroundTruthAndDepth) {
  const std::string dir = rgbd::test::scratch_dir("realism_motion");
  std::filesystem::create_directories(dir + "/rgb"), std::filesystem::create_directories(dir + "/depth");
  std::ofstream rgb(dir + "/rgb.txt"), dep(dir + "/depth.txt"), gt(dir + "/groundtruth.txt");
  cv::RNG rng(3);
  for (int i = 0; i < 12; ++i) {
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "%.6f", 1.0 + i / 30.0);
    cv::Mat grey(480, 640, CV_8UC3);
    rng.fill(grey, cv::RNG::UNIFORM, 0, 255);
    cv::imwrite(dir + "/rgb/" + stamp + ".png", grey);
    cv::imwrite(dir + "/depth/" + stamp + ".png", cv::Mat(480, 640, CV_16UC1, cv::Scalar(5000)));
    rgb << stamp << " rgb/" << stamp << ".png\n", dep << stamp << " depth/" << stamp << ".png\n";
    gt << stamp << " " << 0.01 * i << " 0 0 0 0 0 1\n";
  }
  rgb.close(), dep.close(), gt.close();
  DatasetOptions o;
  o.intrinsics = Intrinsics{};
  const MotionStats st = measure_motion(open_dataset(dir, o));
  EXPECT_EQ(st.frames, 10u);  // frames 1-10 have a frame either side
  EXPECT_NEAR(st.motion_1_px, 5.25, 1e-6);
  EXPECT_NEAR(st.motion_5_px, 26.25, 1e-6);
  EXPECT_TRUE(std::isfinite(st.sharpness_fast_over_slow));
}

// Levels beside ranks, by hand: success (1, 1, 0.5, 0.2, 0.6 x 5) against (0.8, 0.9, 0.5, 0.2, 0.6 x 5) is
// a mean 0.3 / 9 higher; two methods succeed on every synthetic pair, none on every real one; the ATE ratios
// 2, 2, 3, 1 x 5 (a failed run's infinite ATE left out) have median 1. The intervals hold the point
// estimates; equal differences give a zero-width one; fewer than 8 methods give none.
TEST(Realism, LevelsBesideTheRanksCompareSuccessAndAteMethodByMethod) {
  const LevelAgreement lv = compare_levels(
      {1, 1, 0.5, 0.2, 0.6, 0.6, 0.6, 0.6, 0.6}, {0.8, 0.9, 0.5, 0.2, 0.6, 0.6, 0.6, 0.6, 0.6},
      {0.02, 0.04, 0.09, INFINITY, 0.1, 0.1, 0.1, 0.1, 0.1}, {0.01, 0.02, 0.03, 0.5, 0.1, 0.1, 0.1, 0.1, 0.1});
  EXPECT_EQ(lv.methods, 9u);
  EXPECT_NEAR(lv.mean_success_difference, 0.3 / 9, 1e-12);
  EXPECT_EQ(lv.perfect_a, 2u);
  EXPECT_EQ(lv.perfect_b, 0u);
  EXPECT_NEAR(lv.median_ate_ratio, 1.0, 1e-12);  // 1, 1, 1, 1, 1, 2, 2, 3
  EXPECT_LE(lv.success_difference_interval[0], lv.mean_success_difference);
  EXPECT_GE(lv.success_difference_interval[1], lv.mean_success_difference);
  EXPECT_LE(lv.ate_ratio_interval[0], 1.0);
  EXPECT_GE(lv.ate_ratio_interval[1], 1.0);
  const std::vector<double> ones(8, 1.0);
  const LevelAgreement even =
      compare_levels({0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2}, {0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1}, ones, ones);
  EXPECT_NEAR(even.success_difference_interval[0], 0.1, 1e-12);
  EXPECT_NEAR(even.success_difference_interval[1], 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(even.median_ate_ratio, 1.0);
  EXPECT_TRUE(std::isnan(compare_levels({1, 1, 1}, {0, 0, 0}, {1, 1, 1}, {1, 1, 1}).success_difference_interval[0]));
}

// Where the depth lies, by hand: a frame whose top half is at 1.2 m, its bottom-left quarter at 3.7 m, the
// next eighth missing and the last eighth at 6 m holds 7/8 valid pixels: 4/7 of them in [1, 1.5), 2/7 in
// [3.5, 4) and 1/7 in the last bin (>= 4.5 m); a missing pixel counts in none.
TEST(Realism, DepthShareIsTheFractionOfTheValidPixelsInEachHalfMetre) {
  const std::string dir = rgbd::test::scratch_dir("realism_depth_share");
  std::filesystem::create_directories(dir + "/rgb"), std::filesystem::create_directories(dir + "/depth");
  std::ofstream rgb(dir + "/rgb.txt"), dep(dir + "/depth.txt");
  cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(6000));
  depth(cv::Rect(0, 240, 320, 240)).setTo(18500);
  depth(cv::Rect(320, 240, 160, 240)).setTo(0);
  depth(cv::Rect(480, 240, 160, 240)).setTo(30000);
  for (int i = 0; i < 2; ++i) {
    const std::string stamp = std::to_string(1 + i) + ".000000";
    cv::imwrite(dir + "/rgb/" + stamp + ".png", cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 150)));
    cv::imwrite(dir + "/depth/" + stamp + ".png", depth);
    rgb << stamp << " rgb/" << stamp << ".png\n", dep << stamp << " depth/" << stamp << ".png\n";
  }
  rgb.close(), dep.close();
  DatasetOptions o;
  o.intrinsics = Intrinsics{};
  const SequenceStats st = measure_sequence(open_dataset(dir, o), 2);
  EXPECT_NEAR(st.invalid_fraction, 1.0 / 8, 1e-12);
  for (int k = 0; k < kDepthShareBins; ++k) {
    const double expected = k == 2 ? 4.0 / 7 : k == 7 ? 2.0 / 7 : k == kDepthShareBins - 1 ? 1.0 / 7 : 0.0;
    EXPECT_NEAR(st.depth_share[size_t(k)], expected, 1e-12) << "bin " << k;
  }
}

// ---------------------------------------------------------------- the declared agreement statistic

TEST(Agreement, KendallTauBHandlesTiesAsScipyDoes) {
  // By hand: 6 pairs, 3 concordant, 1 discordant, one tied in each ranking: (3 - 1) / sqrt(5 * 5) = 0.4.
  EXPECT_NEAR(kendall_tau_b({1, 2, 2, 3}, {1, 3, 2, 2}), 0.4, 1e-15);
  EXPECT_NEAR(kendall_tau_b({3, 1, 2, 5, 4}, {2, 1, 3, 5, 4}), 0.8, 1e-15);  // scipy.stats.kendalltau
  EXPECT_DOUBLE_EQ(kendall_tau_b({1, 2, 3}, {3, 2, 1}), -1.0);
  EXPECT_TRUE(std::isnan(kendall_tau_b({1, 1, 1}, {1, 2, 3})));
}

TEST(Agreement, TheDecisionRuleReachesEachOutcomeInItsOrder) {
  const AgreementSetting s;
  auto v = [](double x, double lo, double hi) { return AgreementValue{x, {lo, hi}}; };
  EXPECT_EQ(decide(v(0.80, 0.75, 0.85), v(0.0, -0.05, 0.05), s), AgreementDecision::Underpowered);  // reference too low
  EXPECT_EQ(decide(v(0.90, 0.75, 0.98), v(0.0, -0.05, 0.05), s), AgreementDecision::Underpowered);  // too wide
  EXPECT_EQ(decide(v(0.90, 0.85, 0.95), v(-0.02, -0.08, 0.03), s), AgreementDecision::Indistinguishable);
  EXPECT_EQ(decide(v(0.90, 0.85, 0.95), v(-0.30, -0.40, -0.12), s), AgreementDecision::Worse);
  EXPECT_EQ(decide(v(0.90, 0.85, 0.95), v(-0.10, -0.20, 0.00), s), AgreementDecision::Inconclusive);
}

namespace {
// Simulated per-pair rotation errors: 15 methods with fixed true medians, log-normal per-pair noise and a
// per-block shared effect (errors in one second of a recording move together).
SequenceSample simulated(std::mt19937_64& rng, int blocks, int per_block, const std::vector<double>& mu) {
  std::normal_distribution<double> block_effect(0, 0.15), pair_noise(0, 0.5);
  SequenceSample s;
  s.blocks = blocks;
  s.pairs.resize(mu.size());
  for (size_t m = 0; m < mu.size(); ++m)
    for (int b = 0; b < blocks; ++b) {
      const double e = block_effect(rng);
      for (int k = 0; k < per_block; ++k)
        s.pairs[m].push_back({b, mu[m] * std::exp(e + pair_noise(rng)), mu[m] * std::exp(e + pair_noise(rng)), true});
    }
  return s;
}
}  // namespace

TEST(Agreement, TheBlockBootstrapCoversTheRealVsRealAgreementAtItsNominalLevel) {
  std::mt19937_64 rng(5);
  std::vector<double> mu;
  for (int m = 0; m < 15; ++m) mu.push_back(0.3 + 0.07 * m);
  const int blocks = 12, per_block = 10;
  const std::vector<int> all(blocks, 1);
  double truth = 0;  // E[tau(R1, R2)] over independent pairs of recordings
  const int truth_draws = 2000;
  for (int i = 0; i < truth_draws; ++i) {
    const auto a = simulated(rng, blocks, per_block, mu), b = simulated(rng, blocks, per_block, mu);
    truth += kendall_tau_b(per_method(a, AgreementStatistic::MedianRotation, all),
                           per_method(b, AgreementStatistic::MedianRotation, all)) /
             truth_draws;
  }
  AgreementSetting setting;
  setting.resamples = 400;
  int covered = 0;
  const int trials = 300;
  for (int t = 0; t < trials; ++t) {
    setting.seed = uint64_t(t + 1);
    const auto r1 = simulated(rng, blocks, per_block, mu), r2 = simulated(rng, blocks, per_block, mu);
    const auto a = agreements(r1, SequenceSample{}, r1, r2, setting).front();
    ASSERT_EQ(a.statistic, AgreementStatistic::MedianRotation);
    covered += a.real_real[0].interval.lo <= truth && truth <= a.real_real[0].interval.hi;
  }
  const double coverage = double(covered) / trials;
  std::printf("E[tau] = %.3f, coverage of the 95%% interval: %.3f (%d trials)\n", truth, coverage, trials);
  EXPECT_GE(coverage, 0.92);
  EXPECT_LE(coverage, 0.98);
}
