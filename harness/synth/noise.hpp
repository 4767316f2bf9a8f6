#pragma once
// Counter-based random draws for the renderers: every draw is a pure function of (seed, pixel, purpose),
// so an image is the same for any thread count and any order of rendering.
#include <cmath>
#include <cstdint>
#include <vector>

namespace rgbd::synth {

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A fixed table of standard normal samples (Box-Muller over a fixed seed), indexed by a hash of
/// (seed, pixel): as deterministic as drawing per pixel, ~10x cheaper than log/sqrt/sin/cos per pixel,
/// which took over half of the 50 ms frame budget of the original renderer.
inline const std::vector<float>& gaussian_table() {
  static const std::vector<float> table = [] {
    std::vector<float> t(1 << 16);
    for (size_t i = 0; i < t.size(); i += 2) {
      const uint64_t a = splitmix64(i), b = splitmix64(i ^ 0xda3e39cb94b95bdbULL);
      const double u1 = (double(a >> 11) + 1.0) * 0x1.0p-53, u2 = double(b >> 11) * 0x1.0p-53;
      const double r = std::sqrt(-2.0 * std::log(u1));
      t[i] = float(r * std::cos(2 * M_PI * u2));
      t[i + 1] = float(r * std::sin(2 * M_PI * u2));
    }
    return t;
  }();
  return table;
}

/// Two standard normals for a counter: two independent 16-bit indices from one hash.
inline void gaussian_pair(uint64_t key, double& g0, double& g1) {
  const auto& t = gaussian_table();
  const uint64_t h = splitmix64(key);
  g0 = t[h & 0xffff];
  g1 = t[(h >> 16) & 0xffff];
}

/// A uniform draw in [0, 1) for a counter.
inline double uniform01(uint64_t key) { return double(splitmix64(key) >> 11) * 0x1.0p-53; }

}  // namespace rgbd::synth
