// Camera presets, sequence-name detection and back-projection against hand-computed values.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include "harness/core/backproject.hpp"
#include "harness/core/intrinsics.hpp"

using namespace rgbd;

TEST(Intrinsics, TumPresetsMatchTheTumCalibrationPage) {
  const auto fr1 = *intrinsics_preset("fr1");
  EXPECT_DOUBLE_EQ(fr1.fx, 517.3);
  EXPECT_DOUBLE_EQ(fr1.fy, 516.5);
  EXPECT_DOUBLE_EQ(fr1.cx, 318.6);
  EXPECT_DOUBLE_EQ(fr1.cy, 255.3);
  EXPECT_DOUBLE_EQ(fr1.distortion[0], 0.2624);
  EXPECT_DOUBLE_EQ(fr1.distortion[4], 1.1633);
  EXPECT_DOUBLE_EQ(fr1.depth_scale, 5000.0);
  const auto fr3 = *intrinsics_preset("fr3");
  EXPECT_DOUBLE_EQ(fr3.fx, 535.4);
  EXPECT_FALSE(fr3.has_distortion());
  EXPECT_DOUBLE_EQ(intrinsics_preset("primesense")->depth_scale, 1000.0);
  EXPECT_FALSE(intrinsics_preset("fr9").has_value());
}

TEST(Intrinsics, DetectedFromSequenceName) {
  EXPECT_EQ(intrinsics_from_sequence_name("rgbd_dataset_freiburg1_xyz")->name, "fr1");
  EXPECT_EQ(intrinsics_from_sequence_name("tum_fr3_cabinet_keyframes")->name, "fr3");
  EXPECT_EQ(intrinsics_from_sequence_name("rgbd_dataset_freiburg2_desk")->name, "fr2");
  EXPECT_FALSE(intrinsics_from_sequence_name("my_room").has_value());
}

TEST(Backproject, PinholeHandComputed) {
  Intrinsics K;
  K.fx = 500;
  K.fy = 400;
  K.cx = 320;
  K.cy = 240;
  // pixel (420, 140) at 2 m: X = (420-320)*2/500 = 0.4, Y = (140-240)*2/400 = -0.5.
  const Eigen::Vector3d p = backproject(K, 420, 140, 2.0);
  EXPECT_NEAR(p.x(), 0.4, 1e-12);
  EXPECT_NEAR(p.y(), -0.5, 1e-12);
  EXPECT_NEAR(p.z(), 2.0, 1e-12);
}

TEST(Backproject, InvalidDepthGivesNaNAndOutsideImageIsInvalid) {
  Intrinsics K;
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(1.5f));
  depth.at<float>(10, 20) = 0.f;
  const auto pts = backproject_pixels(K, depth, {{20.f, 10.f}, {100.f, 100.f}, {-5.f, 3.f}}, false);
  EXPECT_TRUE(std::isnan(pts[0].x()));
  EXPECT_NEAR(pts[1].z(), 1.5, 1e-6);
  EXPECT_TRUE(std::isnan(pts[2].x()));
}

TEST(Backproject, UndistortInvertsOpenCvDistortion) {
  const Intrinsics K = *intrinsics_preset("fr1");
  // Distort an ideal point with OpenCV's model, then back-project with undistortion: the ideal ray returns.
  const Eigen::Vector3d X(0.3, -0.2, 1.7);
  std::vector<cv::Point3d> obj{{X.x(), X.y(), X.z()}};
  std::vector<cv::Point2d> img;
  const cv::Matx33d Km(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), Km,
                    std::vector<double>(K.distortion.begin(), K.distortion.end()), img);
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(float(X.z())));
  const auto pts = backproject_pixels(K, depth, {cv::Point2f(float(img[0].x), float(img[0].y))}, true);
  EXPECT_NEAR(pts[0].x(), X.x(), 2e-3);
  EXPECT_NEAR(pts[0].y(), X.y(), 2e-3);
}
