// What a robot can physically do, from its geometry and its motors
// (docs/MODEL.md 14): the static normal loads, the interval of drive torque
// sums that keeps every support loaded (the tipping limit), the static
// tip-over angles, and the default torque limit every controller but the
// paper's law gets (issue 22): the least of
//   the motors' stall torque                         (where the motors are known)
//   what a wheel carries, mu N_w r                   (mu = kNominalFriction: rubber on a dry floor)
//   each wheel's share of the tipping limit,         tip_margin x min(T_hi, -T_lo) / 2
// The controller's limit then also follows the motor's torque-speed line
// (motor.hpp), through its `motor` field: this is the constant cap on top.
//
// The load model is friction_plant.hpp's (docs/MODEL.md 13.1): quasi-static,
// the centre of mass G at axle height, the casters carrying the moment
// P = m_G g a - T of the platform's weight and of the drive torques'
// reaction T = tau_R + tau_L (nose-up).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "wmr/motor.hpp"
#include "wmr/robot_parameters.hpp"

namespace wmr {

/// The nominal floor friction of the default torque limit: rubber on dry
/// concrete or lino is about 0.8-1; 0.8 is also the friction and MuJoCo plants'
/// default floor (--floor-friction).
inline constexpr double kNominalFriction = 0.8;
/// The friction and MuJoCo plants' low-friction band (--patch-friction): a wet
/// or polished patch, the slippery interval of the paper's Examples.
inline constexpr double kBandFriction = 0.15;
/// The share of the tipping limit the default torque limit lets the wheels
/// use: traction.hpp's tip margin (the sum stays 20% inside the interval).
inline constexpr double kTipMargin = 0.8;
inline constexpr double kGravity = 9.81;  ///< m/s^2, as the plants'

/// Normal loads at rest (N): each drive wheel's, the front caster's, the back caster's.
template <class Scalar>
struct StaticLoads {
  Scalar wheel{}, front{}, back{};
};

/// The platform's weight shared between the wheels and the casters at rest
/// (T = 0; docs/MODEL.md 13.1). A robot that does not stand on its casters
/// (!statically_stable()) gets the whole weight on its wheels.
template <class Scalar>
StaticLoads<Scalar> static_loads(const RobotParameters<Scalar>& p, Scalar g = Scalar(kGravity)) noexcept {
  const Scalar m = p.m_G + Scalar(2) * p.m_W;
  const Scalar P = p.m_G * g * p.a;  // the moment the casters carry about the axle
  StaticLoads<Scalar> l;
  if (p.statically_stable()) {
    if (P > 0) l.front = P / p.caster_front;
    if (P < 0) l.back = P / p.caster_back;
  }
  l.wheel = (m * g - l.front - l.back) / Scalar(2);
  return l;
}

/// The torque sums T = tau_R + tau_L (N m) for which every support keeps a
/// positive load (docs/MODEL.md 13.1; traction.hpp's tipping limit):
///   high = m_G g a - m g caster_back   (no back caster: m_G g a, where the front caster unloads)
///   low  = m_G g a - m g caster_front  (no front caster: m_G g a)
/// (-inf, +inf) for a robot that does not stand on its casters: no limit is known.
template <class Scalar>
struct TorqueSumInterval {
  Scalar low{-std::numeric_limits<Scalar>::infinity()};
  Scalar high{std::numeric_limits<Scalar>::infinity()};
};

template <class Scalar>
TorqueSumInterval<Scalar> tipping_interval(const RobotParameters<Scalar>& p, Scalar g = Scalar(kGravity)) noexcept {
  TorqueSumInterval<Scalar> t;
  if (!p.statically_stable()) return t;
  const Scalar m = p.m_G + Scalar(2) * p.m_W;
  const Scalar P0 = p.m_G * g * p.a;
  t.high = p.caster_back < 0 ? P0 - m * g * p.caster_back : P0;
  t.low = p.caster_front > 0 ? P0 - m * g * p.caster_front : P0;
  return t;
}

/// The static tip-over angles (rad, >= 0): how far the platform pitches before
/// its centre of mass G passes over the support edge it pivots on, with G at
/// axle height (h = r above the floor: the plants' model).
///   nose_up:   about the axle while the wheels roll (no back caster): atan2(a, 0),
///              pi/2 for G ahead of the axle; about the back caster's contact
///              otherwise: atan2(a - caster_back, r)
///   nose_down: about the front caster's contact: atan2(caster_front - a, r);
///              about the axle without one: atan2(-a, 0)
/// An angle of 0 means the robot does not stand on that side (G already past the edge).
template <class Scalar>
struct TipOverAngles {
  Scalar nose_up{}, nose_down{};
};

template <class Scalar>
TipOverAngles<Scalar> tip_over_angles(const RobotParameters<Scalar>& p) noexcept {
  const Scalar zero(0), half_pi(1.5707963267948966);
  auto angle = [&](Scalar horizontal, Scalar height) {
    if (!(horizontal > zero)) return zero;                                    // G at or past the edge: no margin
    return height > zero ? Scalar(std::atan2(horizontal, height)) : half_pi;  // height 0: G over the axle at 90 deg
  };
  TipOverAngles<Scalar> t;
  t.nose_up = p.caster_back < zero ? angle(p.a - p.caster_back, p.r) : angle(p.a, zero);
  t.nose_down = p.caster_front > zero ? angle(p.caster_front - p.a, p.r) : angle(-p.a, zero);
  return t;
}

/// Which bound set the default torque limit.
enum class TorqueLimitSource { Motor, Traction, Tipping };

inline const char* to_string(TorqueLimitSource s) noexcept {
  switch (s) {
    case TorqueLimitSource::Motor: return "the motors' stall torque";
    case TorqueLimitSource::Traction: return "what a wheel carries at mu 0.8";  // kNominalFriction
    case TorqueLimitSource::Tipping: return "each wheel's share of the tipping limit";
  }
  return "?";
}

template <class Scalar>
struct TorqueLimit {
  Scalar value{};  ///< |tau_i| <= value (N m), finite and > 0
  TorqueLimitSource source{TorqueLimitSource::Traction};
  Scalar motor{std::numeric_limits<Scalar>::infinity()};    ///< the stall torque (inf: motors unknown)
  Scalar traction{};                                        ///< mu N_w r
  Scalar tipping{std::numeric_limits<Scalar>::infinity()};  ///< tip_margin min(T_hi, -T_lo) / 2 (inf: none known)
};

/// The default torque limit of a robot with drive motors `motor` (header
/// comment): finite and positive for every valid robot.
template <class Scalar>
TorqueLimit<Scalar> default_torque_limit(const RobotParameters<Scalar>& p, const MotorLimits<Scalar>& motor,
                                         Scalar mu = Scalar(kNominalFriction), Scalar tip_margin = Scalar(kTipMargin),
                                         Scalar g = Scalar(kGravity)) noexcept {
  TorqueLimit<Scalar> l;
  l.traction = mu * static_loads(p, g).wheel * p.r;
  const TorqueSumInterval<Scalar> tip = tipping_interval(p, g);
  const Scalar sym = std::min(tip.high, -tip.low);  // both signs of the sum
  if (std::isfinite(sym) && sym > 0) l.tipping = tip_margin * sym / Scalar(2);
  if (motor.active() && motor.stall_torque > 0) l.motor = motor.stall_torque;
  l.value = l.traction;
  l.source = TorqueLimitSource::Traction;
  if (l.tipping < l.value) {
    l.value = l.tipping;
    l.source = TorqueLimitSource::Tipping;
  }
  if (l.motor < l.value) {
    l.value = l.motor;
    l.source = TorqueLimitSource::Motor;
  }
  return l;
}

}  // namespace wmr
