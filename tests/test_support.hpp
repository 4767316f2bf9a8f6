#pragma once
// Helpers shared by the tests: locating ../shared/datasets (skip with a message on a user's machine,
// fail under CI=true), scratch folders, and small synthetic sequences.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/data_root.hpp"
#include "harness/synth/generator.hpp"

namespace rgbd::test {

inline bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

/// Path of a shared dataset folder, or "" if it is missing.
inline std::string shared_dataset(const std::string& name) {
  const auto path = std::filesystem::path(resolve_data_root()) / name;
  return std::filesystem::is_directory(path) ? path.string() : std::string();
}

/// A whole text file ("" if it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The folder that holds one test's scratch folders. The process id keeps two test runs on one machine
/// (two checkouts, CI beside a developer) apart.
inline std::filesystem::path test_scratch_root(const ::testing::TestInfo& info) {
  return std::filesystem::temp_directory_path() / "rgbd_bench_tests" /
         (std::string(info.test_suite_name()) + "." + info.name() + "." + std::to_string(::getpid()));
}

/// Removes a test's scratch folders when it ends without failing; a failed test's are kept, and named, to be
/// inspected (RGBD_BENCH_KEEP_SCRATCH=1 keeps every test's). Without it every run of the suite left its
/// frames, maps and results in the temp dir, and a machine that runs it often fills its disk.
class ScratchCleanup : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo& info) override {
    const auto root = test_scratch_root(info);
    std::error_code ec;
    if (!std::filesystem::exists(root, ec)) return;
    const char* keep = std::getenv("RGBD_BENCH_KEEP_SCRATCH");
    if (info.result()->Failed() || (keep && std::string(keep) == "1"))
      std::printf("scratch kept: %s\n", root.string().c_str());
    else
      std::filesystem::remove_all(root, ec);
  }
};
// Installed once per test binary, by whichever test file includes this header first.
inline const bool scratch_cleanup_installed = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new ScratchCleanup);
  return true;
}();

/// A fresh, empty scratch folder under the temp dir, unique per test and process; removed when the test passes.
inline std::string scratch_dir(const std::string& name) {
  const auto dir = test_scratch_root(*::testing::UnitTest::GetInstance()->current_test_info()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

/// The folder synthetic_sequence(c, NAME) generates into.
inline std::filesystem::path synthetic_dir(const std::string& name) {
  return std::filesystem::temp_directory_path() / "rgbd_bench_tests" / "synthetic" / name;
}

/// A small synthetic sequence, generated once per config into synthetic_dir(NAME) and reused.
/// Tests that read the same sequence share its folder. CTest runs them in parallel processes, and the
/// generator replaces a folder it finds missing or of another config; so one process generates under an
/// exclusive lock on NAME.lock while the others wait, then find the folder generated and reuse it (without
/// the lock, a second process that had started generating would delete the folder the first is reading).
inline std::string synthetic_sequence(const synth::SequenceConfig& c, const std::string& name) {
  const auto dir = synthetic_dir(name);
  std::filesystem::create_directories(dir.parent_path());
  struct Lock {
    int fd;
    explicit Lock(const std::string& path) : fd(::open(path.c_str(), O_CREAT | O_RDWR, 0644)) {
      if (fd >= 0 && ::flock(fd, LOCK_EX) == 0) return;
      if (fd >= 0) ::close(fd);
      throw InputError(path + ": cannot lock the shared test sequence");
    }
    ~Lock() { ::close(fd); }  // closing releases the lock
  } lock(dir.string() + ".lock");
  synth::generate_sequence(c, dir.string());
  return dir.string();
}

/// The InputError message f throws, or "" if it throws none (other exceptions propagate).
template <typename F>
std::string input_error_message(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// The message of the ConfigError f throws, "" if it throws none.
template <class F>
std::string config_error_message(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// A results table of an experiment with an entry `label` and its sweep of `parameter` over `values`: every
/// row of the plain entry has empty sweep columns, every swept row names the entry, the parameter and its
/// value, and its label is LABEL@PARAMETER=VALUE.
inline void expect_sweep_columns(const CsvTable& t, const std::string& file, const std::string& label,
                                 const std::string& parameter, const std::set<std::string>& values) {
  const int method = t.column("method"), of = t.column("sweep_of"), param = t.column("sweep_parameter"),
            value = t.column("sweep_value");
  ASSERT_GE(of, 0) << file;
  ASSERT_GE(param, 0) << file;
  ASSERT_GE(value, 0) << file;
  std::set<std::string> seen;
  for (const auto& row : t.rows) {
    if (row[method] == label) {
      EXPECT_EQ(row[of] + row[param] + row[value], "") << file;
      continue;
    }
    EXPECT_EQ(row[of], label) << file;
    EXPECT_EQ(row[param], parameter) << file;
    EXPECT_EQ(row[method], label + "@" + parameter + "=" + row[value]) << file;
    seen.insert(row[value]);
  }
  EXPECT_EQ(seen, values) << file;
}

}  // namespace rgbd::test

/// Skips the test (with the reason) when the dataset is missing, unless CI=true, where it fails.
#define REQUIRE_SHARED_DATASET(var, name)                                                   \
  const std::string var = ::rgbd::test::shared_dataset(name);                               \
  if (var.empty()) {                                                                        \
    const std::string why = std::string("shared dataset '") + name + "' not found under " + \
                            ::rgbd::resolve_data_root() + " (set RGBD_BENCH_DATA)";         \
    if (::rgbd::test::running_in_ci()) FAIL() << why << "; CI=true requires it";            \
    GTEST_SKIP() << why;                                                                    \
  }
