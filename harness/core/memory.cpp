#include "harness/core/memory.hpp"

#include <malloc.h>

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

}  // namespace rgbd
