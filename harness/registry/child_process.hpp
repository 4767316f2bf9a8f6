#pragma once
// A child process spoken to in lines over its stdin and stdout, for the subprocess protocol of
// docs/external-methods.md. Every read has a deadline, so a hung child cannot hang the harness: the
// caller kills it and starts another. Its stderr is the harness's (a method's log goes to the console).
// Its environment is the harness's with OMP_NUM_THREADS, OPENBLAS_NUM_THREADS and MKL_NUM_THREADS set to
// 1: the harness's worker processes are the only parallelism, as threads are for in-tree methods.
#include <sys/resource.h>
#include <sys/types.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace rgbd {

/// Why a request got no answer: the child exited or was killed, it did not answer in time, or it wrote
/// something that is not one line (the caller decides what counts as garbage).
struct ChildError : std::runtime_error {
  enum class Kind { Died, Timeout };
  Kind kind;
  ChildError(Kind k, const std::string& what) : std::runtime_error(what), kind(k) {}
};

class ChildProcess {
 public:
  /// Starts argv[0] (searched on PATH) with argv; InputError when it cannot start.
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();  ///< closes its stdin, waits up to a second, then kills it
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Writes `line` and a newline, then reads one line back within `timeout_s`; ChildError otherwise.
  std::string request(const std::string& line, double timeout_s);
  /// SIGKILL and reap; idempotent.
  void kill();
  bool running() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }

  /// User + system CPU time the child has used so far, in ms (/proc/PID/stat, 10 ms ticks); after it
  /// exits, what wait4 reported.
  double cpu_ms() const;
  /// The child's peak resident set so far (VmHWM), MiB; after it exits, what wait4 reported.
  double peak_rss_mib() const;

 private:
  std::string exit_description();      ///< reaps an exited child: "exited with status 3", "killed by signal 11"
  void reaped(const ::rusage& usage);  ///< keeps the final peak and CPU time of a reaped child

  pid_t pid_ = -1;
  int in_fd_ = -1, out_fd_ = -1;
  std::string buffer_;  ///< bytes read past the last line
  std::string program_;
  double final_peak_mib_ = 0, final_cpu_ms_ = 0;
};

}  // namespace rgbd
