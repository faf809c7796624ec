#pragma once
/// @file
/// Portable seeded random numbers (identical on every platform and standard
/// library, unlike std::*_distribution): SplitMix64 and derived helpers.

#include <cmath>
#include <cstdint>
#include <string_view>

namespace horopter::sim {

/// SplitMix64 (Steele, Lea, Flood 2014): a 64-bit generator with a 64-bit state.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) noexcept : s_(seed) {}
  std::uint64_t next() noexcept {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Standard normal (Box–Muller, one value per call).
  double normal() noexcept {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t s_;
};

/// Mixes several values into one seed (order matters).
[[nodiscard]] inline std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) noexcept {
  SplitMix64 g(a ^ (b * 0xD6E8FEB86659FD93ULL + 0x632BE59BD9B4E019ULL));
  g.next();
  return g.next();
}

/// FNV-1a hash of a name (to derive per-object seeds from names).
[[nodiscard]] inline std::uint64_t hash_name(std::string_view s) noexcept {
  std::uint64_t h = 1469598103934665603ULL;
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace horopter::sim
