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

/// One slip channel (MODEL-NOTES "paper" profile):
///   c_dot(t) = A0 sin(w0 t) + W(t) (A + B sin(w1 t)),
///   W(t) = 0.5 [tanh((t - t_on)/width) - tanh((t - t_off)/width)]  (a slippery patch).
template <class Scalar>
struct SlipChannel {
  Scalar A0{0}, w0{0}, A{0}, B{0}, w1{0};
};

template <class Scalar>
class SlipProfile {
 public:
  /// Pure rolling: every slip derivative is 0.
  static SlipProfile none() noexcept { return SlipProfile(); }

  /// The "paper" profile of MODEL-NOTES.md (the paper shows only a figure):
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

  const SlipChannel<Scalar>& channel(int i) const noexcept { return channel_[i]; }
  void set_channel(int i, const SlipChannel<Scalar>& c) noexcept {
    channel_[i] = c;
    active_ = true;
  }
  bool active() const noexcept { return active_ && scale_ != Scalar(0); }
  Scalar scale() const noexcept { return scale_; }

  SlipSample<Scalar> operator()(Scalar t) const noexcept { return eval<1>(t, nullptr); }

  /// The same, also recording the sin/cos pairs it computed in `memo` (for
  /// the disturbance at the same instant).
  template <int N>
  SlipSample<Scalar> operator()(Scalar t, SinCosMemo<Scalar, N>& memo) const noexcept {
    return eval<N>(t, &memo);
  }

 private:
  template <int N>
  SlipSample<Scalar> eval(Scalar t, SinCosMemo<Scalar, N>* memo) const noexcept {
    SlipSample<Scalar> out;
    if (!active()) return out;
    using std::cos;
    using std::sin;
    using std::tanh;
    const Scalar tw = period_ > Scalar(0) ? std::fmod(t, period_) : t;  // time in the window
    const Scalar u1 = tanh((tw - t_on_) * inv_width_), u2 = tanh((tw - t_off_) * inv_width_);
    const Scalar W = Scalar(0.5) * (u1 - u2);
    // dW/dt = 0.5/width [(1 - u1^2) - (1 - u2^2)] = 0.5/width (u2^2 - u1^2)
    const Scalar Wd = Scalar(0.5) * inv_width_ * (u2 * u2 - u1 * u1);
    for (int i = 0; i < 3; ++i) {
      const SlipChannel<Scalar>& c = channel_[i];
      const Scalar s0 = sin(c.w0 * t), c0 = cos(c.w0 * t);
      const Scalar s1 = sin(c.w1 * tw), c1 = cos(c.w1 * tw);  // the patch repeats whole
      if (memo) {
        memo->add(c.w0 * t, s0, c0);
        memo->add(c.w1 * tw, s1, c1);
      }
      const Scalar patch = c.A + c.B * s1;
      out.rate[i] = scale_ * (c.A0 * s0 + W * patch);
      out.accel[i] = scale_ * (c.A0 * c.w0 * c0 + Wd * patch + W * c.B * c.w1 * c1);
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
