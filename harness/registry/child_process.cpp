#include "harness/registry/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

#include "harness/core/error.hpp"

extern char** environ;

namespace rgbd {
namespace {

// A write to a child that has died raises SIGPIPE, which would end the harness: ignore it once, so the
// write fails with EPIPE and the caller records the child as dead.
void ignore_sigpipe() {
  static std::once_flag once;
  std::call_once(once, [] { signal(SIGPIPE, SIG_IGN); });
}

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv) : program_(argv.empty() ? "" : argv.front()) {
  if (argv.empty()) throw InputError("exec method: empty command");
  ignore_sigpipe();
  int to_child[2], from_child[2];
  if (pipe2(to_child, O_CLOEXEC) != 0) throw InputError("exec method: pipe: " + std::string(std::strerror(errno)));
  if (pipe2(from_child, O_CLOEXEC) != 0) {
    close(to_child[0]), close(to_child[1]);
    throw InputError("exec method: pipe: " + std::string(std::strerror(errno)));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, to_child[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, from_child[1], STDOUT_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // The execution policy holds for children too: the harness's worker processes are the only
  // parallelism, so a child's OpenMP / BLAS pools get one thread (and reductions sum in one order).
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e) {
    const std::string v = *e;
    if (v.rfind("OMP_NUM_THREADS=", 0) && v.rfind("OPENBLAS_NUM_THREADS=", 0) && v.rfind("MKL_NUM_THREADS=", 0))
      env_text.push_back(v);
  }
  for (const char* v : {"OMP_NUM_THREADS=1", "OPENBLAS_NUM_THREADS=1", "MKL_NUM_THREADS=1"}) env_text.push_back(v);
  std::vector<char*> env;
  for (auto& v : env_text) env.push_back(v.data());
  env.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  close(to_child[0]), close(from_child[1]);
  if (rc != 0) {
    close(to_child[1]), close(from_child[0]);
    pid_ = -1;
    throw InputError("exec method: cannot start '" + program_ + "': " + std::strerror(rc));
  }
  in_fd_ = to_child[1];
  out_fd_ = from_child[0];
}

ChildProcess::~ChildProcess() {
  if (in_fd_ >= 0) close(in_fd_), in_fd_ = -1;  // EOF on its stdin: a well-behaved child exits
  for (int i = 0; i < 100 && pid_ > 0; ++i) {
    int status = 0;
    rusage usage{};
    if (wait4(pid_, &status, WNOHANG, &usage) == pid_)
      reaped(usage), pid_ = -1;
    else
      usleep(10000);
  }
  kill();
  if (out_fd_ >= 0) close(out_fd_);
}

void ChildProcess::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  rusage usage{};
  if (wait4(pid_, &status, 0, &usage) == pid_) reaped(usage);
  pid_ = -1;
  if (in_fd_ >= 0) close(in_fd_), in_fd_ = -1;
}

std::string ChildProcess::exit_description() {
  if (pid_ <= 0) return "is not running";
  int status = 0;
  rusage usage{};
  pid_t r = 0;
  for (int i = 0; i < 50 && r == 0; ++i) {  // it closed its stdout; give it 0.5 s to finish exiting
    r = wait4(pid_, &status, WNOHANG, &usage);
    if (r == 0) usleep(10000);
  }
  if (r != pid_) return "closed its output";
  pid_ = -1;
  reaped(usage);
  if (in_fd_ >= 0) close(in_fd_), in_fd_ = -1;
  if (WIFSIGNALED(status))
    return "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  return "exited with status " + std::to_string(WEXITSTATUS(status));
}

std::string ChildProcess::request(const std::string& line, double timeout_s) {
  if (pid_ <= 0) throw ChildError(ChildError::Kind::Died, "'" + program_ + "' is not running");
  const std::string msg = line + "\n";
  for (size_t sent = 0; sent < msg.size();) {
    const ssize_t w = write(in_fd_, msg.data() + sent, msg.size() - sent);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) throw ChildError(ChildError::Kind::Died, "'" + program_ + "' " + exit_description());
    sent += size_t(w);
  }
  const double deadline = now_s() + timeout_s;
  for (;;) {
    const size_t nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      std::string answer = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return answer;
    }
    const double left = deadline - now_s();
    if (left <= 0) {
      kill();
      std::ostringstream s;
      s << "'" << program_ << "' did not answer within " << timeout_s << " s (killed)";
      throw ChildError(ChildError::Kind::Timeout, s.str());
    }
    pollfd p{out_fd_, POLLIN, 0};
    const int ready = poll(&p, 1, int(std::ceil(left * 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // the deadline check above decides
    char chunk[65536];
    const ssize_t r = read(out_fd_, chunk, sizeof chunk);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) throw ChildError(ChildError::Kind::Died, "'" + program_ + "' " + exit_description());
    buffer_.append(chunk, size_t(r));
  }
}

void ChildProcess::reaped(const ::rusage& usage) {
  final_peak_mib_ = std::max(final_peak_mib_, usage.ru_maxrss / 1024.0);
  final_cpu_ms_ = (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1000.0 +
                  (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1000.0;
}

double ChildProcess::cpu_ms() const {
  if (pid_ <= 0) return final_cpu_ms_;
  std::ifstream stat("/proc/" + std::to_string(pid_) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const size_t paren = text.rfind(')');  // the command name may hold spaces; fields follow the last ')'
  if (paren == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  std::istringstream fields(text.substr(paren + 2));
  std::string f;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {  // field 3 is the state; 14 utime, 15 stime (proc(5))
    if (i == 14) utime = std::stod(f);
    if (i == 15) stime = std::stod(f);
  }
  return (utime + stime) * 1000.0 / double(sysconf(_SC_CLK_TCK));
}

double ChildProcess::peak_rss_mib() const {
  if (pid_ <= 0) return final_peak_mib_;
  std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      status >> kib;
      return std::max(final_peak_mib_, kib / 1024.0);
    }
    std::string rest;
    std::getline(status, rest);
  }
  return final_peak_mib_;
}

}  // namespace rgbd
