// Friction in each wheel's bearings and gearbox: an unmodelled dynamics of the
// plant (issue 23, item 4: work for the networks that is nonlinear in the
// state). No controller knows it; the plants subtract it from the torque the
// wheel gets (after the motor envelope, motor.hpp):
//
//   tau_f(phidot) = viscous phidot + coulomb tanh(phidot / coulomb_speed)
//
// the classic viscous + Coulomb law of drivetrain friction, with the sign
// function of Coulomb friction smoothed by tanh over coulomb_speed (rad/s) so
// that the RK4 right-hand side stays smooth at phidot = 0 (a stuck wheel is
// not modelled: no stiction). Units: viscous N m s/rad, coulomb N m, both at
// the wheel (docs/MODEL.md 19). Both wheels have the same friction; zero
// (the default) is the paper's robot, bit for bit.
#pragma once

#include <cmath>

#include "wmr/config_error.hpp"
#include "wmr/field.hpp"
#include "wmr/motor.hpp"
#include "wmr/types.hpp"

namespace wmr {

template <class Scalar>
struct BearingFriction {
  Scalar viscous{0};                  ///< N m s/rad at the wheel
  Scalar coulomb{0};                  ///< N m at the wheel
  Scalar coulomb_speed{Scalar(0.1)};  ///< rad/s: the tanh's width (sign(phidot) beyond a few times it)

  /// Its fields, declared once (field.hpp): the tools' --bearing-viscous, --bearing-coulomb.
  template <class Self, class Visit>
  static void visit_fields(Self& c, Visit&& visit) {
    visit(c.viscous, FieldSpec{"bearing-viscous", "N_M_S", "c", "N m s/rad at the wheel",
                               "viscous friction in each wheel's bearing and gearbox, tau_f = c phidot", 0, 1e3, false,
                               0, 0, false, "an unmodelled dynamics that no controller knows (docs/MODEL.md 19)"});
    visit(c.coulomb,
          FieldSpec{"bearing-coulomb", "N_M", "c", "N m at the wheel",
                    "Coulomb friction in each wheel's bearing and gearbox, tau_f = c tanh(phidot / 0.1 rad/s)", 0, 1e3,
                    false, 0, 0, false, "an unmodelled dynamics that no controller knows (docs/MODEL.md 19)"});
  }

  static constexpr BearingFriction none() noexcept { return {}; }
  /// Any friction at all: the plants skip the term otherwise (bit for bit).
  constexpr bool active() const noexcept { return viscous != Scalar(0) || coulomb != Scalar(0); }

  /// Friction torque on a wheel turning at phidot (opposes the motion).
  Scalar torque(Scalar phidot) const noexcept { return viscous * phidot + coulomb * std::tanh(phidot / coulomb_speed); }
  /// Both wheels: tau - tau_f(v).
  ControlVector<Scalar> after(const ControlVector<Scalar>& tau, const Vector2<Scalar>& v) const noexcept {
    return ControlVector<Scalar>(tau[0] - torque(v[0]), tau[1] - torque(v[1]));
  }

  template <class T>
  BearingFriction<T> cast() const noexcept {
    return {T(viscous), T(coulomb), T(coulomb_speed)};
  }
};

/// What both wheels get for the command tau at wheel rates v: the motor
/// envelope (motor.hpp), less the bearing friction; tau itself, bit for bit,
/// without either. Every plant's drive goes through it.
template <class Scalar>
ControlVector<Scalar> drive_torque(const MotorLimits<Scalar>& motor, const BearingFriction<Scalar>& bearing,
                                   const ControlVector<Scalar>& tau, const Vector2<Scalar>& v) noexcept {
  const ControlVector<Scalar> tm = motor_torque(motor, tau, v);
  return bearing.active() ? bearing.after(tm, v) : tm;
}

/// NonFinite for a NaN or an infinity, NonPositiveBound for a negative
/// coefficient or a coulomb_speed <= 0; else None.
template <class Scalar>
ConfigError check_bearing(const BearingFriction<Scalar>& f) noexcept {
  if (!std::isfinite(f.viscous) || !std::isfinite(f.coulomb) || !std::isfinite(f.coulomb_speed))
    return ConfigError::NonFinite;
  if (!(f.viscous >= Scalar(0) && f.coulomb >= Scalar(0) && f.coulomb_speed > Scalar(0)))
    return ConfigError::NonPositiveBound;
  return ConfigError::None;
}

}  // namespace wmr
