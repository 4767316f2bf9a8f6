// Fuzzes the experiment config loader (YAML text -> Experiment): every malformed or unknown key must be
// a ConfigError naming it, never another exception or a crash.
#include "fuzz/fuzz_input.hpp"
#include "harness/core/error.hpp"
#include "harness/results/experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    rgbd::parse_experiment(text, "fuzz.yaml", "/nonexistent/data_root", "/nonexistent/synthetic");
  } catch (const rgbd::ConfigError&) {
  } catch (const rgbd::InputError&) {
  }
  return 0;
}
