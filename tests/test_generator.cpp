// The synthetic generator: geometry (a known scene point lands at the right pixel and depth), the
// Kinect noise model, determinism across seeds and thread counts, and the TUM folder it writes.
#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <omp.h>

#include "harness/io/dataset.hpp"
#include "harness/synth/camera_paths.hpp"
#include "harness/synth/generator.hpp"
#include "harness/synth/renderer.hpp"
#include "test_support.hpp"

using namespace rgbd;
using namespace rgbd::synth;

namespace {
const Scene& room() {
  static const Scene scene = [] {
    SceneConfig c;
    c.width = 4;
    c.length = 5;
    c.height = 3;
    c.seed = 3;
    return build_scene(c);
  }();
  return scene;
}
}  // namespace

TEST(Generator, KnownScenePointLandsAtTheRightPixelAndDepth) {
  const Scene& s = room();
  const Intrinsics K = synthetic_intrinsics();
  const Landmark& L = s.landmarks[0];
  // A camera 2 m in front of the poster, turned 10 degrees, so the centre is off the image centre.
  const Eigen::Vector3d eye = L.center + 2.0 * L.normal;
  const Eigen::Vector3d fwd = Eigen::AngleAxisd(0.17, Eigen::Vector3d::UnitZ()) * (-L.normal);
  const Pose T = look_along(eye, fwd);
  RenderOptions opt;
  opt.noise = false;
  cv::Mat bgr, depth;
  render_view(s, K, T, opt, 1, bgr, depth);

  const Eigen::Vector3d c = T.inverse() * L.center;  // the poster centre in the camera frame
  const double u = K.fx * c.x() / c.z() + K.cx, v = K.fy * c.y() / c.z() + K.cy;
  ASSERT_GT(u, 0);
  ASSERT_LT(u, K.width);
  ASSERT_GT(v, 0);
  ASSERT_LT(v, K.height);
  const int ui = int(std::lround(u)), vi = int(std::lround(v));
  // Depth at that pixel: the ray through the pixel centre meets the poster plane (1 mm off the wall).
  const Eigen::Vector3d ray = T.linear() * Eigen::Vector3d((ui - K.cx) / K.fx, (vi - K.cy) / K.fy, 1.0);
  const int axis = L.normal.x() != 0 ? 0 : 1;
  const double t = (L.center[axis] - eye[axis]) / ray[axis];
  EXPECT_NEAR(depth.at<float>(vi, ui), t, 1e-5);
  EXPECT_NEAR(depth.at<float>(vi, ui), c.z(), 0.01);  // and it is the centre's depth to within a pixel
  // Back-projecting the pixel lands on the poster, within a pixel footprint of its centre.
  const Eigen::Vector3d X = T * Eigen::Vector3d((ui - K.cx) * t / K.fx, (vi - K.cy) * t / K.fy, t);
  EXPECT_LT((X - L.center).norm(), 2.0 * t / K.fx);
}

TEST(Generator, DepthNoiseFollowsTheKinectModelAndRangeLimits) {
  const Scene& s = room();
  const Intrinsics K = synthetic_intrinsics();
  // Face the x = 0 wall from 3 m, straight on: true depth is 3 m for every pixel hitting that wall.
  const Pose T = look_along({3.0, 2.5, 1.5}, {-1, 0, 0});
  RenderOptions exact, noisy;
  exact.noise = false;
  cv::Mat c0, d0, c1, d1;
  render_view(s, K, T, exact, 1, c0, d0);
  render_view(s, K, T, noisy, 1, c1, d1);
  double sum = 0, sq = 0;
  int n = 0;
  for (int v = 200; v < 280; ++v)
    for (int u = 280; u < 360; ++u) {
      if (std::abs(d0.at<float>(v, u) - 3.0f) > 1e-4f || d1.at<float>(v, u) == 0.f) continue;
      const double e = d1.at<float>(v, u) - d0.at<float>(v, u);
      sum += e;
      sq += e * e;
      ++n;
    }
  ASSERT_GT(n, 5000);
  const double sigma = std::sqrt(sq / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sigma, kinect_axial_sigma(3.0), 0.1 * kinect_axial_sigma(3.0));  // 0.01404 m
  EXPECT_NEAR(sum / n, 0.0, 0.001);
  EXPECT_NEAR(kinect_axial_sigma(3.0), 0.0012 + 0.0019 * 2.6 * 2.6, 1e-15);

  // Nothing outside 0.5-6 m: a camera at one end of a 12 m room sees the far wall as invalid.
  SceneConfig big;
  big.width = 4;
  big.length = 12;
  big.boxes = 0;
  big.landmarks = 0;
  const Scene far = build_scene(big);
  cv::Mat cf, df;
  render_view(far, K, look_along({2.0, 0.3, 1.5}, {0, 1, 0}), exact, 1, cf, df);
  EXPECT_EQ(df.at<float>(240, 320), 0.f);
}

