// Robot parameters (Table 1 of the paper) and the coefficient matrices of the
// reduced dynamics, eq. (13), as corrected in docs/MODEL.md.
#pragma once

#include <cmath>

#include "wmr/config_error.hpp"
#include "wmr/types.hpp"

namespace wmr {

/// Physical parameters of the differential-drive robot (Figure 1, Table 1).
/// The generalised mass is Mbar = diag(m_G, m_G, I_G + 2 I_D, ., ., ., I_w, I_w),
/// I_w = m_W r^2 + I_W: the platform mass m_G enters translation, the wheels
/// enter only through I_w and I_D (the paper's model).
template <class Scalar>
struct RobotParameters {
  Scalar m_G{10};    ///< platform mass (kg)
  Scalar I_G{4};     ///< platform yaw inertia about G (kg m^2)
  Scalar a{0.2};     ///< distance from M (axle midpoint) forward to G (m)
  Scalar m_W{2};     ///< mass of one drive wheel (kg)
  Scalar I_W{0.1};   ///< wheel inertia about its axle (kg m^2)
  Scalar I_D{0.05};  ///< wheel inertia about a diameter (kg m^2)
  Scalar b{0.3};     ///< half of the wheel separation (m)
  Scalar r{0.15};    ///< wheel radius (m)
  /// Where the platform rests besides its wheels (not in the paper's planar
  /// model; used by the plants with normal loads, --plant friction|mujoco,
  /// and by traction control, docs/MODEL.md 13): the contact point of the
  /// foremost caster ahead of M (m, >= 0) and of the rearmost behind it
  /// (m, <= 0); 0 = no caster on that side. Table 1 has none: one ball
  /// caster 0.45 m ahead (2a + 0.05, data/wmr.urdf's caster_link).
  Scalar caster_front{0.45};
  Scalar caster_back{0};  ///< rearmost caster contact, behind M (m, <= 0; 0: none)

  /// Table 1 of the paper.
  static RobotParameters table1() noexcept { return RobotParameters{}; }

  template <class T>
  RobotParameters<T> cast() const noexcept {
    return RobotParameters<T>{T(m_G), T(I_G), T(a), T(m_W),          T(I_W),
                              T(I_D), T(b),   T(r), T(caster_front), T(caster_back)};
  }

  /// The first problem of the parameters, or ConfigError::None: every
  /// parameter finite, masses, radius and separation positive, inertias >= 0.
  ConfigError check() const noexcept {
    const Scalar all[] = {m_G, I_G, a, m_W, I_W, I_D, b, r, caster_front, caster_back};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    if (!(m_G > 0 && m_W > 0)) return ConfigError::NonPositiveMass;
    if (!(b > 0 && r > 0)) return ConfigError::NonPositiveLength;
    if (!(I_G >= 0 && I_W >= 0 && I_D >= 0)) return ConfigError::NegativeInertia;
    if (!(caster_front >= 0 && caster_back <= 0)) return ConfigError::CasterSide;
    return ConfigError::None;
  }

  /// True when the platform rests on its wheels and casters with every load
  /// positive at standstill: G strictly between the axle and a caster on its
  /// side (or on the axle with a caster on either side).
  bool statically_stable() const noexcept {
    if (a > 0) return caster_front > a;
    if (a < 0) return caster_back < a;
    return caster_front > 0 || caster_back < 0;
  }

  /// True when check() finds nothing.
  bool valid() const noexcept { return check() == ConfigError::None; }
};

/// Coefficients of eq. (13), corrected (docs/MODEL.md):
///   M v' + B(w) v + Q gdd + (1/r) B(w) gd + Cc w etad [1;1] + G etadd + tau_d = tau
/// with M = [[m11, m12], [m12, m11]], Q = [[Q1, Q2], [Q2, Q1]],
/// B(w) = Bc w J, G = Gc [1; -1]. Every matrix is S1^T Mbar S_i.
template <class Scalar>
struct ReducedDynamics {
  Scalar m11{}, m12{};  ///< M = S1^T Mbar S1
  Scalar Q1{}, Q2{};    ///< Q = S1^T Mbar S2
  Scalar Bc{};          ///< B(w) = Bc w J
  Scalar Cc{};          ///< Cw = Cc w [1; 1]   (the paper has the wrong sign)
  Scalar Gc{};          ///< G = Gc [1; -1]
  Scalar inv_r{};       ///< 1/r, for the (1/r) B(w) gd term missing in the paper

  static ReducedDynamics from(const RobotParameters<Scalar>& p) noexcept {
    ReducedDynamics d;
    const Scalar r2 = p.r * p.r, b2 = p.b * p.b, a2 = p.a * p.a;
    const Scalar Iyaw = p.I_G + Scalar(2) * p.I_D;
    d.m11 = p.m_G * (r2 / 4 + a2 * r2 / (4 * b2)) + r2 / (4 * b2) * Iyaw + p.m_W * r2 + p.I_W;
    d.m12 = p.m_G * (r2 / 4 - a2 * r2 / (4 * b2)) - r2 / (4 * b2) * Iyaw;
    // Q_{1,2} = m_G r/4 (1 +- a^2/b^2) +- r/(4 b^2)(I_G + 2 I_D); the paper's r/(4b) is
    // dimensionally wrong.
    d.Q1 = p.m_G * p.r / 4 * (1 + a2 / b2) + p.r / (4 * b2) * Iyaw;
    d.Q2 = p.m_G * p.r / 4 * (1 - a2 / b2) - p.r / (4 * b2) * Iyaw;
    d.Bc = p.m_G * p.a * r2 / (2 * p.b);
    d.Cc = -p.m_G * p.r / 2;
    d.Gc = p.m_G * p.a * p.r / (2 * p.b);
    d.inv_r = Scalar(1) / p.r;
    return d;
  }

  Matrix2<Scalar> M() const noexcept {
    Matrix2<Scalar> m;
    m << m11, m12, m12, m11;
    return m;
  }
  Matrix2<Scalar> Q() const noexcept {
    Matrix2<Scalar> q;
    q << Q1, Q2, Q2, Q1;
    return q;
  }
  /// B(w) v = Bc w J v.
  Vector2<Scalar> B_times(Scalar w, const Vector2<Scalar>& v) const noexcept { return (Bc * w) * apply_J(v); }
};

}  // namespace wmr
