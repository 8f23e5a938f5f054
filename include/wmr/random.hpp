// Seeded random numbers whose values do not depend on the standard library:
// std::uniform_real_distribution differs between implementations, so the
// initial weights would differ between toolchains. SplitMix64 (Steele, Lea,
// Flood 2014) is small, fast and fully specified.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "wmr/types.hpp"

namespace wmr {

class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}

  constexpr std::uint64_t next() noexcept {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  /// Uniform in [0, 1): the top 53 bits scaled by 2^-53 (exact in double).
  /// uniform01<float>() rounds those 53 bits to float once (float_of_i64,
  /// types.hpp), then scales exactly: bit for bit the float of the double draw,
  /// without double arithmetic (on a Cortex-M0+ not even libgcc's 64-bit
  /// integer to float conversion, __aeabi_l2f, written in soft double: 3.7 KB).
  template <class Scalar = double>
  constexpr Scalar uniform01() noexcept {
    if constexpr (std::is_same<Scalar, float>::value) {
      return float_of_i64(static_cast<std::int64_t>(next() >> 11)) * 0x1p-53f;  // types.hpp
    } else {
      return static_cast<Scalar>(static_cast<std::int64_t>(next() >> 11)) * static_cast<Scalar>(0x1p-53);
    }
  }

 private:
  std::uint64_t state_;
};

/// A counter-based generator: the generator of draw `k` of stream `stream`
/// of seed `seed` is a pure function of the three, so a draw never moves when
/// other streams are used or not, when steps are skipped, or when runs are
/// spread over threads.
constexpr SplitMix64 counter_stream(std::uint64_t seed, std::uint64_t stream, std::uint64_t k) noexcept {
  SplitMix64 a(seed);
  SplitMix64 b(a.next() ^ (stream * 0xD1B54A32D192ED03ULL));
  SplitMix64 c(b.next() + k);
  return SplitMix64(c.next());
}

/// Two independent standard normal deviates from two uniforms (Box-Muller;
/// not std::normal_distribution, whose values differ between standard
/// libraries). u1 is taken in (0, 1], so the logarithm is finite.
inline void standard_normal_pair(SplitMix64& g, double& z0, double& z1) noexcept {
  const double u1 = 1.0 - g.uniform01();  // (0, 1]
  const double u2 = g.uniform01();
  const double rad = std::sqrt(-2.0 * std::log(u1));
  const double ang = 6.283185307179586476925286766559 * u2;
  z0 = rad * std::cos(ang);
  z1 = rad * std::sin(ang);
}

}  // namespace wmr
