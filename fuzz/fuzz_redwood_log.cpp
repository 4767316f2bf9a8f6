// Fuzzes the Redwood / Open3D .log trajectory reader.
#include "fuzz/fuzz_input.hpp"
#include "harness/core/error.hpp"
#include "harness/io/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rgbd::fuzz::write_input(data, size, ".log");
  try {
    rgbd::read_redwood_log(path);
  } catch (const rgbd::InputError&) {
  }
  return 0;
}
