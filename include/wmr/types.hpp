// Fixed-size Eigen types named for what they hold, shared by every core header.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "wmr/eigen_config.hpp"  // before Eigen: its asserts routed (Debug without a heap)
#include <Eigen/Core>

/// A hot-path function inlined into its one caller whatever the compiler's
/// inline budget says: the controller shell's step calls each law's hooks
/// (controller_shell.hpp), and out of line they cost about 150 instructions
/// a step on the host (callgrind, asmc1-paper-law) in calls and spilled
/// arguments. GCC and Clang; other compilers: plain inline.
#if defined(__GNUC__) || defined(__clang__)
#define WMR_INLINE inline __attribute__((always_inline))
#else
#define WMR_INLINE inline
#endif
/// A cold part of a hot function kept out of line, so that the hot part stays
/// small in its callers' inline budget (MetricsAccumulator::add's steady-window
/// projection: inlined, it made GCC move the plant's RHS out of the loop,
/// +100 instructions a step of wmr_sim, callgrind).
#if defined(__GNUC__) || defined(__clang__)
#define WMR_NOINLINE __attribute__((noinline))
#else
#define WMR_NOINLINE
#endif

namespace wmr {

template <class Scalar>
using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
template <class Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar>
using Matrix2 = Eigen::Matrix<Scalar, 2, 2>;

/// The float nearest to x (ties to even): static_cast<float>(x) of an IEEE
/// target, from 32-bit integer operations and one uint32 -> float conversion,
/// because a 64-bit integer to float conversion is, on a Cortex-M0+, libgcc's
/// __aeabi_ul2f, written in soft double (3.7 KB). Above 2^32, x >> s keeps 32
/// bits (s = 1..32) and the bits shifted out are OR-ed into its lowest (a
/// sticky bit, below the rounding's guard bit): the conversion then rounds as
/// the whole x would, and the scaling by 2^s is exact.
constexpr float float_of_u64(std::uint64_t x) noexcept {
  const auto hi = static_cast<std::uint32_t>(x >> 32);
  if (hi == 0) return static_cast<float>(static_cast<std::uint32_t>(x));
  int s = 0;  // bits of hi: 1..32
  while (s < 32 && (hi >> s) != 0u) ++s;
  const auto kept = static_cast<std::uint32_t>(x >> s);
  const std::uint32_t below = s == 32 ? 0xFFFFFFFFu : (1u << s) - 1u;
  const std::uint32_t sticky = (static_cast<std::uint32_t>(x) & below) != 0u ? 1u : 0u;
  const float scale = s == 32 ? 4294967296.0f : static_cast<float>(1u << s);
  return static_cast<float>(kept | sticky) * scale;
}

/// Where a 64-bit integer to float conversion is soft double: Armv6-M (Cortex-M0,
/// M0+, M1) and Armv8-M Baseline (M23), whose libgcc converts in C through double.
/// Elsewhere it is an instruction or a single-precision routine (libgcc's
/// ieee754-sf on Armv7-M), and float_of_u64 inlined at every call would only
/// cost flash (measured on the M4F: +356 B in the controller's object, +544 B
/// in the plant's, the same instruction counts).
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
inline constexpr bool kSoftDoubleIntToFloat = true;
#else
inline constexpr bool kSoftDoubleIntToFloat = false;
#endif

/// A 64-bit integer as float through float_of_u64: the magnitude rounded, then
/// the sign (round to nearest even is symmetric; |INT64_MIN| = 2^63 is a float).
constexpr float float_of_i64_soft(std::int64_t k) noexcept {
  const std::uint64_t u = static_cast<std::uint64_t>(k);
  return k >= 0 ? float_of_u64(u) : -float_of_u64(std::uint64_t{0} - u);
}

/// A 64-bit integer as float: static_cast<float>(k), through float_of_i64_soft
/// where that conversion is soft double (kSoftDoubleIntToFloat). The same value.
constexpr float float_of_i64(std::int64_t k) noexcept {
  if constexpr (kSoftDoubleIntToFloat) {
    return float_of_i64_soft(k);
  } else {
    return static_cast<float>(k);
  }
}

/// A step count as the Scalar (t_k = k dt): Scalar(k), for float through
/// float_of_i64 (no soft double on a Cortex-M0+).
template <class Scalar>
constexpr Scalar scalar_of_count(std::int64_t k) noexcept {
  if constexpr (std::is_same<Scalar, float>::value) {
    return float_of_i64(k);
  } else {
    return static_cast<Scalar>(k);
  }
}

/// Wheel torques [tau_R, tau_L] (N m): the control input of eq. (13).
template <class Scalar>
using ControlVector = Vector2<Scalar>;
/// Wheel rates v = [phidot_R, phidot_L] (rad/s), eq. (11).
template <class Scalar>
using WheelRates = Vector2<Scalar>;

/// Every component finite: Eigen's allFinite() (x - x == x - x) in a plain
/// loop, the same answer for every value, and kept inline in the step (out of
/// line, one call cost about 30 instructions: callgrind, asmc1-paper-law).
template <class V>
WMR_INLINE bool finite_all(const V& v) noexcept {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

/// J = [[0, 1], [-1, 0]] applied to a 2-vector: J u = [u2, -u1].
/// It appears in B(w) = Bc w J (eq. 13) and in d/dt R^T = w J R^T.
template <class Scalar>
inline Vector2<Scalar> apply_J(const Vector2<Scalar>& u) noexcept {
  return Vector2<Scalar>(u.y(), -u.x());
}

/// Inverse of a 2x2 matrix in closed form; returns false (and leaves `inv`
/// untouched) when |det| <= tiny, so callers can report a singular matrix.
template <class Scalar>
inline bool invert2(const Matrix2<Scalar>& m, Matrix2<Scalar>& inv, Scalar tiny = Scalar(0)) noexcept {
  const Scalar det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  if (!(det > tiny || det < -tiny)) return false;  // also false for NaN
  const Scalar id = Scalar(1) / det;
  inv(0, 0) = m(1, 1) * id;
  inv(0, 1) = -m(0, 1) * id;
  inv(1, 0) = -m(1, 0) * id;
  inv(1, 1) = m(0, 0) * id;
  return true;
}

/// Sines and cosines already computed at one instant, found again by the bit
/// pattern of their argument: an exact match returns the very values the
/// first evaluation got, so sharing them never changes a result. (The slip
/// profile fills one, the disturbance reads it: the paper's tau_d frequencies
/// are slip frequencies too.)
template <class Scalar, int N>
struct SinCosMemo {
  static_assert(N > 0, "a memo holds at least one value");
  int size = 0;
  Scalar arg[N], sine[N], cosine[N];

  void add(Scalar a, Scalar s, Scalar c) noexcept {
    if (size == N) return;
    arg[size] = a;
    sine[size] = s;
    cosine[size] = c;
    ++size;
  }
  /// Index of argument `a` (same bits), or -1.
  int find(Scalar a) const noexcept {
    for (int i = 0; i < size; ++i)
      if (std::memcmp(&arg[i], &a, sizeof(Scalar)) == 0) return i;
    return -1;
  }
};

}  // namespace wmr
