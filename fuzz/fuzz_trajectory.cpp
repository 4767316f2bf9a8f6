// Fuzzes the TUM trajectory reader (groundtruth.txt, estimates) and formats back what it read.
#include <iostream>

#include "fuzz/fuzz_input.hpp"
#include "harness/core/error.hpp"
#include "harness/io/trajectory_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (std::cerr.rdbuf(nullptr), true);  // the reader's per-line warnings
  (void)quiet;
  const std::string path = rgbd::fuzz::write_input(data, size, ".txt");
  try {
    const auto trajectory = rgbd::read_tum_trajectory(path);
    rgbd::format_tum_trajectory(trajectory);
  } catch (const rgbd::InputError&) {
  }
  return 0;
}
