#pragma once
// Frames decoded once: the images a decode gives (cv::imread's array, before any conversion), kept as raw
// arrays in a declared cache folder and shared by every cell of a run and by later runs. An entry is keyed by
// the source file's size, modification time and content hash (XXH3-128 of its bytes, read on every lookup),
// so an edited or replaced image is decoded afresh. Reading an entry back gives the array the decode gave,
// byte for byte (tests: FrameCache.*, and every frame of ../shared/datasets/tum_fr1_xyz).
//
// Why a cache and not a faster decoder: Debian's libspng decodes fr1/xyz's frames no faster than OpenCV's
// libpng (both are bounded by zlib's inflate), while reading a raw entry back costs a fraction of either
// (`bench_frame_decode`, README "Benchmarks"). Entries are read with pread into the array, not mapped: on the
// 2-vCPU machine here a mapping's page faults cost more than the copy a read makes.
//
// A folder that cannot be created or written, or one that reached its size limit, is not an error: the
// frame is decoded as without a cache, and one warning per cache says why.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace rgbd {

struct FrameCacheKey {
  uint64_t size = 0;                  ///< the source file's bytes
  int64_t mtime_ns = 0;               ///< its modification time
  uint64_t hash_hi = 0, hash_lo = 0;  ///< XXH3-128 of its bytes
  int flags = 0;                      ///< the cv::imread flags the entry was decoded with
  std::string file_name() const;      ///< the entry's name in the folder
};

class FrameCache {
 public:
  /// A cache in `folder` holding at most `limit_bytes` of entries (created on the first store).
  FrameCache(std::string folder, uint64_t limit_bytes);

  /// The key of the image at `path` for decode flags `flags`; nullopt if the file cannot be read (the
  /// decoder then says why).
  static std::optional<FrameCacheKey> key_of(const std::string& path, int flags);
  /// The array stored under `key`; nullopt when absent or unreadable (a damaged entry is decoded again).
  std::optional<cv::Mat> load(const FrameCacheKey& key);
  /// Stores a decoded array (written to a temporary name, then renamed). Full or unwritable: nothing is
  /// stored and the first such call prints one warning.
  void store(const FrameCacheKey& key, const cv::Mat& image);

  const std::string& folder() const { return folder_; }
  uint64_t limit_bytes() const { return limit_bytes_; }
  uint64_t used_bytes() const { return used_; }
  size_t hits() const { return hits_; }      ///< loads answered from the folder
  size_t misses() const { return misses_; }  ///< loads that found no entry
  bool warned() const { return warned_; }    ///< a store was refused (full or unwritable)

 private:
  void refuse(const std::string& why);
  void count_existing();

  std::string folder_;
  uint64_t limit_bytes_;
  std::once_flag counted_;
  std::atomic<uint64_t> used_{0};
  std::atomic<size_t> hits_{0}, misses_{0};
  std::atomic<bool> warned_{false};
};

/// Where the command line keeps its cache: $RGBD_BENCH_CACHE, else $XDG_CACHE_HOME/rgbd-bench, else
/// ~/.cache/rgbd-bench; "" when none of them is set.
std::string default_cache_folder();

}  // namespace rgbd
