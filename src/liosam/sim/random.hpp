#pragma once
// Counter-based random numbers: every draw is a pure function of (key, counter), so a ray, a
// sample or an object gets the same noise whatever order or thread it is generated in.
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace liosam::sim {

/// SplitMix64 finaliser: a bijective mix of 64 bits.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Hash of up to four integers (order matters).
inline std::uint64_t hashKey(std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0,
                             std::uint64_t d = 0) {
  std::uint64_t h = mix64(a);
  h = mix64(h ^ b);
  h = mix64(h ^ c);
  return mix64(h ^ d);
}

/// Uniform in (0, 1) from 64 random bits (never exactly 0 or 1).
inline double toUnit(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/// A stream of draws keyed by `key`; the n-th draw is mix(key, n). Cheap to copy.
struct CounterRng {
  std::uint64_t key = 0;
  std::uint64_t counter = 0;

  explicit CounterRng(std::uint64_t k) : key(k) {}
  std::uint64_t bits() { return hashKey(key, counter++); }
  double uniform() { return toUnit(bits()); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal by Box-Muller (uses two draws).
  double gaussian() {
    const double u1 = uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  /// Three standard normals, drawn z first, then y, then x. The order is spelled out because
  /// Vec3(gaussian(), gaussian(), gaussian()) leaves it to the compiler (GCC evaluates the
  /// arguments right to left, Clang left to right) and the recordings must not depend on it;
  /// this is the order the GCC-built simulator always used.
  Eigen::Vector3d gaussian3() {
    const double z = gaussian();
    const double y = gaussian();
    const double x = gaussian();
    return Eigen::Vector3d(x, y, z);
  }
};

}  // namespace liosam::sim
