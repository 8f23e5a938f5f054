// Traction and tipping control (docs/MODEL.md 13.3), shared by the ASMC and
// every baseline: what keeps a controller from spinning its wheels or rearing
// the robot up when the floor, not a prescribed signal, decides the slip.
//
// Slip observer, from what the controller already measures: the body's
// forward speed and yaw rate from the pose rate,
//   u = x' cos th + y' sin th,  w = th',  ground speed of wheel i: u_R = u + b w, u_L = u - b w,
//   slip speed s_i = r phidot_i - u_i     (rim minus ground: > 0 spinning, < 0 locking).
// A wheel is slipping from |s_i| > slip_on until |s_i| < slip_off.
//
// Torque window per wheel, [lower_i, upper_i]: the torque at which the wheel
// was seen to slip bounds it in that direction. The window opens at the
// torque applied when the slip began and is then driven by a PI loop on the
// slip speed towards slip_target (automotive traction control):
//   upper_i = U_i - k_p (s_i - slip_target),  U_i' = -k_i (s_i - slip_target),
// k_p = 2 zeta w_n I_W / r, k_i = w_n^2 I_W / r (the slipping wheel's rate
// I_W phidot' = tau - (tau_d + r mu N) closes to s'' + 2 zeta w_n s' + w_n^2 s = 0,
// zeta = 1). Mirror for a locking wheel (lower_i). The edge is where the
// ground's force saturated, so it holds the torque the ground can carry plus
// tau_d: the window is the command less the disturbance, centred on it
// implicitly, and the controller can still cancel tau_d inside it. The
// window is handed back when the wheel grips (|s| < slip_off) and the command
// has stayed inside it for release_time: the window then does not act, and
// letting it go changes nothing (no torque step).
//
// A priori (always, so before any slip is seen too): |tau_i| <= wheel_torque_max = 1.5 m g r,
// what the whole weight on one wheel carries at mu = 1.5 (more spins the
// wheel on any floor; rubber on dry concrete is about 0.8-1).
//
// Tipping: the drive torques' reaction T = tau_R + tau_L pitches the
// platform; every normal load stays positive for T in (T_lo, T_hi) from the
// geometry (friction_plant.hpp's load model):
//   T_hi = m_G g a - m g caster_back  (no back caster: m_G g a, where the front caster unloads)
//   T_lo = m_G g a - m g caster_front (no front caster: m_G g a)
// The sum is kept inside that interval with each end scaled towards 0 by
// tip_margin; the differential torque (steering) is kept. The lateral load
// transfer of cornering is not limited here.
//
// The latch: a spinning wheel's rate says nothing about the robot's motion
// (the ASMC's network would turn it into its estimate fhat and hold the
// torque that spins the wheel): while a wheel slips, ground_rate(i) = u_i / r
// stands in for it, and no controller learns or integrates (Fault::TractionLimited).
//
// Real-time safe: noexcept, no allocation, a fixed number of operations.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "wmr/config_error.hpp"
#include "wmr/paper_values.hpp"
#include "wmr/robot_limits.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/status.hpp"
#include "wmr/tracking.hpp"
#include "wmr/types.hpp"

namespace wmr {

template <class Scalar>
struct TractionConfig {
  bool enabled{false};                ///< off: the controllers are the paper's (no effect at all)
  Scalar slip_on{Scalar(0.15)};       ///< |s| above: the wheel slips (m/s)
  Scalar slip_off{Scalar(0.05)};      ///< |s| below: it grips again (m/s)
  Scalar slip_target{Scalar(0.03)};   ///< the PI loop's slip speed while the window acts (m/s), < slip_off
  Scalar bandwidth{30};               ///< w_n of the slip loop (rad/s)
  Scalar release_time{Scalar(0.2)};   ///< gripping and inside the window this long: window released (s)
  Scalar wheel_inertia{Scalar(0.1)};  ///< I_W, the wheel's spin inertia (kg m^2)
  Scalar r{Scalar(0.15)};             ///< wheel radius (m)
  Scalar b{Scalar(0.3)};              ///< half the wheel separation (m)
  Scalar dt{Scalar(paper::kDt)};      ///< control period (s)
  /// |tau_i| above this spins the wheel on any floor: mu_max m g r with mu_max = 1.5 (rubber on
  /// dry concrete is about 0.8-1; the whole weight on one wheel). N m.
  Scalar wheel_torque_max{std::numeric_limits<Scalar>::infinity()};
  Scalar tip_low{-std::numeric_limits<Scalar>::infinity()};  ///< smallest torque sum allowed (N m)
  Scalar tip_high{std::numeric_limits<Scalar>::infinity()};  ///< largest (N m)

