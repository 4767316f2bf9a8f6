#pragma once
// Eigen's matrix products block their loops by the CPU's cache sizes, which Eigen reads from CPUID at run
// time (Eigen::internal::queryCacheSizes): a 3 x N by N x 3 product (the Umeyama fit inside PCL's ICP)
// sums its N terms in blocks of a length set by the L1 size, so a part with a 48 KiB L1 (AMD family 26)
// rounds differently from one with 32 KiB (families 25): micp's and the template's trajectories on
// fr1/xyz moved between them, while the same binary under valgrind (which reports 32 KiB) gave the
// committed ones. The sizes are pinned instead, to the values below, for every Eigen in the process:
// Eigen keeps them in one STB_GNU_UNIQUE object that the dynamic linker shares between the executable,
// PCL and Open3D, so pinning once pins all of them. Results then depend on the code, not on the cache.
#include <cstddef>

namespace rgbd {

/// The pinned sizes (bytes): those valgrind reports, with which the committed golden trajectories
/// (tests/reference/golden/) were reproduced on a family 26 part, and which give the same blocking as the
/// 32 KiB L1 of the family 25 parts that recorded them.
inline constexpr std::ptrdiff_t kEigenL1 = 32 * 1024, kEigenL2 = 256 * 1024, kEigenL3 = 8 * 1024 * 1024;

/// Sets Eigen's cache sizes to the pinned ones (idempotent, cheap). Runs at load time of every program that
/// links the method interface (eigen_kernels.cpp), and main() and the runner call it again to be explicit.
void pin_eigen_cache_sizes();

/// True once the load-time pin ran (a reference to it keeps eigen_kernels.cpp in every program).
bool eigen_cache_sizes_pinned();

/// What Eigen would use without the pin: the CPU's own L1, L2, L3 (for meta.json).
void native_eigen_cache_sizes(std::ptrdiff_t& l1, std::ptrdiff_t& l2, std::ptrdiff_t& l3);

}  // namespace rgbd