TEST(Generator, SameSeedSameImagesForAnyThreadCount) {
  const Scene& s = room();
  const Intrinsics K = synthetic_intrinsics();
  const Pose T = look_along({2.0, 2.5, 1.4}, {0.3, 1, -0.1});
  RenderOptions opt;
  cv::Mat a_rgb, a_d, b_rgb, b_d, c_rgb, c_d;
  omp_set_num_threads(1);
  render_view(s, K, T, opt, 42, a_rgb, a_d);
  omp_set_num_threads(2);
  render_view(s, K, T, opt, 42, b_rgb, b_d);
  render_view(s, K, T, opt, 43, c_rgb, c_d);
  EXPECT_EQ(cv::norm(a_rgb, b_rgb, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a_d, b_d, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a_d, c_d, cv::NORM_INF), 0.0);  // another noise seed, other noise
}

TEST(Generator, LowLightDarkensTheImage) {
  const Scene& s = room();
  const Intrinsics K = synthetic_intrinsics();
  const Pose T = look_along({2.0, 2.5, 1.4}, {0, 1, 0});
  RenderOptions standard, low;
  standard.noise = low.noise = false;
  low.lighting = 0.35;
  cv::Mat a, ad, b, bd;
  render_view(s, K, T, standard, 1, a, ad);
  render_view(s, K, T, low, 1, b, bd);
  EXPECT_NEAR(cv::mean(b)[0] / cv::mean(a)[0], 0.35, 0.02);
}

TEST(Generator, WritesATumFolderTheReaderOpens) {
  SequenceConfig c;
  c.scene = "room-4x5";
  c.frames = 5;
  c.seed = 9;
  const std::string dir = test::scratch_dir("seq") + "/synthetic";
  const auto stats = generate_sequence(c, dir);
  EXPECT_FALSE(stats.reused);
  EXPECT_TRUE(generate_sequence(c, dir).reused);  // same config: reused
  for (const char* f : {"rgb.txt", "depth.txt", "groundtruth.txt", "intrinsics.txt", "landmarks.txt", "scene.txt"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / f)) << f;
  const Sequence seq = open_dataset(dir);
  EXPECT_EQ(seq.format, "tum");
  ASSERT_EQ(seq.frames.size(), 5u);
  EXPECT_EQ(seq.groundtruth.size(), 5u);
  EXPECT_DOUBLE_EQ(seq.intrinsics.fx, 525.0);
  const RgbdFrame f = load_frame(seq, 2);
  const auto& truth = seq.frames[2].gt_pose;  // the runner's, never the frame's
  ASSERT_TRUE(truth);
  EXPECT_EQ(f.depth.type(), CV_32FC1);
  EXPECT_GT(cv::countNonZero(f.depth), 0.9 * 640 * 480);
  // The stored ground truth is the path the generator rendered from.
  const auto path = make_camera_path(c.trajectory, SceneConfig{4, 5, 3}, c.frames, c.fps, c.seed);
  EXPECT_LT((truth->matrix() - path[2].matrix()).norm(), 1e-6);
}

// render_every k: the frames it renders are byte for byte those of a full render (each frame's image depends
// on its index alone), the others have no image, and the lists and ground truth name every frame, as in full.
TEST(Generator, RenderEveryWritesTheSameFramesAsAFullRenderAndNoOthers) {
  const auto bytes = [](const std::filesystem::path& p) { return test::read_text(p.string()); };
  const auto body = [&](const std::filesystem::path& p) {  // a list without its header (which names the config)
    const std::string text = bytes(p);
    return text.substr(text.find("# timestamp"));
  };
  for (const std::string sensor : {"gaussian", "kinect"}) {
    SequenceConfig c;
    c.scene = "room-4x5";
    c.sensor = sensor;
    c.frames = 7;
    c.seed = 12;
    const std::filesystem::path full = test::scratch_dir(sensor + "_full"), part = test::scratch_dir(sensor + "_part");
    generate_sequence(c, full.string());
    c.render_every = 3;
    generate_sequence(c, part.string());
    EXPECT_EQ(body(full / "rgb.txt"), body(part / "rgb.txt")) << sensor;
    EXPECT_EQ(body(full / "depth.txt"), body(part / "depth.txt")) << sensor;
    EXPECT_EQ(bytes(full / "groundtruth.txt"), bytes(part / "groundtruth.txt")) << sensor;
    const Sequence all = open_dataset(full.string());
    ASSERT_EQ(all.frames.size(), 7u);
    for (size_t i = 0; i < all.frames.size(); ++i)
      for (const auto& image : {all.frames[i].rgb_path, all.frames[i].depth_path}) {
        const auto in_part = part / std::filesystem::relative(image, full);
        if (i % 3 == 0) {
          ASSERT_TRUE(std::filesystem::exists(in_part)) << sensor << " frame " << i;
          EXPECT_EQ(bytes(image), bytes(in_part)) << sensor << " frame " << i << ": " << image;
        } else {
          EXPECT_FALSE(std::filesystem::exists(in_part)) << sensor << " frame " << i << " was rendered";
        }
      }
    DatasetOptions every_third;
    every_third.stride = 3;
    const Sequence read = open_dataset(part.string(), every_third);
    ASSERT_EQ(read.frames.size(), 3u);
    EXPECT_EQ(load_frame(read, 2).depth.size(), cv::Size(640, 480));  // frame 6
  }
}

