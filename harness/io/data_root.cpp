#include "harness/io/data_root.hpp"

#include <cstdlib>
#include <filesystem>

namespace rgbd {

std::string resolve_data_root(const std::string& explicit_root) {
  if (!explicit_root.empty()) return explicit_root;
  if (const char* env = std::getenv("RGBD_BENCH_DATA"); env && *env) return env;
  return (std::filesystem::path(RGBD_BENCH_SOURCE_DIR) / ".." / "shared" / "datasets").lexically_normal().string();
}

}  // namespace rgbd
