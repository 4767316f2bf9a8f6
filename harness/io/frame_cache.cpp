#include "harness/io/frame_cache.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <xxhash.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <thread>
#include <vector>

namespace rgbd {
namespace fs = std::filesystem;
namespace {

/// An entry: this header, then the array's rows one after another (no padding).
struct EntryHeader {
  char magic[8] = {'R', 'G', 'B', 'D', 'F', 'C', '1', '\0'};
  int32_t rows = 0, cols = 0, type = 0, flags = 0;
  uint64_t source_size = 0;
  uint64_t hash_hi = 0, hash_lo = 0;
};
static_assert(sizeof(EntryHeader) == 48, "the entry header is part of the cache's file format");

/// The whole of `n` bytes at `offset`, retrying short reads; false on an error or end of file.
bool read_fully(int fd, void* buf, size_t n, off_t offset) {
  auto* p = static_cast<char*>(buf);
  while (n > 0) {
    const ssize_t got = ::pread(fd, p, n, offset);
    if (got <= 0) return false;
    p += got, n -= size_t(got), offset += got;
  }
  return true;
}

bool write_fully(int fd, const void* buf, size_t n) {
  const auto* p = static_cast<const char*>(buf);
  while (n > 0) {
    const ssize_t put = ::write(fd, p, n);
    if (put <= 0) return false;
    p += put, n -= size_t(put);
  }
  return true;
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string FrameCacheKey::file_name() const {
  char name[96];
  std::snprintf(name, sizeof name, "%016llx%016llx-%llu-%lld-f%d.raw", (unsigned long long)hash_hi,
                (unsigned long long)hash_lo, (unsigned long long)size, (long long)mtime_ns, flags);
  return name;
}

FrameCache::FrameCache(std::string folder, uint64_t limit_bytes)
    : folder_(std::move(folder)), limit_bytes_(limit_bytes) {}

std::optional<FrameCacheKey> FrameCache::key_of(const std::string& path, int flags) {
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  struct stat st {};
  if (f.fd < 0 || ::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  std::vector<char> bytes(size_t(st.st_size));
  if (!bytes.empty() && !read_fully(f.fd, bytes.data(), bytes.size(), 0)) return std::nullopt;
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  FrameCacheKey key;
  key.size = uint64_t(st.st_size);
  key.mtime_ns = int64_t(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
  key.hash_hi = h.high64, key.hash_lo = h.low64;
  key.flags = flags;
  return key;
}

std::optional<cv::Mat> FrameCache::load(const FrameCacheKey& key) {
  Fd f{::open((fs::path(folder_) / key.file_name()).c_str(), O_RDONLY | O_CLOEXEC)};
  EntryHeader h;
  struct stat st {};
  const bool header = f.fd >= 0 && ::fstat(f.fd, &st) == 0 && read_fully(f.fd, &h, sizeof h, 0);
  if (!header || std::memcmp(h.magic, EntryHeader{}.magic, 8) != 0 || h.source_size != key.size ||
      h.hash_hi != key.hash_hi || h.hash_lo != key.hash_lo || h.flags != key.flags || h.rows <= 0 || h.cols <= 0) {
    ++misses_;
    return std::nullopt;
  }
  cv::Mat image(h.rows, h.cols, h.type);
  const size_t bytes = image.total() * image.elemSize();
  if (uint64_t(st.st_size) != sizeof h + bytes || !read_fully(f.fd, image.data, bytes, sizeof h)) {
    ++misses_;
    return std::nullopt;
  }
  ++hits_;
  return image;
}

void FrameCache::count_existing() {
  std::error_code ec;
  uint64_t used = 0;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".raw") used += it->file_size(ec);
  used_ = used;
}

void FrameCache::refuse(const std::string& why) {
  if (!warned_.exchange(true))
    std::cerr << "warning: frame cache " << folder_ << ": " << why << "; frames are decoded without it\n";
}

void FrameCache::store(const FrameCacheKey& key, const cv::Mat& image) {
  if (warned_) return;  // full or unwritable: decode from here on, as said once
  std::call_once(counted_, [&] { count_existing(); });
  const cv::Mat dense = image.isContinuous() ? image : image.clone();
  EntryHeader h;
  h.rows = dense.rows, h.cols = dense.cols, h.type = dense.type(), h.flags = key.flags;
  h.source_size = key.size, h.hash_hi = key.hash_hi, h.hash_lo = key.hash_lo;
  const size_t bytes = dense.total() * dense.elemSize();
  if (used_ + sizeof h + bytes > limit_bytes_) {
    refuse("full (" + std::to_string(used_ >> 20) + " of " + std::to_string(limit_bytes_ >> 20) +
           " MiB; raise --cache-limit or empty the folder)");
    return;
  }
  std::error_code ec;
  fs::create_directories(folder_, ec);
  const fs::path final_path = fs::path(folder_) / key.file_name();
  const std::string tmp = final_path.string() + ".tmp." + std::to_string(::getpid()) + "." +
                          std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  int error = 0;
  {
    Fd f{::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)};
    if (f.fd < 0 || !write_fully(f.fd, &h, sizeof h) || !write_fully(f.fd, dense.data, bytes))
      error = errno ? errno : EIO;
  }
  if (!error && ::rename(tmp.c_str(), final_path.c_str()) != 0) error = errno;
  if (error) {
    ::unlink(tmp.c_str());
    refuse("cannot write " + final_path.string() + " (" + std::strerror(error) + ")");
    return;
  }
  used_ += sizeof h + bytes;
}

std::string default_cache_folder() {
  if (const char* c = std::getenv("RGBD_BENCH_CACHE"); c && *c) return c;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "rgbd-bench").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "rgbd-bench").string();
  return "";
}

}  // namespace rgbd
