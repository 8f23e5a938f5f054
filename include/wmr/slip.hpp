// Wheel slips as exogenous signals (Section 2.1, eqs. 3-8): the longitudinal
// slip coordinates gamma_R, gamma_L and the lateral slip coordinate eta.
// The controller never sees them; the plant needs their 1st and 2nd time
// derivatives (eq. 13), which are analytic here. The coordinates themselves
// start at 0 and are integrated with the plant state (for logging).
#pragma once

#include <cmath>

#include "wmr/types.hpp"

namespace wmr {

/// Slip rates and accelerations at one instant, ordered [gamma_R, gamma_L, eta].
template <class Scalar>
struct SlipSample {
  Vector3<Scalar> rate = Vector3<Scalar>::Zero();   ///< [gdR, gdL, etad] (m/s)
  Vector3<Scalar> accel = Vector3<Scalar>::Zero();  ///< [gddR, gddL, etadd] (m/s^2)
};

/// One slip channel (docs/MODEL.md, "The slip profile"):
///   c_dot(t) = A0 sin(w0 t) + W(t) (A + B sin(w1 t)),
///   W(t) = 0.5 [tanh((t - t_on)/width) - tanh((t - t_off)/width)]  (a slippery patch).
template <class Scalar>
struct SlipChannel {
  Scalar A0{0}, w0{0}, A{0}, B{0}, w1{0};
};

/// The transcendental part of the profile at one instant: the sin/cos of
/// every channel's two phases and the window's two tanh. SlipProfile::sample()
/// turns it into rates and accelerations with arithmetic alone.
template <class Scalar>
struct SlipPhase {
  Scalar tw{0};                               ///< time in the window (t mod period)
  Scalar u1{0}, u2{0};                        ///< tanh((tw - t_on)/width), tanh((tw - t_off)/width)
  Scalar s0[3]{}, c0[3]{}, s1[3]{}, c1[3]{};  ///< sin/cos(w0 t), sin/cos(w1 tw) per channel
};

/// Constants that move a SlipPhase forward by a fixed time h (SlipProfile::shift()).
template <class Scalar>
struct SlipShift {
  Scalar h{0};
  Scalar th{0};                                   ///< tanh(h / width)
  Scalar sh0[3]{}, ch0[3]{}, sh1[3]{}, ch1[3]{};  ///< sin/cos(w0 h), sin/cos(w1 h)
};

template <class Scalar>
class SlipProfile {
 public:
  /// Pure rolling: every slip derivative is 0.
  static SlipProfile none() noexcept { return SlipProfile(); }

  /// The "paper" profile of docs/MODEL.md (the paper shows only a figure):
  /// a slippery patch from 5 s to 15 s on top of small oscillating slips.
  static SlipProfile paper() noexcept {
    SlipProfile p;
    p.channel_[0] = {Scalar(0.02), Scalar(0.5), Scalar(-0.15), Scalar(-0.05), Scalar(1.5)};
    p.channel_[1] = {Scalar(0.02), Scalar(0.4), Scalar(-0.08), Scalar(-0.04), Scalar(1.2)};
    p.channel_[2] = {Scalar(0.01), Scalar(0.3), Scalar(0.05), Scalar(0.05), Scalar(0.8)};
    p.active_ = true;
    return p;
  }

  /// Multiply every slip rate and acceleration by `k` (k = 0 gives no slip).
  SlipProfile scaled(Scalar k) const noexcept {
    SlipProfile p = *this;
    p.scale_ *= k;
    return p;
  }

  /// Window of the slippery patch (defaults: 5 s to 15 s, edges 0.5 s).
  SlipProfile with_window(Scalar t_on, Scalar t_off, Scalar width) const noexcept {
    SlipProfile p = *this;
    p.t_on_ = t_on;
    p.t_off_ = t_off;
    p.inv_width_ = Scalar(1) / width;
    return p;
  }

