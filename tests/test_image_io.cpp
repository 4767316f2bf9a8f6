// Depth decoding (16-bit PNG / depth scale, 0 = invalid) and the errors for bad image files.
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "harness/core/error.hpp"
#include "harness/io/image_io.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {
std::string message_of(const std::function<void()>& f) { return test::input_error_message(f); }
}  // namespace

TEST(DepthIo, DecodesTumScaleAndZeroIsInvalid) {
  const std::string dir = test::scratch_dir("depth");
  Intrinsics K;
  K.width = 4;
  K.height = 2;
  K.depth_scale = 5000;
  cv::Mat raw = (cv::Mat_<uint16_t>(2, 4) << 0, 5000, 10000, 65535, 1, 2500, 12345, 7);
  cv::imwrite(dir + "/d.png", raw);
  const cv::Mat d = read_depth_image(dir + "/d.png", K);
  EXPECT_EQ(d.at<float>(0, 0), 0.f);
  EXPECT_FLOAT_EQ(d.at<float>(0, 1), 1.0f);
  EXPECT_FLOAT_EQ(d.at<float>(0, 2), 2.0f);
  EXPECT_FLOAT_EQ(d.at<float>(1, 1), 0.5f);
  EXPECT_FLOAT_EQ(d.at<float>(1, 2), 2.469f);
  // Redwood: millimetres; 7-Scenes marks invalid with 65535.
  K.depth_scale = 1000;
  const cv::Mat mm = read_depth_image(dir + "/d.png", K, 65535);
  EXPECT_FLOAT_EQ(mm.at<float>(0, 1), 5.0f);
  EXPECT_EQ(mm.at<float>(0, 3), 0.f);
}

TEST(DepthIo, RoundTripThroughRaw16) {
  cv::Mat m(2, 2, CV_32F);
  m.at<float>(0, 0) = 1.23456f;
  m.at<float>(0, 1) = 0.f;
  m.at<float>(1, 0) = 20.f;
  m.at<float>(1, 1) = NAN;
  const cv::Mat raw = depth_to_raw16(m, 5000);
  EXPECT_EQ(raw.at<uint16_t>(0, 0), 6173);  // round(1.23456 * 5000)
  EXPECT_EQ(raw.at<uint16_t>(0, 1), 0);
  EXPECT_EQ(raw.at<uint16_t>(1, 0), 0);  // 100000 does not fit 16 bits: invalid, not wrapped
  EXPECT_EQ(raw.at<uint16_t>(1, 1), 0);
}

TEST(DepthIo, EightBitDepthIsRejectedWithItsName) {
  const std::string dir = test::scratch_dir("d8");
  Intrinsics K;
  cv::imwrite(dir + "/d8.png", cv::Mat(480, 640, CV_8UC1, cv::Scalar(3)));
  const std::string msg = message_of([&] { read_depth_image(dir + "/d8.png", K); });
  EXPECT_NE(msg.find("d8.png"), std::string::npos) << msg;
  EXPECT_NE(msg.find("8-bit"), std::string::npos) << msg;
}

TEST(DepthIo, WrongSizeCorruptAndMissingAreNamed) {
  const std::string dir = test::scratch_dir("bad");
  Intrinsics K;
  cv::imwrite(dir + "/small.png", cv::Mat(240, 320, CV_16UC1, cv::Scalar(5000)));
  std::string msg = message_of([&] { read_depth_image(dir + "/small.png", K); });
  EXPECT_NE(msg.find("320x240"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected 640x480"), std::string::npos) << msg;

  std::ofstream(dir + "/corrupt.png") << "\x89PNG\r\n\x1a\n this is not a png";
  msg = message_of([&] { read_color_image(dir + "/corrupt.png", K); });
  EXPECT_NE(msg.find("corrupt.png"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot be decoded"), std::string::npos) << msg;

  msg = message_of([&] { read_color_image(dir + "/missing.png", K); });
  EXPECT_NE(msg.find("missing.png: file not found"), std::string::npos) << msg;
}
