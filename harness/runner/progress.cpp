#include "harness/runner/progress.hpp"

#include <unistd.h>
#include <cstdio>

namespace rgbd {

ProgressBar::ProgressBar(std::string label, size_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled && ::isatty(STDERR_FILENO)) {
  if (enabled_) draw();
}

ProgressBar::~ProgressBar() {
  if (enabled_) std::fprintf(stderr, "\n");
}

void ProgressBar::tick() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (enabled_) draw();
}

void ProgressBar::draw() {
  const int width = 30;
  const int filled = total_ ? int(width * done_ / total_) : width;
  std::fprintf(stderr, "\r%-40.40s [%.*s%*s] %zu/%zu", label_.c_str(), filled, "##############################",
               width - filled, "", done_, total_);
  std::fflush(stderr);
}

}  // namespace rgbd
