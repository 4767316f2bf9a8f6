#pragma once
#include <cstddef>
#include <mutex>
#include <string>

namespace rgbd {

/// A one-line progress bar on stderr, drawn only when stderr is a terminal. Thread safe.
class ProgressBar {
 public:
  ProgressBar(std::string label, size_t total, bool enabled);
  ~ProgressBar();
  void tick();

 private:
  void draw();
  std::string label_;
  size_t total_, done_ = 0;
  bool enabled_;
  std::mutex mutex_;
};

}  // namespace rgbd
