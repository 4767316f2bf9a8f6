#include "harness/core/eigen_kernels.hpp"

#include <Eigen/Core>

namespace rgbd {

void pin_eigen_cache_sizes() { Eigen::setCpuCacheSizes(kEigenL1, kEigenL2, kEigenL3); }

void native_eigen_cache_sizes(std::ptrdiff_t& l1, std::ptrdiff_t& l2, std::ptrdiff_t& l3) {
  int a = -1, b = -1, c = -1;
  Eigen::internal::queryCacheSizes(a, b, c);
  l1 = a, l2 = b, l3 = c;
}

namespace {
// At load time, before main and before any test or plug-in computes anything.
const bool pinned_at_load = (pin_eigen_cache_sizes(), true);
}  // namespace

// Referenced from pose.cpp, so that every program linking rgbd_method keeps this object (and its
// load-time pin) although nothing calls it by name.
bool eigen_cache_sizes_pinned() { return pinned_at_load; }

}  // namespace rgbd
