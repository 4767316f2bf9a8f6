// The frame cache (harness/io/frame_cache.hpp): a stored decode reads back bit for bit, a changed file is
// decoded afresh, and a full, unwritable or damaged cache falls back to decoding with one warning.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "harness/io/dataset.hpp"
#include "harness/io/frame_cache.hpp"
#include "harness/io/image_io.hpp"
#include "harness/report/leaderboard.hpp"
#include "test_support.hpp"

namespace rgbd {
namespace {
namespace fs = std::filesystem;

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && a.isContinuous() && b.isContinuous() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

/// A 16-bit depth PNG of a ramp (value v at every pixel plus its column), written to `path`.
void write_depth_png(const std::string& path, uint16_t v) {
  cv::Mat raw(48, 64, CV_16UC1);
  for (int y = 0; y < raw.rows; ++y)
    for (int x = 0; x < raw.cols; ++x) raw.at<uint16_t>(y, x) = uint16_t(v + x + 3 * y);
  ASSERT_TRUE(cv::imwrite(path, raw));
}

Intrinsics small_camera() {
  Intrinsics K;
  K.width = 64, K.height = 48, K.depth_scale = 5000;
  return K;
}

/// Depth PNGs of the given values read through `cache` (each decodes right, cache or not); what was printed.
std::string read_through(FrameCache& cache, const std::string& dir, std::initializer_list<uint16_t> values) {
  testing::internal::CaptureStderr();
  for (uint16_t v : values) {
    const std::string png = dir + "/d" + std::to_string(v) + ".png";
    write_depth_png(png, v);
    EXPECT_FLOAT_EQ(read_depth_image(png, small_camera(), 0, &cache).at<float>(0, 0), float(v) / 5000.f);
  }
  return testing::internal::GetCapturedStderr();
}

// Every frame of fr1/xyz: the stored decode of each colour and depth image reads back equal, byte for byte, to
// cv::imread's decode (the decode the readers used before the cache), and the readers give the same frame
// through the cache as without it.
TEST(FrameCache, EveryFrameOfFr1XyzReadsBackBitIdentical) {
  REQUIRE_SHARED_DATASET(dir, "tum_fr1_xyz");
  const Sequence seq = open_dataset(dir);
  FrameCache cache(test::scratch_dir("cache"), uint64_t(4) << 30);
  ASSERT_GT(seq.frames.size(), 200u);
  for (const auto& f : seq.frames) {
    for (const auto& [path, flags] :
         {std::pair{f.rgb_path, int(cv::IMREAD_COLOR)}, {f.depth_path, int(cv::IMREAD_UNCHANGED)}}) {
      const cv::Mat decoded = cv::imread(path, flags);
      const auto key = FrameCache::key_of(path, flags);
      ASSERT_TRUE(key) << path;
      cache.store(*key, decoded);
      const auto stored = cache.load(*key);
      ASSERT_TRUE(stored) << path;
      ASSERT_TRUE(same_bytes(decoded, *stored)) << path;
    }
  }
  EXPECT_EQ(cache.hits(), 2 * seq.frames.size());
  EXPECT_FALSE(cache.warned());
  // The readers through the cache, on a few frames: the same colour and depth as a decode.
  Sequence cached = seq;
  cached.frame_cache = std::make_shared<FrameCache>(cache.folder(), uint64_t(4) << 30);
  for (size_t i : {size_t(0), seq.frames.size() / 2, seq.frames.size() - 1}) {
    const RgbdFrame a = load_frame(seq, i), b = load_frame(cached, i);
    EXPECT_TRUE(same_bytes(a.bgr, b.bgr)) << i;
    EXPECT_TRUE(same_bytes(a.depth, b.depth)) << i;
  }
  EXPECT_EQ(cached.frame_cache->hits(), 6u);
}

// A file rewritten with other content (the same size) gets a key of its own: decoded afresh, never the old entry.
TEST(FrameCache, AChangedFileIsDecodedAgain) {
  const std::string dir = test::scratch_dir("data"), png = dir + "/d.png";
  write_depth_png(png, 1000);
  auto cache = std::make_shared<FrameCache>(dir + "/cache", uint64_t(1) << 30);
  const cv::Mat first = read_depth_image(png, small_camera(), 0, cache.get());
  EXPECT_EQ(cache->misses(), 1u);
  EXPECT_FLOAT_EQ(read_depth_image(png, small_camera(), 0, cache.get()).at<float>(0, 0), 0.2f);
  EXPECT_EQ(cache->hits(), 1u);
  write_depth_png(png, 2000);
  const cv::Mat second = read_depth_image(png, small_camera(), 0, cache.get());
  EXPECT_EQ(cache->hits(), 1u) << "the old entry was served for new content";
  EXPECT_FLOAT_EQ(second.at<float>(0, 0), 0.4f);
  EXPECT_FALSE(same_bytes(first, second));
}

// A damaged entry (cut short) is a miss: the frame is decoded again and stored whole.
TEST(FrameCache, ADamagedEntryIsDecodedAgain) {
  const std::string dir = test::scratch_dir("data"), png = dir + "/d.png";
  write_depth_png(png, 500);
  FrameCache cache(dir + "/cache", uint64_t(1) << 30);
  const auto key = FrameCache::key_of(png, cv::IMREAD_UNCHANGED);
  ASSERT_TRUE(key);
  cache.store(*key, cv::imread(png, cv::IMREAD_UNCHANGED));
  const fs::path entry = fs::path(cache.folder()) / key->file_name();
  fs::resize_file(entry, fs::file_size(entry) - 10);
  EXPECT_FALSE(cache.load(*key));
  EXPECT_FLOAT_EQ(read_depth_image(png, small_camera()).at<float>(1, 1), float(500 + 1 + 3) / 5000.f);
}

// A cache at its size limit stores nothing more, warns once, and every frame still decodes.
TEST(FrameCache, AFullCacheFallsBackToDecodingWithOneWarning) {
  const std::string dir = test::scratch_dir("data");
  auto cache = std::make_shared<FrameCache>(dir + "/cache", 1000);  // smaller than one entry
  const std::string err = read_through(*cache, dir, {100, 200, 300});
  EXPECT_NE(err.find("frame cache " + dir + "/cache: full"), std::string::npos) << err;
  EXPECT_EQ(err.find("warning"), err.rfind("warning")) << "more than one warning: " << err;
  EXPECT_TRUE(cache->warned());
  EXPECT_EQ(cache->hits(), 0u);
  EXPECT_FALSE(fs::exists(dir + "/cache") && !fs::is_empty(dir + "/cache"));
}

// A folder that cannot be written (its parent is a file here, so that it holds for root too; read-only modes
// when not root) falls back to decoding with one warning.
TEST(FrameCache, AnUnwritableFolderFallsBackToDecodingWithOneWarning) {
  const std::string dir = test::scratch_dir("data");
  std::ofstream(dir + "/not_a_folder") << "x";
  std::vector<std::string> folders = {dir + "/not_a_folder/cache"};
  if (::geteuid() != 0) {
    fs::create_directories(dir + "/read_only");
    fs::permissions(dir + "/read_only", fs::perms::owner_read | fs::perms::owner_exec);
    folders.push_back(dir + "/read_only");
  }
  for (const auto& folder : folders) {
    FrameCache cache(folder, uint64_t(1) << 30);
    const std::string err = read_through(cache, dir, {100, 200});
    EXPECT_NE(err.find("frame cache " + folder + ": cannot write"), std::string::npos) << err;
    EXPECT_EQ(err.find("warning"), err.rfind("warning")) << "more than one warning: " << err;
  }
  if (::geteuid() != 0) fs::permissions(dir + "/read_only", fs::perms::owner_all);
}

// The leaderboard's fps always include the load stage; its footnote says whether that stage decoded the images or
// read them back from the cache (runs.csv load_cached_fraction), and says nothing for runs that do not record it.
TEST(FrameCache, TheLeaderboardSaysWhetherItsFpsDecoded) {
  auto board = [](std::initializer_list<double> cached) {
    std::vector<LeaderboardRow> rows;
    for (double c : cached) {
      LeaderboardRow r;
      r.method = "m" + std::to_string(rows.size()), r.dataset = "d", r.ate_m = 0.01, r.frames_per_s = {{1, 2.0}};
      r.speedup = r.speedup_lo = r.speedup_hi = NAN, r.heap_mib = 1, r.child_rss_mib = NAN, r.load_cached = c;
      rows.push_back(r);
    }
    return format_leaderboard(rows);
  };
  EXPECT_NE(board({1.0, 1.0})
                .find("* fps: frames / wall time, the load stage included; its frames read from the frame cache"),
            std::string::npos)
      << board({1.0, 1.0});
  EXPECT_NE(board({0.0}).find("its frames decoded inside the cells"), std::string::npos) << board({0.0});
  EXPECT_NE(board({0.0, 1.0}).find("where runs.csv's load_cached_fraction says so"), std::string::npos);
  EXPECT_EQ(board({NAN}).find("* fps"), std::string::npos) << board({NAN});
}

}  // namespace
}  // namespace rgbd
