#pragma once
// Per-stage wall-clock timing. A StageTimes is filled by one thread (one frame or one pair) and merged
// by the runner, so no locking is needed.
#include <time.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace rgbd {

/// Milliseconds per named stage, in the order the stages first ran.
struct StageTimes {
  std::vector<std::pair<std::string, double>> ms;

  void add(const std::string& stage, double milliseconds) {
    for (auto& [name, value] : ms)
      if (name == stage) {
        value += milliseconds;
        return;
      }
    ms.emplace_back(stage, milliseconds);
  }
  void merge(const StageTimes& other) {
    for (const auto& [name, value] : other.ms) add(name, value);
  }
  double total() const {
    double t = 0;
    for (const auto& kv : ms) t += kv.second;
    return t;
  }
};

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// CPU seconds (user + system) the whole process has used: unlike a wall clock it does not grow while other
/// processes hold the cores, so the CI gate compares methods by it on a shared machine.
inline double process_cpu_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

/// Adds the scope's duration to `times` under `stage` when it ends.
class ScopedStage {
 public:
  ScopedStage(StageTimes& times, std::string stage) : times_(times), stage_(std::move(stage)) {}
  ~ScopedStage() { times_.add(stage_, watch_.elapsed_ms()); }
  ScopedStage(const ScopedStage&) = delete;
  ScopedStage& operator=(const ScopedStage&) = delete;

 private:
  StageTimes& times_;
  std::string stage_;
  Stopwatch watch_;
};

}  // namespace rgbd
