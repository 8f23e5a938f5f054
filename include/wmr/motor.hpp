// The drive motors: the torque envelope of a DC motor, seen at the wheel
// (after any gearbox), in front of each wheel of the plant (plant.hpp).
//
// Model (docs/MODEL.md, "Actuators"): a permanent-magnet DC motor with a
// voltage-limited drive and a current limit. With armature resistance R,
// torque constant k (= back-EMF constant), gear ratio and supply voltage
// folded into two numbers at the wheel,
//   stall torque   tau_s   = k V_max / R       torque at rest, full voltage
//                                              (= the current limit I_max k)
//   no-load speed  omega_0 = V_max / k         speed at full voltage, no load
// the torque at wheel speed omega is tau = (k/R) (V - k omega), so the
// voltage limit |V| <= V_max gives
//   tau in [-tau_s (1 + omega/omega_0), tau_s (1 - omega/omega_0)]   (voltage)
// and the current limit |I| <= tau_s / k gives
//   tau in [-tau_s, tau_s]                                           (current)
// A commanded torque tau_cmd is clamped to the voltage interval, then to the
// current interval. While the two overlap (|omega| <= 2 omega_0) that is the
// clamp to their intersection,
//   tau in [max(-tau_s, -tau_s (1 + omega/omega_0)), min(tau_s, tau_s (1 - omega/omega_0))]:
// the available forward torque falls linearly from tau_s at rest to 0 at
// omega_0 (and is a braking torque beyond it), braking is allowed up to tau_s
// at any forward speed; the same mirrored for omega < 0. A wheel pushed
// beyond 2 omega_0 by outside forces (the intervals no longer overlap) gets
// the current limit's braking torque -tau_s sign(omega). So a wheel cannot
// exceed its no-load speed by its own drive.
//
// Assumptions: the torque follows the command instantly (the electrical time
// constant L/R, milliseconds, is neglected against the mechanical one); the
// drive regenerates into an ideal supply (braking is as strong as driving);
// the current limit equals the stall current (a motor whose driver limits the
// current below stall is described by that lower torque as tau_s); no
// friction, no cogging, no temperature; the motor's own rotor inertia is part
// of the wheel inertia I_W. Both wheels have the same motor.
//
// Units: tau_s in N m at the wheel, omega_0 in rad/s at the wheel, omega the
// wheel rate phidot (positive rolls forward), tau positive drives forward.
// Infinity means no limit:
//   stall_torque = inf                       no motor model (the paper's robot,
//                                            and the default); no_load_speed is
//                                            then not used
//   stall_torque finite, no_load_speed = inf a pure torque limit |tau| <= tau_s
//   both finite                              the envelope above
// Preconditions: stall_torque >= 0 (0: a dead motor), no_load_speed > 0; NaN
// in either means no motor model.
#pragma once

#include <cmath>
#include <limits>

#include "wmr/config_error.hpp"
#include "wmr/field.hpp"
#include "wmr/types.hpp"

namespace wmr {

template <class Scalar>
struct MotorLimits {
  Scalar stall_torque = std::numeric_limits<Scalar>::infinity();   ///< tau_s, N m at the wheel (inf: no model)
  Scalar no_load_speed = std::numeric_limits<Scalar>::infinity();  ///< omega_0, rad/s at the wheel (inf: no fall-off)

  /// Its declared fields (field.hpp): the tools' --motor-stall-torque, --motor-no-load-speed.
  template <class Self, class Visit>
  static void visit_fields(Self& c, Visit&& visit) {
    visit(c.stall_torque,
          FieldSpec{"motor-stall-torque", "N_M", "tau", "N m", "drive motor: torque at the wheel at rest", 1e-3, 1e6,
                    false, 0, 0, false, "the URDF's <limit effort> by default, else none", 1, "no motor model"});
    visit(c.no_load_speed, FieldSpec{"motor-no-load-speed", "RAD_PER_S", "w", "rad/s",
                                     "drive motor: wheel speed where its torque falls to 0", 1e-3, 1e6, false, 0, 0,
                                     false, "the URDF's <limit velocity> by default, else none", 1, "no fall-off"});
  }

  /// No motor model: every commanded torque reaches the wheel (the default).
  static MotorLimits none() noexcept { return MotorLimits{}; }

  /// True when the envelope limits anything: a finite stall torque.
  bool active() const noexcept {
    return stall_torque < std::numeric_limits<Scalar>::infinity() && stall_torque >= Scalar(0);
  }

  template <class T>
  MotorLimits<T> cast() const noexcept {
    return MotorLimits<T>{static_cast<T>(stall_torque), static_cast<T>(no_load_speed)};
  }
};

/// The torque the wheel gets for the commanded torque `tau` at wheel speed
/// `omega` (rad/s): the voltage-limited envelope, then the current limit (see
/// the top of this file). `tau` itself, bit for bit, when `m` is not active.
template <class Scalar>
Scalar motor_torque(const MotorLimits<Scalar>& m, Scalar tau, Scalar omega) noexcept {
  if (!m.active()) return tau;
  const Scalar ts = m.stall_torque;
  const Scalar u = omega / m.no_load_speed;  // omega / omega_0; 0 for omega_0 = inf
  const Scalar hi = ts * (Scalar(1) - u);    // voltage limit, forward
  const Scalar lo = -ts * (Scalar(1) + u);   // voltage limit, backward
  Scalar out = tau;
  if (out > hi) out = hi;
  if (out < lo) out = lo;
  if (out > ts) out = ts;  // current limit
  if (out < -ts) out = -ts;
  return out;
}

/// The factor in (0, 1] that scales the wheel-rate command v (both wheels
/// alike: the arc it drives is kept) to at most `share` of the motor's
/// no-load speed; 1 when `m` is not active, v is within, or anything is not
/// finite: pure pursuit's wheel-rate command asks no more than the motor
/// gives (issue 22).
template <class Scalar>
Scalar motor_speed_scale(const MotorLimits<Scalar>& m, const Vector2<Scalar>& v, Scalar share) noexcept {
  if (!m.active()) return Scalar(1);
  const Scalar cap = share * m.no_load_speed;
  const Scalar peak = std::fmax(std::fabs(v[0]), std::fabs(v[1]));
  if (!(peak > cap) || !std::isfinite(peak) || !(cap > Scalar(0))) return Scalar(1);
  return cap / peak;
}

/// A controller config's check of its motor model: no NaN (NonFinite), a
/// stall torque >= 0 and a no-load speed > 0 (NonPositiveBound); infinity is
/// "no limit" (the default).
template <class Scalar>
ConfigError check_motor(const MotorLimits<Scalar>& m) noexcept {
  if (std::isnan(m.stall_torque) || std::isnan(m.no_load_speed)) return ConfigError::NonFinite;
  if (!(m.stall_torque >= Scalar(0) && m.no_load_speed > Scalar(0))) return ConfigError::NonPositiveBound;
  return ConfigError::None;
}

/// Both wheels: tau = [tau_R, tau_L] at wheel rates v = [phidot_R, phidot_L].
template <class Scalar>
ControlVector<Scalar> motor_torque(const MotorLimits<Scalar>& m, const ControlVector<Scalar>& tau,
                                   const Vector2<Scalar>& v) noexcept {
  if (!m.active()) return tau;
  return ControlVector<Scalar>(motor_torque(m, tau[0], v[0]), motor_torque(m, tau[1], v[1]));
}

}  // namespace wmr
