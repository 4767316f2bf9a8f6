#include "harness/core/memory.hpp"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>

namespace rgbd {
namespace {

/// A "VmXXX:   1234 kB" line of /proc/self/status in MiB.
std::optional<double> status_mib(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = std::string(field) + ":";
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(key.size())) / 1024.0;
  return std::nullopt;
}

}  // namespace

MemoryProbe MemoryProbe::start() {
  MemoryProbe p;
  malloc_trim(0);
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  p.peak_reset = bool(clear);
  p.start_rss_mib = status_mib("VmRSS").value_or(0.0);
  return p;
}

std::optional<double> MemoryProbe::peak_rss_mib() const { return status_mib("VmHWM"); }

namespace {
double live_heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return double(m.uordblks) + double(m.hblkhd);
}
}  // namespace

HeapPeakSampler::HeapPeakSampler() : start_bytes_(live_heap_bytes()) {
  peak_bytes_ = start_bytes_;
  thread_ = std::thread([this] {
    while (running_) {
      const double now = live_heap_bytes();
      if (now > peak_bytes_) peak_bytes_ = now;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
}

HeapPeakSampler::~HeapPeakSampler() { stop(); }

double HeapPeakSampler::stop() {
  if (running_.exchange(false)) {
    thread_.join();
    const double now = live_heap_bytes();
    if (now > peak_bytes_) peak_bytes_ = now;
  }
  return std::max(0.0, peak_bytes_ - start_bytes_) / (1024.0 * 1024.0);
}

}  // namespace rgbd
