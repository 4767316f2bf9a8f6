#pragma once
// One seed per unit of work (a pair, a loop-closure candidate, a perturbation), derived by hashing the
// experiment seed with the unit's index (splitmix64's finaliser), never from a thread or the clock: the
// same config gives the same numbers for any thread count.
#include <cstdint>

namespace rgbd {

inline uint64_t mix_seed(uint64_t seed, uint64_t index) {
  uint64_t x = seed * 0x9e3779b97f4a7c15ULL + index + 1;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace rgbd
