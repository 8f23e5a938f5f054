// The total uncertainty tau_d of eq. (13): unknown bounded external
// disturbance torques on the wheels. Section 4 uses
//   tau_d = [3 + sin(0.5 t), 2.5 + cos(0.4 t)] (N m).
#pragma once

#include <cmath>
#include <limits>

#include "wmr/types.hpp"

namespace wmr {

/// sin/cos(omega_i t) of both channels at one instant (Disturbance::phase()).
template <class Scalar>
struct DisturbancePhase {
  Scalar s[2]{}, c[2]{};
};

/// sin/cos(omega_i h): moves a DisturbancePhase forward by h (Disturbance::shift()).
template <class Scalar>
struct DisturbanceShift {
  Scalar sh[2]{}, ch[2]{};
};

/// tau_d,i(t) = offset_i + sin_amp_i sin(omega_i t) + cos_amp_i cos(omega_i t).
template <class Scalar>
class Disturbance {
 public:
  static Disturbance none() noexcept { return Disturbance(); }

  /// Section 4: tau_d = [3 + sin(0.5 t), 2.5 + cos(0.4 t)].
  static Disturbance paper() noexcept {
    Disturbance d;
    d.offset_ << Scalar(3), Scalar(2.5);
    d.sin_amp_ << Scalar(1), Scalar(0);
    d.cos_amp_ << Scalar(0), Scalar(1);
    d.omega_ << Scalar(0.5), Scalar(0.4);
    d.active_ = true;
    return d;
  }

  /// Multiply the whole disturbance by k.
  Disturbance scaled(Scalar k) const noexcept {
    Disturbance d = *this;
    d.offset_ *= k;
    d.sin_amp_ *= k;
    d.cos_amp_ *= k;
    return d;
  }

  /// Add a constant step `delta` from time t_step on (fault injection).
  Disturbance with_step(Scalar t_step, const Vector2<Scalar>& delta) const noexcept {
    Disturbance d = *this;
    d.step_time_ = t_step;
    d.step_ = delta;
    d.active_ = true;
    return d;
  }

  bool active() const noexcept { return active_; }
  /// Channel i's frequency, and whether it has a sine or cosine term at all.
  Scalar omega(int i) const noexcept { return omega_[i]; }
  bool oscillates(int i) const noexcept { return sin_amp_[i] != Scalar(0) || cos_amp_[i] != Scalar(0); }

  /// What phase(), shift() and advance() depend on, written to out[0..4]:
  /// whether it is active, both frequencies, and which channels oscillate.
  /// Not the offsets, amplitudes or step: equal here, equal phases at every t.
  void phase_key(Scalar* out) const noexcept {
    out[0] = active_ ? Scalar(1) : Scalar(0);
    out[1] = omega_[0];
    out[2] = omega_[1];
    out[3] = oscillates(0) ? Scalar(1) : Scalar(0);
    out[4] = oscillates(1) ? Scalar(1) : Scalar(0);
  }

  Vector2<Scalar> operator()(Scalar t) const noexcept { return sample(phase<1>(t, nullptr), t); }

  /// The same, taking sin/cos of an argument already in `memo` from there
  /// (same argument bits, so the same values).
  template <int N>
  Vector2<Scalar> operator()(Scalar t, const SinCosMemo<Scalar, N>& memo) const noexcept {
    return sample(phase<N>(t, &memo), t);
  }

  /// sin/cos(omega_i t), from `memo` where it holds the argument, else computed
  /// (only for channels with a sine or cosine term).
  template <int N = 1>
  DisturbancePhase<Scalar> phase(Scalar t, const SinCosMemo<Scalar, N>* memo = nullptr) const noexcept {
    DisturbancePhase<Scalar> p;
    if (!active_) return p;
    for (int i = 0; i < 2; ++i) {
      if (sin_amp_[i] == Scalar(0) && cos_amp_[i] == Scalar(0)) continue;
      const Scalar wt = omega_[i] * t;
      const int j = memo ? memo->find(wt) : -1;
      p.s[i] = j >= 0 ? memo->sine[j] : std::sin(wt);
      p.c[i] = j >= 0 ? memo->cosine[j] : std::cos(wt);
    }
    return p;
  }

  /// The same as phase(t) with channel i's pair taken from (*sine[i], *cosine[i])
  /// where those pointers are given: the caller's sin/cos of an argument with
  /// the bits of omega_i t (SlippingWmr: a slip phase of the same frequency,
  /// matched once at construction instead of a memo search per evaluation).
  DisturbancePhase<Scalar> phase(Scalar t, const Scalar* const (&sine)[2],
                                 const Scalar* const (&cosine)[2]) const noexcept {
    DisturbancePhase<Scalar> p;
    if (!active_) return p;
    for (int i = 0; i < 2; ++i) {
      if (!oscillates(i)) continue;
      if (sine[i]) {
        p.s[i] = *sine[i];
        p.c[i] = *cosine[i];
      } else {
        const Scalar wt = omega_[i] * t;
        p.s[i] = std::sin(wt);
        p.c[i] = std::cos(wt);
      }
    }
    return p;
  }

  DisturbanceShift<Scalar> shift(Scalar h) const noexcept {
    DisturbanceShift<Scalar> d;
    for (int i = 0; i < 2; ++i) {
      d.sh[i] = std::sin(omega_[i] * h);
      d.ch[i] = std::cos(omega_[i] * h);
    }
    return d;
  }

  /// Move the phase at t to t + h (addition theorems, no sin/cos call).
  static void advance(DisturbancePhase<Scalar>& p, const DisturbanceShift<Scalar>& d) noexcept {
    for (int i = 0; i < 2; ++i) {
      const Scalar s = p.s[i], c = p.c[i];
      p.s[i] = s * d.ch[i] + c * d.sh[i];
      p.c[i] = c * d.ch[i] - s * d.sh[i];
    }
  }

  /// tau_d at t from the phase at t.
  Vector2<Scalar> sample(const DisturbancePhase<Scalar>& p, Scalar t) const noexcept {
    Vector2<Scalar> out = Vector2<Scalar>::Zero();
    if (!active_) return out;
    for (int i = 0; i < 2; ++i) {
      out[i] = offset_[i];
      if (sin_amp_[i] != Scalar(0)) out[i] += sin_amp_[i] * p.s[i];
      if (cos_amp_[i] != Scalar(0)) out[i] += cos_amp_[i] * p.c[i];
    }
    if (t >= step_time_) out += step_;
    return out;
  }

 private:
  Vector2<Scalar> offset_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> sin_amp_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> cos_amp_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> omega_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> step_ = Vector2<Scalar>::Zero();
  Scalar step_time_{std::numeric_limits<Scalar>::infinity()};
  bool active_{false};
};

}  // namespace wmr