  /// Repeat the slippery patch every `period` seconds (0: once). The window is
  /// evaluated at t mod period (the patch term W (A + B sin(w1 .)) repeats
  /// exactly); the small A0 sin(w0 t) oscillations run on. Choose a period
  /// longer than t_off + 10 width so the window is ~0 at the wrap.
  SlipProfile repeating(Scalar period) const noexcept {
    SlipProfile p = *this;
    p.period_ = period;
    return p;
  }

  /// What phase(), shift() and advance() depend on, written to out[0..10]:
  /// whether the profile is active, the period, the window (t_on, t_off,
  /// 1/width) and every channel's w0 and w1. Not the amplitudes or the scale
  /// (beyond its being 0): profiles equal here have the same phases at every t.
  void phase_key(Scalar* out) const noexcept {
    out[0] = active() ? Scalar(1) : Scalar(0);
    out[1] = period_;
    out[2] = t_on_;
    out[3] = t_off_;
    out[4] = inv_width_;
    for (int i = 0; i < 3; ++i) {
      out[5 + i] = channel_[i].w0;
      out[8 + i] = channel_[i].w1;
    }
  }

  const SlipChannel<Scalar>& channel(int i) const noexcept { return channel_[i]; }
  void set_channel(int i, const SlipChannel<Scalar>& c) noexcept {
    channel_[i] = c;
    active_ = true;
  }
  bool active() const noexcept { return active_ && scale_ != Scalar(0); }
  Scalar scale() const noexcept { return scale_; }
  Scalar period() const noexcept { return period_; }

  SlipSample<Scalar> operator()(Scalar t) const noexcept { return sample(phase<1>(t, nullptr)); }

  /// The same, also recording the sin/cos pairs it computed in `memo` (for
  /// the disturbance at the same instant).
  template <int N>
  SlipSample<Scalar> operator()(Scalar t, SinCosMemo<Scalar, N>& memo) const noexcept {
    return sample(phase<N>(t, &memo));
  }

  /// The phases at t, evaluated directly: 6 sin/cos pairs and 2 tanh (none
  /// when the profile is inactive). The pairs go to `memo` when given.
  template <int N = 1>
  SlipPhase<Scalar> phase(Scalar t, SinCosMemo<Scalar, N>* memo = nullptr) const noexcept {
    SlipPhase<Scalar> p;
    if (!active()) return p;
    using std::cos;
    using std::sin;
    using std::tanh;
    const Scalar tw = period_ > Scalar(0) ? std::fmod(t, period_) : t;  // time in the window
    p.tw = tw;
    p.u1 = tanh((tw - t_on_) * inv_width_);
    p.u2 = tanh((tw - t_off_) * inv_width_);
    for (int i = 0; i < 3; ++i) {
      const SlipChannel<Scalar>& c = channel_[i];
      p.s0[i] = sin(c.w0 * t);
      p.c0[i] = cos(c.w0 * t);
      p.s1[i] = sin(c.w1 * tw);  // the patch repeats whole
      p.c1[i] = cos(c.w1 * tw);
      if (memo) {
        memo->add(c.w0 * t, p.s0[i], p.c0[i]);
        memo->add(c.w1 * tw, p.s1[i], p.c1[i]);
      }
    }
    return p;
  }

  /// Constants for advance() by a fixed h (one RK4 half step): 6 sin/cos pairs, 1 tanh.
  SlipShift<Scalar> shift(Scalar h) const noexcept {
    SlipShift<Scalar> s;
    s.h = h;
    s.th = std::tanh(h * inv_width_);
    for (int i = 0; i < 3; ++i) {
      s.sh0[i] = std::sin(channel_[i].w0 * h);
      s.ch0[i] = std::cos(channel_[i].w0 * h);
      s.sh1[i] = std::sin(channel_[i].w1 * h);
      s.ch1[i] = std::cos(channel_[i].w1 * h);
    }
    return s;
  }

