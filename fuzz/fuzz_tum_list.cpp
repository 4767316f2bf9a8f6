// Fuzzes the TUM list reader (rgb.txt, depth.txt) and associate.py's association on what it read.
#include "fuzz/fuzz_input.hpp"
#include "harness/core/error.hpp"
#include "harness/io/tum_lists.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rgbd::fuzz::write_input(data, size, ".txt");
  try {
    const auto entries = rgbd::read_tum_list(path, 1);
    std::vector<double> stamps;
    for (const auto& e : entries) stamps.push_back(e.stamp);
    rgbd::associate(stamps, stamps, 0.0, 0.02);
    rgbd::associate(stamps, stamps, 0.013, 0.02);
  } catch (const rgbd::InputError&) {
  }
  return 0;
}