  /// Enabled, with the robot's geometry: I_W, r, b, and the tipping interval
  /// from the casters, each end scaled by tip_margin (0 < margin <= 1) towards 0.
  /// A robot that does not stand on its casters (!statically_stable()) gets
  /// no tipping limit.
  static TractionConfig from_robot(const RobotParameters<Scalar>& p, Scalar dt, Scalar g = Scalar(kGravity),
                                   Scalar tip_margin = Scalar(kTipMargin)) noexcept {
    TractionConfig c;
    c.enabled = true;
    c.wheel_inertia = p.I_W;
    c.r = p.r;
    c.b = p.b;
    c.dt = dt;
    c.wheel_torque_max = Scalar(1.5) * (p.m_G + Scalar(2) * p.m_W) * g * p.r;
    if (p.statically_stable()) {
      const TorqueSumInterval<Scalar> tip = tipping_interval(p, g);  // robot_limits.hpp
      // Shrunk towards 0 (standing still, which statically_stable() puts inside), not
      // towards the middle: a robot with G near its axle keeps some braking.
      c.tip_low = tip.low * tip_margin;
      c.tip_high = tip.high * tip_margin;
    }
    return c;
  }

  ConfigError check() const noexcept {
    if (!enabled) return ConfigError::None;
    const Scalar all[] = {slip_on, slip_off, slip_target, bandwidth, release_time, wheel_inertia, r, b, dt};
    for (Scalar v : all)
      if (!std::isfinite(v)) return ConfigError::NonFinite;
    if (std::isnan(tip_low) || std::isnan(tip_high) || std::isnan(wheel_torque_max)) return ConfigError::NonFinite;
    if (!(slip_off > 0 && slip_off < slip_on && slip_target > 0 && slip_target < slip_off && bandwidth > 0 &&
          release_time >= 0 && wheel_inertia > 0 && r > 0 && b > 0 && dt > 0 && tip_low < tip_high &&
          wheel_torque_max > 0))
      return ConfigError::BadTraction;
    return ConfigError::None;
  }
};

template <class Scalar>
class TractionControl {
 public:
  static constexpr bool kAvailable = true;

  void reset() noexcept {
    for (int i = 0; i < 2; ++i) {
      wheel_[i] = Wheel{};
    }
    last_tau_.setZero();
    s_.setZero();
    ground_.setZero();
  }

  /// Observe the slip from the measurement (call once per step, first).
  void observe(const TractionConfig<Scalar>& c, const Measurement<Scalar>& m) noexcept {
    if (!c.enabled) return;
    const Scalar th = m.pose[2];
    const Scalar u = m.pose_rate[0] * std::cos(th) + m.pose_rate[1] * std::sin(th);
    const Scalar w = m.pose_rate[2];
    ground_ << u + c.b * w, u - c.b * w;
    for (int i = 0; i < 2; ++i) {
      s_[i] = c.r * m.wheel_rates[i] - ground_[i];
      Wheel& wh = wheel_[i];
      const Scalar a = std::fabs(s_[i]);
      if (!wh.slipping && a > c.slip_on) {
        wh.slipping = true;
        // The window opens at the torque that made it slip, in the slip's direction.
        if (s_[i] > 0) {
          if (!wh.upper_on) wh.U = std::max(last_tau_[i], Scalar(0));
          wh.upper_on = true;
        } else {
          if (!wh.lower_on) wh.L = std::min(last_tau_[i], Scalar(0));
          wh.lower_on = true;
        }
        wh.calm = 0;
      } else if (wh.slipping && a < c.slip_off) {
        wh.slipping = false;
      }
    }
  }

  /// observe() (on a finite measurement) and effective(): what a controller's
  /// step does first. m itself (no copy) when traction control is off or no
  /// wheel is latched; else this object's copy, valid until the next view().
  const Measurement<Scalar>& view(const TractionConfig<Scalar>& c, const Measurement<Scalar>& m) noexcept {
    if (!c.enabled) return m;
    if (finite_all(m.pose) && finite_all(m.pose_rate) && finite_all(m.wheel_rates)) observe(c, m);
    if (!wheel_[0].slipping && !wheel_[1].slipping)
      return m;  // nothing latched: m itself, as effective() would copy it
    eff_ = effective(c, m);
    return eff_;
  }

