// The pieces a method outside the tree crosses (docs/external-methods.md), against known answers: command
// splitting and quoting, results labels, the protocol's exact number round trip, the rigidity check, the
// contiguous split of frames over workers, the child-process line channel (an echo, a hang past its
// deadline, a death with its status), the heap peak sampler, and Eigen's pinned product blocking.
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "harness/core/eigen_kernels.hpp"
#include "harness/core/error.hpp"
#include "harness/core/memory.hpp"
#include "harness/core/partition.hpp"
#include "harness/registry/child_process.hpp"
#include "harness/registry/exec_protocol.hpp"
#include "harness/registry/plugin_method.hpp"

using namespace rgbd;

TEST(ExternalCommand, SplitsLikeAShellAndJoinsBackToTheSameWords) {
  EXPECT_EQ(split_command("python3 my method.py"), (std::vector<std::string>{"python3", "my", "method.py"}));
  EXPECT_EQ(split_command("a 'b c' \"d \\\"e\\\"\" f\\ g"), (std::vector<std::string>{"a", "b c", "d \"e\"", "f g"}));
  EXPECT_EQ(split_command("  x\t''  "), (std::vector<std::string>{"x", ""}));
  for (const auto& words :
       std::vector<std::vector<std::string>>{{"a"}, {"it's", "two words", ""}, {"back\\slash", "q\"uote"}})
    EXPECT_EQ(split_command(join_command(words)), words);
  EXPECT_THROW(split_command("a 'open"), ConfigError);
  EXPECT_THROW(split_command("   "), ConfigError);
}

TEST(ExternalCommand, DefaultLabelsAreFileStemsWithoutPathSeparators) {
  EXPECT_EQ(default_method_label("sift_projection"), "sift_projection");
  EXPECT_EQ(default_method_label("plugin:/opt/x/libplugin_icp.so"), "plugin_icp");
  EXPECT_EQ(default_method_label("plugin:build/libfoo.so.1"), "foo");
  EXPECT_EQ(default_method_label("exec:python3 examples/python_open3d/rgbd_odometry.py --fast"), "rgbd_odometry");
  EXPECT_EQ(default_method_label("exec:/usr/local/bin/my-method --x"), "my-method");
}

TEST(ExternalCommand, PluginKeysKeepTheWrittenPathAndNeverSearchTheLibraryPath) {
  EXPECT_EQ(plugin_key("build-icp/../build-icp/libplugin_icp.so"), "plugin:build-icp/libplugin_icp.so");
  EXPECT_EQ(plugin_key("libplugin_icp.so"), "plugin:./libplugin_icp.so");  // dlopen reads this file
  EXPECT_EQ(plugin_key("/opt/m/libm.so"), "plugin:/opt/m/libm.so");
}

TEST(ExternalProtocol, PosesAndIntrinsicsCrossBitForBit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 200; ++i) {
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 1e-3;
    const std::string line = protocol::to_json(T).dump();
    const Pose back = protocol::pose_from_json(nlohmann::json::parse(line), "test");
    ASSERT_TRUE((back.matrix().array() == T.matrix().array()).all()) << line;
  }
  Intrinsics K;
  K.fx = 517.306408, K.cx = 318.643040, K.distortion = {0.262383, -0.953104, -0.005358, 0.002628, 1.163314};
  const Intrinsics back = protocol::intrinsics_from_json(nlohmann::json::parse(protocol::to_json(K).dump()));
  EXPECT_EQ(back.fx, K.fx);
  EXPECT_EQ(back.cx, K.cx);
  EXPECT_EQ(back.distortion, K.distortion);
  EXPECT_THROW(protocol::pose_from_json(nlohmann::json::parse("[1,2,3]"), "test"), InputError);
  EXPECT_THROW(protocol::parse_answer("ok", "register_pair"), InputError);
}

TEST(ExternalProtocol, RigidityAcceptsFloatRotationsAndRefusesScaleAndReflection) {
  Pose T = Pose::Identity();
  EXPECT_EQ(protocol::rigidity_error(T), "");
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix().cast<float>().cast<double>();
  EXPECT_EQ(protocol::rigidity_error(T), "");  // float precision: ~1e-7
  Pose scaled = Pose::Identity();
  scaled.matrix()(0, 0) = 1.01;
  EXPECT_NE(protocol::rigidity_error(scaled).find("|R^T R - I|"), std::string::npos);
  Pose mirror = Pose::Identity();
  mirror.matrix()(2, 2) = -1;
  EXPECT_NE(protocol::rigidity_error(mirror).find("reflection"), std::string::npos);
  Pose projective = Pose::Identity();
  projective.matrix()(3, 0) = 0.5;
  EXPECT_NE(protocol::rigidity_error(projective).find("last row"), std::string::npos);
}

