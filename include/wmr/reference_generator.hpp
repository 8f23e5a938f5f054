// The reference p_D, v_D, a_D of a trajectory at control step k (t = k dt),
// for loops that run for hours: the step is an integer and the phase of a
// periodic shape (circle, figure-eight) a 64-bit fixed-point fraction of a
// turn, advanced by an integer add, so the phase handed to sin/cos is always
// in [-pi, pi] and as accurate at k = 86,400,000 (24 h at 1 kHz) as at k = 0,
// with the same cost. Trajectory<float>(t) with a float t instead loses the
// time's resolution (3.9 ms after 10 h) and drives newlib's sinf/cosf into
// their slow long reduction once w t passes ~800 rad (docs/EMBEDDED.md).
//
//   ReferenceGenerator<float> ref;
//   if (ref.init(Trajectory<float>::circle(), 0.001f) != ConfigError::None) ...
//   each period: const TrajectoryPoint<float> pd = ref.point(); ...; ref.advance();
//
// The phase increment R w dt / (2 pi) turns per step is computed at init in
// two-term (error-free product) arithmetic of the Scalar itself (no double on
// a single-precision FPU): in float its relative error is about 2^-46, so the
// paper's circle drifts by ~3e-10 rad in 24 h at 1 kHz (the float spacing of
// an angle near pi is 2.4e-7; tests/core/test_trajectory.cpp measures it). The
// phase of step k is then k times that increment, exactly, modulo 2^-64 turns. The line
// and a spline are not periodic: their point is the trajectory at
// t = Scalar(k) dt (a position that grows with t has the Scalar's spacing of
// that position, whatever the clock).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "wmr/config_error.hpp"
#include "wmr/trajectory.hpp"

namespace wmr {

template <class Scalar>
class ReferenceGenerator {
 public:
  /// The trajectory and the control period dt (s). Errors: NonPositiveDt,
  /// NonFinite (dt or the phase rate), PhaseStepTooLarge (|R w dt| >= pi: the
  /// phase would alias). On an error the generator is left as it was.
  ConfigError init(const Trajectory<Scalar>& trajectory, Scalar dt) noexcept {
    if (!std::isfinite(dt)) return ConfigError::NonFinite;
    if (!(dt > Scalar(0))) return ConfigError::NonPositiveDt;
    const Scalar w = trajectory.phase_rate();
    if (!std::isfinite(w)) return ConfigError::NonFinite;
    // f = w dt / (2 pi) as hi + lo: hi carries the Scalar's precision, lo the
    // next as many bits (Dekker's products; no fused multiply-add needed).
    Scalar p_hi, p_lo, f_hi, f_lo;
    two_product(w, dt, p_hi, p_lo);
    two_product(p_hi, kInvTwoPiHi, f_hi, f_lo);
    f_lo += p_hi * kInvTwoPiLo + p_lo * kInvTwoPiHi;
    if (!(std::fabs(f_hi) < Scalar(0.5))) return ConfigError::PhaseStepTooLarge;
    // In 2^-64 turns; truncating each term loses < 2 units.
    const std::int64_t inc = static_cast<std::int64_t>(f_hi * kTwoPow64) + static_cast<std::int64_t>(f_lo * kTwoPow64);
    trajectory_ = trajectory;
    dt_ = dt;
    increment_ = static_cast<std::uint64_t>(inc);
    periodic_ = trajectory.kind() == TrajectoryKind::Circle || trajectory.kind() == TrajectoryKind::FigureEight;
    seek(0);
    return ConfigError::None;
  }

  /// Jump to step k (t = k dt): the same phase, bit for bit, as k advances from 0.
  void seek(std::uint64_t k) noexcept {
    k_ = k;
    phase_ = k * increment_;  // modulo 2^64: whole turns drop out
  }

  /// The next control period.
  void advance() noexcept {
    ++k_;
    phase_ += increment_;
  }

  std::uint64_t step() const noexcept { return k_; }
  Scalar dt() const noexcept { return dt_; }
  const Trajectory<Scalar>& trajectory() const noexcept { return trajectory_; }

  /// The phase R w t wrapped to [-pi, pi] (0 for the line and a spline).
  Scalar phase() const noexcept { return angle(phase_); }

  /// p_D, dp_D/dt, d2p_D/dt2 at t = k dt.
  TrajectoryPoint<Scalar> point() const noexcept {
    // The circle ignores the second phase; inlined, its conversion is dropped
    // (a kind test here measured 4 instructions more on the Cortex-M4F).
    if (periodic_) return trajectory_.at_phase(angle(phase_), angle(phase_ * 2));
    return trajectory_(static_cast<Scalar>(k_) * dt_);
  }

 private:
  static constexpr Scalar kTwoPow64 = Scalar(18446744073709551616.0);
  // 1/(2 pi) split into the Scalar nearest it and the Scalar nearest the rest.
  static constexpr long double kInvTwoPi = 0.159154943091895335768883763372514362L;
  static constexpr Scalar kInvTwoPiHi = static_cast<Scalar>(kInvTwoPi);
  static constexpr Scalar kInvTwoPiLo = static_cast<Scalar>(kInvTwoPi - static_cast<long double>(kInvTwoPiHi));
  // 2 pi 2^-64: a fixed-point phase to radians (a power of two: exact scaling).
  static constexpr Scalar kRadPerUnit = Scalar(6.283185307179586476925286766559) * Scalar(1.0 / 18446744073709551616.0);

  /// Dekker's split: a = hi + lo with hi holding the upper half of the bits.
  static void split(Scalar a, Scalar& hi, Scalar& lo) noexcept {
    constexpr Scalar c = std::numeric_limits<Scalar>::digits == 24 ? Scalar(4097) : Scalar(134217729);  // 2^s + 1
    const Scalar t = c * a;
    hi = t - (t - a);
    lo = a - hi;
  }
  /// a b = p + e exactly (barring overflow and underflow).
  static void two_product(Scalar a, Scalar b, Scalar& p, Scalar& e) noexcept {
    p = a * b;
    Scalar ah, al, bh, bl;
    split(a, ah, al);
    split(b, bh, bl);
    e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
  }

  /// A fixed-point phase (2^-64 turns, two's complement) in radians, [-pi, pi].
  static Scalar angle(std::uint64_t u) noexcept {
    return static_cast<Scalar>(static_cast<std::int64_t>(u)) * kRadPerUnit;
  }

  Trajectory<Scalar> trajectory_ = Trajectory<Scalar>::circle();
  Scalar dt_{1};
  std::uint64_t increment_ = 0;
  std::uint64_t phase_ = 0;
  std::uint64_t k_ = 0;
  bool periodic_ = false;
};

}  // namespace wmr