  /// The measurement the law should use: a slipping wheel's rate replaced by
  /// its ground-consistent rate u_i / r (the latch); m itself otherwise.
  Measurement<Scalar> effective(const TractionConfig<Scalar>& c, const Measurement<Scalar>& m) const noexcept {
    Measurement<Scalar> e = m;
    if (c.enabled)
      for (int i = 0; i < 2; ++i)
        if (wheel_[i].slipping) e.wheel_rates[i] = ground_[i] / c.r;
    return e;
  }

  /// Bound tau (in place) by the windows and the tipping interval; flags in st.
  void limit(const TractionConfig<Scalar>& c, ControlVector<Scalar>& tau, StepStatus& st) noexcept {
    if (!c.enabled) return;
    const Scalar kp = Scalar(2) * c.bandwidth * c.wheel_inertia / c.r;
    const Scalar ki = c.bandwidth * c.bandwidth * c.wheel_inertia / c.r;
    for (int i = 0; i < 2; ++i) {
      Wheel& wh = wheel_[i];
      bool clamped = false;
      if (!(std::fabs(tau[i]) <= c.wheel_torque_max)) {  // more than any floor carries
        tau[i] = tau[i] > 0 ? c.wheel_torque_max : -c.wheel_torque_max;
        clamped = true;
      }
      if (wh.upper_on) {
        const Scalar err = s_[i] - c.slip_target;
        // A reverse torque brakes the spinning rim, at most kp slip_on (the loop's push at slip_on).
        const Scalar edge = std::max(wh.U - kp * err, -kp * c.slip_on);
        if (tau[i] > edge) {
          tau[i] = edge;
          clamped = true;
          wh.U = std::max(wh.U - ki * err * c.dt, Scalar(0));  // integrate only while it acts (anti-windup)
        }
      }
      if (wh.lower_on) {
        const Scalar err = s_[i] + c.slip_target;
        const Scalar edge = std::min(wh.L - kp * err, kp * c.slip_on);
        if (tau[i] < edge) {
          tau[i] = edge;
          clamped = true;
          wh.L = std::min(wh.L - ki * err * c.dt, Scalar(0));
        }
      }
      if (clamped) st.set(Fault::TractionLimited);
      // Hand back once gripping and not clamped for release_time.
      if (!wh.slipping && !clamped) {
        wh.calm += c.dt;
        if (wh.calm >= c.release_time) wh.upper_on = wh.lower_on = false;
      } else {
        wh.calm = 0;
      }
      if (wh.slipping) st.set(Fault::TractionLimited);
    }
    const Scalar T = tau[0] + tau[1];
    if (T > c.tip_high || T < c.tip_low) {
      const Scalar shift = ((T > c.tip_high ? c.tip_high : c.tip_low) - T) / 2;
      tau[0] += shift;
      tau[1] += shift;
      st.set(Fault::TipLimited);
    }
  }

  /// The torque actually sent (after every other limit): where a new window opens.
  void commit(const ControlVector<Scalar>& tau) noexcept { last_tau_ = tau; }

  /// True while a window bounds wheel i.
  bool window_active(int i) const noexcept { return wheel_[i].upper_on || wheel_[i].lower_on; }
  /// The observed slip speeds (m/s).
  const Vector2<Scalar>& slip() const noexcept { return s_; }

 private:
  struct Wheel {
    bool slipping{false};
    bool upper_on{false}, lower_on{false};
    Scalar U{0}, L{0};
    Scalar calm{0};
  };
  Wheel wheel_[2];
  ControlVector<Scalar> last_tau_ = ControlVector<Scalar>::Zero();
  Vector2<Scalar> s_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> ground_ = Vector2<Scalar>::Zero();
  Measurement<Scalar> eff_{};
};

/// The controllers' traction policy without traction control: every call a
/// no-op, nothing compiled in (firmware that does not drive on friction-limited
/// floors: firmware/src/app.hpp). A config with traction.enabled is refused by
/// the controller's init() (ConfigError::BadTraction).
template <class Scalar>
class NoTractionControl {
 public:
  static constexpr bool kAvailable = false;
  void reset() noexcept {}
  const Measurement<Scalar>& view(const TractionConfig<Scalar>&, const Measurement<Scalar>& m) noexcept { return m; }
  void limit(const TractionConfig<Scalar>&, ControlVector<Scalar>&, StepStatus&) noexcept {}
  void commit(const ControlVector<Scalar>&) noexcept {}
};

}  // namespace wmr