TEST(ExternalWorkers, ContiguousChunksCoverEveryIndexOnceInOrder) {
  for (size_t n : {0, 1, 2, 7, 233})
    for (size_t parts = 1; parts <= 5; ++parts) {
      size_t next = 0;
      for (size_t k = 0; k < parts; ++k) {
        const auto [b, e] = contiguous_chunk(n, parts, k);
        EXPECT_EQ(b, next);
        EXPECT_LE(e - b, n / parts + 1);
        next = e;
      }
      EXPECT_EQ(next, n);
    }
}

TEST(ExternalChild, AnswersALineMeetsItsDeadlineAndReportsHowItDied) {
  ChildProcess echo({"sh", "-c", "while read x; do echo \"got $x\"; done"});
  EXPECT_EQ(echo.request("one", 5), "got one");
  EXPECT_EQ(echo.request("two", 5), "got two");

  ChildProcess hang(
      {"sh", "-c", "read x; exec sleep 30"});  // exec: the kill reaches the sleep, no orphan holds the output
  Stopwatch w;
  try {
    hang.request("x", 0.3);
    FAIL() << "no timeout";
  } catch (const ChildError& e) {
    EXPECT_EQ(e.kind, ChildError::Kind::Timeout);
    EXPECT_NE(std::string(e.what()).find("did not answer within 0.3 s"), std::string::npos);
  }
  EXPECT_LT(w.elapsed_ms(), 5000);
  EXPECT_FALSE(hang.running());

  ChildProcess dies({"sh", "-c", "read x; exit 3"});
  try {
    dies.request("x", 5);
    FAIL() << "no error";
  } catch (const ChildError& e) {
    EXPECT_EQ(e.kind, ChildError::Kind::Died);
    EXPECT_NE(std::string(e.what()).find("exited with status 3"), std::string::npos);
  }
  try {
    ChildProcess missing({"/nonexistent/program"});
    FAIL() << "started a program that does not exist";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start '/nonexistent/program'"), std::string::npos);
  }
}

TEST(ExternalChild, TheChildsLibrariesGetOneThread) {
  ChildProcess env({"sh", "-c", "read x; echo \"$OMP_NUM_THREADS $OPENBLAS_NUM_THREADS\""});
  EXPECT_EQ(env.request("", 5), "1 1");
}

#if defined(__SANITIZE_ADDRESS__)
#define RGBD_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RGBD_ASAN 1
#endif
#endif

TEST(HeapPeak, SeesAnAllocationThatIsFreedBeforeStop) {
#ifdef RGBD_ASAN
  GTEST_SKIP() << "AddressSanitizer's allocator keeps no glibc arena statistics (mallinfo2 reads zero)";
#endif
  HeapPeakSampler sampler;
  {
    std::vector<char> block(64 << 20, 1);  // 64 MiB, touched
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  const double peak = sampler.stop();
  EXPECT_GE(peak, 63.0);
  EXPECT_LT(peak, 80.0);
}

// ------------------------------------------------------------------ Eigen's product blocking, pinned

TEST(EigenKernels, CacheSizesArePinnedAtLoadWhateverTheCpuSays) {
  EXPECT_EQ(Eigen::l1CacheSize(), kEigenL1);  // pinned before main (a program linking rgbd_method)
  EXPECT_EQ(Eigen::l2CacheSize(), kEigenL2);
  EXPECT_EQ(Eigen::l3CacheSize(), kEigenL3);
  Eigen::setCpuCacheSizes(48 * 1024, 1024 * 1024, 32 * 1024 * 1024);  // what a family 26 part reports
  pin_eigen_cache_sizes();
  EXPECT_EQ(Eigen::l1CacheSize(), kEigenL1);
}

TEST(EigenKernels, TheBlockingIsWhatChangesAProductsLastBits) {
  // The Umeyama fit's covariance, a 3 x N by N x 3 product in float, under the two L1 sizes: the sum over
  // N is split at different lengths, so the bits differ; with the pin both machines take the first.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2, 2);
  Eigen::Matrix3Xf a(3, 4800), b(3, 4800);
  for (int i = 0; i < a.size(); ++i) a.data()[i] = u(rng), b.data()[i] = u(rng);
  auto product = [&](std::ptrdiff_t l1) {
    Eigen::setCpuCacheSizes(l1, kEigenL2, kEigenL3);
    return Eigen::Matrix3f(a * b.transpose());
  };
  const Eigen::Matrix3f at_32k = product(32 * 1024), at_48k = product(48 * 1024), again = product(32 * 1024);
  pin_eigen_cache_sizes();
  EXPECT_TRUE((at_32k.array() == again.array()).all());
  EXPECT_FALSE((at_32k.array() == at_48k.array()).all()) << "the blocking no longer changes this product";
}