// The tests' shared sequences (test_support.hpp): while one process holds a sequence's lock (it is
// generating), another that asks for the same sequence waits instead of generating over it, then reuses
// the folder the first one wrote (the same scene.txt inode, sent back through a pipe).
TEST(Generator, ATestSequenceBeingGeneratedIsWaitedForNotReplaced) {
  SequenceConfig c;
  c.scene = "room-4x5";
  c.frames = 2;
  c.seed = 11;
  const std::string name = "lock_check." + std::to_string(::getpid());
  const auto dir = test::synthetic_dir(name);
  const auto inode = [](const std::filesystem::path& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 ? static_cast<unsigned long long>(st.st_ino) : 0ull;
  };
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  const int fd = ::open((dir.string() + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);  // this process "is generating"
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // the other process: returns only once the lock is free and the folder is there
    ::close(fd);     // the inherited descriptor shares the parent's lock; the child takes its own
    const unsigned long long seen = inode(std::filesystem::path(test::synthetic_sequence(c, name)) / "scene.txt");
    ::_exit(::write(pipe_fds[1], &seen, sizeof seen) == sizeof seen ? 0 : 3);
  }
  ::usleep(300 * 1000);
  int status = 0;
  EXPECT_EQ(::waitpid(child, &status, WNOHANG), 0) << "the second process did not wait for the lock";
  EXPECT_FALSE(generate_sequence(c, dir.string()).reused);  // generated here, under the lock
  const unsigned long long written = inode(dir / "scene.txt");
  ::close(fd);  // releases it
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  unsigned long long seen = 0;
  EXPECT_EQ(::read(pipe_fds[0], &seen, sizeof seen), static_cast<ssize_t>(sizeof seen));
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);
  EXPECT_NE(written, 0ull);
  EXPECT_EQ(seen, written) << "the second process replaced the folder instead of reusing it";
  std::filesystem::remove_all(dir);
  std::filesystem::remove(dir.string() + ".lock");
}

// test_support.hpp's ScratchCleanup: a passed test's scratch folders are gone when it ends, a failed
// test's are kept. This test runs itself again in a child process (RGBD_SCRATCH_CHILD names the role the
// child plays) with its own temp dir, once passing and once failing, and looks at what each left.
TEST(Scratch, APassedTestLeavesNoFolderAndAFailedOneKeepsIt) {
  if (const char* role = std::getenv("RGBD_SCRATCH_CHILD")) {
    std::ofstream(test::scratch_dir("out") + "/frame.png") << "written by the child";
    if (std::string(role) == "fail") ADD_FAILURE() << "the failure the parent asked for";
    return;
  }
  const auto self = std::filesystem::read_symlink("/proc/self/exe");
  for (const std::string role : {"pass", "fail"}) {
    const auto tmp = std::filesystem::path(test::scratch_dir(role));
    const std::string command = "RGBD_SCRATCH_CHILD=" + role + " RGBD_BENCH_KEEP_SCRATCH= TMPDIR=" + tmp.string() +
                                " " + self.string() +
                                " --gtest_filter=Scratch.APassedTestLeavesNoFolderAndAFailedOneKeepsIt >/dev/null";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), role == "pass" ? 0 : 1) << role;
    int frames_left = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(tmp))
      frames_left += entry.path().filename() == "frame.png";
    EXPECT_EQ(frames_left, role == "pass" ? 0 : 1) << "the child that was to " << role;
  }
}
