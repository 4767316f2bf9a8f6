// Decoding a TUM frame (colour PNG + 16-bit depth PNG) four ways, cycling over every frame of
// ../shared/datasets/tum_fr1_xyz, one thread, in one process: OpenCV's decoder (what the readers call),
// Debian's libspng (when built with it), and the frame cache (harness/io/frame_cache.hpp) warm (entries in the
// page cache) and cold (each entry's pages dropped with posix_fadvise before it is read). Each cache iteration
// includes the key (the source files read and hashed), as a load does. items/s = frames/s.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#ifdef RGBD_BENCH_HAVE_SPNG
#include <spng.h>
#endif

#include "harness/io/data_root.hpp"
#include "harness/io/dataset.hpp"
#include "harness/io/frame_cache.hpp"

namespace {

using rgbd::FrameCache;

const std::vector<std::pair<std::string, std::string>>& frames() {
  static const auto list = [] {
    std::vector<std::pair<std::string, std::string>> f;
    const auto seq = rgbd::open_dataset((std::filesystem::path(rgbd::resolve_data_root()) / "tum_fr1_xyz").string());
    for (const auto& s : seq.frames) f.push_back({s.rgb_path, s.depth_path});
    return f;
  }();
  return list;
}

void BM_OpenCV(benchmark::State& state) {
  size_t i = 0;
  for (auto _ : state) {
    const auto& [rgb, depth] = frames()[i++ % frames().size()];
    benchmark::DoNotOptimize(cv::imread(rgb, cv::IMREAD_COLOR).data);
    benchmark::DoNotOptimize(cv::imread(depth, cv::IMREAD_UNCHANGED).data);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OpenCV)->Unit(benchmark::kMillisecond);

#ifdef RGBD_BENCH_HAVE_SPNG
/// libspng's decode into what cv::imread gives: BGR for colour, host-order 16-bit for depth.
cv::Mat spng_read(const std::string& path, bool depth) {
  std::vector<char> bytes(std::filesystem::file_size(path));
  const int fd = ::open(path.c_str(), O_RDONLY);
  (void)!::pread(fd, bytes.data(), bytes.size(), 0);
  ::close(fd);
  spng_ctx* ctx = spng_ctx_new(0);
  spng_set_png_buffer(ctx, bytes.data(), bytes.size());
  spng_ihdr ihdr{};
  spng_get_ihdr(ctx, &ihdr);
  const int fmt = depth ? SPNG_FMT_RAW : SPNG_FMT_RGB8;
  size_t n = 0;
  spng_decoded_image_size(ctx, fmt, &n);
  cv::Mat m(int(ihdr.height), int(ihdr.width), depth ? CV_16UC1 : CV_8UC3);
  spng_decode_image(ctx, m.data, n, fmt, 0);
  spng_ctx_free(ctx);
  if (depth) {
    auto* d = reinterpret_cast<uint16_t*>(m.data);
    for (size_t k = 0; k < m.total(); ++k) d[k] = uint16_t(d[k] >> 8 | d[k] << 8);  // PNG is big-endian
  } else {
    cv::cvtColor(m, m, cv::COLOR_RGB2BGR);
  }
  return m;
}

void BM_Spng(benchmark::State& state) {
  size_t i = 0, differing = 0;
  for (auto _ : state) {
    const auto& [rgb, depth] = frames()[i++ % frames().size()];
    const cv::Mat c = spng_read(rgb, false), d = spng_read(depth, true);
    benchmark::DoNotOptimize(c.data);
    state.PauseTiming();  // the decodes agree with OpenCV's, checked outside the timed part
    differing += cv::norm(c, cv::imread(rgb, cv::IMREAD_COLOR), cv::NORM_INF) > 0 ||
                 cv::norm(d, cv::imread(depth, cv::IMREAD_UNCHANGED), cv::NORM_INF) > 0;
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["frames_differing"] = double(differing);
}
BENCHMARK(BM_Spng)->Unit(benchmark::kMillisecond);
#endif

/// A cache holding every frame's two entries, in a scratch folder removed when the program ends.
FrameCache& filled_cache() {
  static const struct Scratch {
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("bench_frame_decode." + std::to_string(::getpid()));
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } scratch;  // constructed before the cache, so destroyed after it
  static FrameCache cache = [] {
    std::filesystem::remove_all(scratch.dir);
    return FrameCache(scratch.dir.string(), uint64_t(8) << 30);
  }();
  static bool filled = false;
  if (!filled) {
    for (const auto& [rgb, depth] : frames()) {
      cache.store(*FrameCache::key_of(rgb, cv::IMREAD_COLOR), cv::imread(rgb, cv::IMREAD_COLOR));
      cache.store(*FrameCache::key_of(depth, cv::IMREAD_UNCHANGED), cv::imread(depth, cv::IMREAD_UNCHANGED));
    }
    filled = true;
  }
  return cache;
}

/// Drops the page-cache pages of an entry, so that the next read goes to the disk.
void evict(const FrameCache& cache, const std::string& path, int flags) {
  const std::string entry = cache.folder() + "/" + FrameCache::key_of(path, flags)->file_name();
  const int fd = ::open(entry.c_str(), O_RDONLY);
  ::fdatasync(fd);
  ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED);
  ::close(fd);
}

void BM_Cache(benchmark::State& state) {
  FrameCache& cache = filled_cache();
  const bool cold = state.range(0) == 1;
  size_t i = 0;
  for (auto _ : state) {
    const auto& [rgb, depth] = frames()[i++ % frames().size()];
    if (cold) {
      state.PauseTiming();
      evict(cache, rgb, cv::IMREAD_COLOR);
      evict(cache, depth, cv::IMREAD_UNCHANGED);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(cache.load(*FrameCache::key_of(rgb, cv::IMREAD_COLOR))->data);
    benchmark::DoNotOptimize(cache.load(*FrameCache::key_of(depth, cv::IMREAD_UNCHANGED))->data);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(cold ? "cold (entries not in the page cache)" : "warm");
}
BENCHMARK(BM_Cache)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
