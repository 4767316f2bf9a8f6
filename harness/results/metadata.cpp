#include "harness/results/metadata.hpp"

#include <gnu/libc-version.h>
#include <malloc.h>
#include <sys/utsname.h>
#include <filesystem>

#include <omp.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <thread>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>
#include <opencv2/core/utility.hpp>
#include <opencv2/core/version.hpp>

#include "harness/core/eigen_kernels.hpp"
#include "harness/io/command.hpp"
#include "harness/results/results_schema.hpp"

namespace rgbd {
namespace {

/// What a command prints, without its trailing line break ("" when it fails).
std::string command_line_output(const std::string& cmd) {
  std::string out = run_command(cmd).out;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// The first processor's "model name", "cpu family", "model" and the instruction sets that choose library
// kernels (Embree, OpenCV's dispatch): "AMD EPYC" alone names two generations of different speed and ISA.
nlohmann::json cpu_description() {
  nlohmann::json j;
  j["model"] = "unknown";
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  auto value = [&] { return line.substr(line.find(':') + 2); };
  while (std::getline(in, line)) {
    if (line.empty()) break;  // the end of the first processor's block
    if (line.rfind("model name", 0) == 0)
      j["model"] = value();
    else if (line.rfind("cpu family", 0) == 0)
      j["family"] = value();
    else if (line.rfind("model\t", 0) == 0)
      j["model_number"] = value();
    else if (line.rfind("flags", 0) == 0) {
      std::string simd;
      const std::string flags = " " + value() + " ";
      for (const char* f : {"sse4_2", "avx", "avx2", "fma", "avx512f", "avx512bw", "avx512vl"})
        if (flags.find(std::string(" ") + f + " ") != std::string::npos)
          simd += (simd.empty() ? "" : " ") + std::string(f);
      j["simd"] = simd;
      j["flags"] = value();  // all of them: two parts with the same SIMD list still differ in their extensions
    }
  }
  return j;
}

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

/// What chooses floating-point kernels besides our own compiled code (tests/machine_independence.sh runs
/// with each of these changed): the C library (libm's ifuncs), OpenCV's dispatch as it stands in this
/// process, the BLAS/LAPACK behind Debian's alternatives, the variables that steer them, and the kernel.
nlohmann::json numeric_environment() {
  nlohmann::json j;
  j["glibc"] = gnu_get_libc_version();
  j["opencv_cpu_features"] = cv::getCPUFeaturesLine();  // '*': dispatched; '?': built, not available here
  // Eigen's product blocking: the pinned cache sizes it uses, and the CPU's own that it would otherwise.
  std::ptrdiff_t l1, l2, l3;
  native_eigen_cache_sizes(l1, l2, l3);
  j["eigen_cache_sizes"] = {{"pinned", {Eigen::l1CacheSize(), Eigen::l2CacheSize(), Eigen::l3CacheSize()}},
                            {"cpu", {l1, l2, l3}}};
  std::error_code ec;
  for (const auto& [key, link] : {std::pair{"blas", "/usr/lib/x86_64-linux-gnu/libblas.so.3"},
                                  std::pair{"lapack", "/usr/lib/x86_64-linux-gnu/liblapack.so.3"}}) {
    const auto target = std::filesystem::canonical(link, ec);
    j[key] = ec ? std::string("not found: ") + link : target.string();
  }
  for (const char* e : {"OPENCV_CPU_DISABLE", "OPENBLAS_CORETYPE", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS",
                        "LD_LIBRARY_PATH", "GLIBC_TUNABLES"})
    j["env"][e] = env_or_empty(e);
  struct utsname u {};
  if (::uname(&u) == 0) j["kernel"] = std::string(u.release);
  return j;
}

}  // namespace

nlohmann::json apply_allocator_settings(const AllocatorSettings& s) {
  nlohmann::json j;
  if (s.trim_threshold) mallopt(M_TRIM_THRESHOLD, int(*s.trim_threshold));
  if (s.mmap_threshold) mallopt(M_MMAP_THRESHOLD, int(*s.mmap_threshold));
  j["allocator"] = "glibc malloc";
  j["trim_threshold"] =
      s.trim_threshold ? nlohmann::json(*s.trim_threshold) : nlohmann::json("glibc default (dynamic)");
  j["mmap_threshold"] =
      s.mmap_threshold ? nlohmann::json(*s.mmap_threshold) : nlohmann::json("glibc default (dynamic)");
  for (const char* e :
       {"MALLOC_TRIM_THRESHOLD_", "MALLOC_MMAP_THRESHOLD_", "MALLOC_ARENA_MAX", "GLIBC_TUNABLES", "LD_PRELOAD"})
    j["env"][e] = env_or_empty(e);
  j["note"] = "every method of an experiment runs in the same process under these settings";
  return j;
}

nlohmann::json build_metadata(const Experiment& ex, const nlohmann::json& allocator, const std::string& command_line,
                              const std::string& data_root) {
  nlohmann::json m;
  const std::string src = RGBD_BENCH_SOURCE_DIR;
  m["experiment"] = ex.name;
  m["results_schema_version"] = kResultsSchemaVersion;  // results/SCHEMA.md
  m["git"]["revision"] = command_line_output("git -C '" + src + "' rev-parse HEAD 2>/dev/null");
  // Uncommitted changes outside the committed reference results: a reproduction run rewrites results/ and
  // paper/REPRODUCTION.md as it goes, which says nothing about the code that ran.
  m["git"]["dirty"] = !command_line_output("git -C '" + src +
                                           "' status --porcelain --untracked-files=no -- . ':(exclude)results' "
                                           "':(exclude)paper/REPRODUCTION.md' 2>/dev/null")
                           .empty();
  m["git"]["dirty_ignores"] = "results/, paper/REPRODUCTION.md";
  m["compiler"] = std::string(__VERSION__);
#ifdef NDEBUG
  m["build_type"] = "Release (NDEBUG)";
#else
  m["build_type"] = "Debug (asserts on)";
#endif
  m["libraries"]["opencv"] = CV_VERSION;
  m["libraries"]["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                            std::to_string(EIGEN_MINOR_VERSION);
  m["libraries"]["openmp"] = _OPENMP;
  m["libraries"]["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                    std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                    std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  m["libraries"]["debian_packages"] = command_line_output(
      "dpkg-query -W -f='${Package}=${Version} ' libopencv-dev libpcl-dev libopen3d-dev libcgal-dev libembree-dev "
      "libassimp-dev "
      "libeigen3-dev libyaml-cpp-dev 2>/dev/null");
  m["cpu"] = cpu_description();
  m["cpu"]["hardware_threads"] = std::thread::hardware_concurrency();
  m["numeric_environment"] = numeric_environment();
  m["threads"] = ex.threads;
  m["opencv_internal_threads"] = 1;
  m["omp_wait_policy"] = env_or_empty("OMP_WAIT_POLICY");
  m["repeats"] = ex.repeats;
  m["seed"] = ex.seed;
  m["allocator"] = allocator;
  // Relative to the repository root where it can be (../shared/datasets by default), so that committed
  // reference runs name no path of the machine that made them.
  {
    std::error_code ec;
    const auto rel = std::filesystem::relative(data_root, RGBD_BENCH_SOURCE_DIR, ec);
    m["data_root"] = !ec && !rel.empty() && rel.string().rfind("../..", 0) != 0 ? rel.string() : data_root;
  }
  m["command_line"] = command_line;
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  m["host"] = host;
  const std::time_t now = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  m["started_utc"] = when;
  m["config"] = ex.source_text;
  return m;
}

}  // namespace rgbd