  /// Move the phases `p` at t to t + s.h by the addition theorems
  ///   sin(a + b) = sin a cos b + cos a sin b,  cos(a + b) = cos a cos b - sin a sin b,
  ///   tanh(a + b) = (tanh a + tanh b) / (1 + tanh a tanh b),
  /// with no sin, cos or tanh call. They agree with phase(t + s.h) to a few
  /// ulp (the arguments w (t + h) and w t + w h round differently). Returns
  /// false, leaving `p` alone, when a repeating window wraps within (t, t + h]:
  /// evaluate phase() then.
  bool advance(SlipPhase<Scalar>& p, Scalar t, const SlipShift<Scalar>& s) const noexcept {
    if (!active()) return true;  // all zero, and stays so
    Scalar tw = p.tw + s.h;
    if (period_ > Scalar(0)) {
      tw = std::fmod(t + s.h, period_);
      if (!(tw >= p.tw)) return false;  // wrapped
    }
    p.tw = tw;
    p.u1 = (p.u1 + s.th) / (Scalar(1) + p.u1 * s.th);
    p.u2 = (p.u2 + s.th) / (Scalar(1) + p.u2 * s.th);
    for (int i = 0; i < 3; ++i) {
      const Scalar s0 = p.s0[i], c0 = p.c0[i], s1 = p.s1[i], c1 = p.c1[i];
      p.s0[i] = s0 * s.ch0[i] + c0 * s.sh0[i];
      p.c0[i] = c0 * s.ch0[i] - s0 * s.sh0[i];
      p.s1[i] = s1 * s.ch1[i] + c1 * s.sh1[i];
      p.c1[i] = c1 * s.ch1[i] - s1 * s.sh1[i];
    }
    return true;
  }

  /// Slip rates and accelerations from the phases (arithmetic only).
  SlipSample<Scalar> sample(const SlipPhase<Scalar>& p) const noexcept {
    SlipSample<Scalar> out;
    if (!active()) return out;
    if (scale_ == Scalar(1)) return sample_unscaled(p, out);  // x * 1 = x: the same bits without the products
    const Scalar W = Scalar(0.5) * (p.u1 - p.u2);
    // dW/dt = 0.5/width [(1 - u1^2) - (1 - u2^2)] = 0.5/width (u2^2 - u1^2)
    const Scalar Wd = Scalar(0.5) * inv_width_ * (p.u2 * p.u2 - p.u1 * p.u1);
    for (int i = 0; i < 3; ++i) {
      const SlipChannel<Scalar>& c = channel_[i];
      const Scalar patch = c.A + c.B * p.s1[i];
      out.rate[i] = scale_ * (c.A0 * p.s0[i] + W * patch);
      out.accel[i] = scale_ * (c.A0 * c.w0 * p.c0[i] + Wd * patch + W * c.B * c.w1 * p.c1[i]);
    }
    return out;
  }

 private:
  SlipSample<Scalar>& sample_unscaled(const SlipPhase<Scalar>& p, SlipSample<Scalar>& out) const noexcept {
    const Scalar W = Scalar(0.5) * (p.u1 - p.u2);
    const Scalar Wd = Scalar(0.5) * inv_width_ * (p.u2 * p.u2 - p.u1 * p.u1);
    for (int i = 0; i < 3; ++i) {
      const SlipChannel<Scalar>& c = channel_[i];
      const Scalar patch = c.A + c.B * p.s1[i];
      out.rate[i] = c.A0 * p.s0[i] + W * patch;
      out.accel[i] = c.A0 * c.w0 * p.c0[i] + Wd * patch + W * c.B * c.w1 * p.c1[i];
    }
    return out;
  }

  SlipChannel<Scalar> channel_[3]{};
  Scalar scale_{1};
  Scalar t_on_{5}, t_off_{15}, inv_width_{2};
  Scalar period_{0};
  bool active_{false};
};

}  // namespace wmr
