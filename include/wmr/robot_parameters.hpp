// Robot parameters (Table 1 of the paper) and the coefficient matrices of the
// reduced dynamics, eq. (13), as corrected in docs/MODEL.md.
#pragma once

#include <array>
#include <cmath>

#include "wmr/config_error.hpp"
#include "wmr/types.hpp"

namespace wmr {

/// Physical parameters of the differential-drive robot (Figure 1, Table 1).
/// The generalised mass is Mbar = diag(m_G, m_G, I_G + 2 I_D, ., ., ., I_w, I_w),
/// I_w = m_W r^2 + I_W: the platform mass m_G enters translation, the wheels
/// enter only through I_w and I_D (the paper's model).
///
/// A skid-steer robot (docs/MODEL.md 17) has wheels_per_side > 1 equal drive
/// wheels on each side, at the longitudinal positions wheel_x (the same on
/// both sides, relative to M, the centre of the wheel contacts: their mean is
/// 0), the wheels of a side turning together (one motor per side, or two
/// driven as one, as ros2_control's diff_drive_controller drives them); m_W,
/// I_W and I_D are then one wheel's and b half the track. The controllers see
/// its equivalent differential drive (equivalent_drive()); the plants with
/// contacts (--plant friction, mujoco) simulate every wheel.
template <class Scalar>
struct RobotParameters {
  static constexpr int kMaxWheelsPerSide = 4;

  Scalar m_G{10};            ///< platform mass (kg)
  Scalar I_G{4};             ///< platform yaw inertia about G (kg m^2)
  Scalar a{Scalar(0.2)};     ///< distance from M (axle midpoint) forward to G (m)
  Scalar m_W{2};             ///< mass of one drive wheel (kg)
  Scalar I_W{Scalar(0.1)};   ///< wheel inertia about its axle (kg m^2)
  Scalar I_D{Scalar(0.05)};  ///< wheel inertia about a diameter (kg m^2)
  Scalar b{Scalar(0.3)};     ///< half of the wheel separation (m)
  Scalar r{Scalar(0.15)};    ///< wheel radius (m)
  /// Where the platform rests besides its wheels (not in the paper's planar
  /// model; used by the plants with normal loads, --plant friction|mujoco,
  /// and by traction control, docs/MODEL.md 13): the contact point of the
  /// foremost caster ahead of M (m, >= 0) and of the rearmost behind it
  /// (m, <= 0); 0 = no caster on that side. Table 1 has none: one ball
  /// caster 0.45 m ahead (2a + 0.05, data/wmr.urdf's caster_link).
  Scalar caster_front{Scalar(0.45)};
  Scalar caster_back{0};   ///< rearmost caster contact, behind M (m, <= 0; 0: none)
  int wheels_per_side{1};  ///< drive wheels on each side, 1 (differential drive) to kMaxWheelsPerSide
  /// The longitudinal positions of one side's wheels ahead of M (m), the
  /// first wheels_per_side used (one wheel: 0).
  std::array<Scalar, kMaxWheelsPerSide> wheel_x{};
  /// The ICR expansion factor chi of a skid-steer robot (docs/MODEL.md 17):
  /// its equivalent differential drive has the half track chi b. 0: derived
  /// from the layout (icr_expansion()); a measured value is >= 1.
  Scalar icr_factor{0};

  /// Table 1 of the paper.
  static RobotParameters table1() noexcept { return RobotParameters{}; }

  template <class T>
  RobotParameters<T> cast() const noexcept {
    RobotParameters<T> c;
    c.m_G = T(m_G), c.I_G = T(I_G), c.a = T(a), c.m_W = T(m_W), c.I_W = T(I_W), c.I_D = T(I_D);
    c.b = T(b), c.r = T(r), c.caster_front = T(caster_front), c.caster_back = T(caster_back);
    c.wheels_per_side = wheels_per_side;
    for (int j = 0; j < kMaxWheelsPerSide; ++j) c.wheel_x[j] = T(wheel_x[j]);
    c.icr_factor = T(icr_factor);
    return c;
  }

  /// True for more than one drive wheel per side.
  bool skid_steer() const noexcept { return wheels_per_side > 1; }

  /// The first problem of the parameters, or ConfigError::None: every
  /// parameter finite, masses, radius and separation positive, inertias >= 0,
  /// the wheel layout as RobotParameters' comment says.
  ConfigError check() const noexcept {
    const Scalar all[] = {m_G, I_G, a, m_W, I_W, I_D, b, r, caster_front, caster_back, icr_factor};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    for (Scalar x : wheel_x)
      if (!std::isfinite(x)) return ConfigError::NonFinite;
    if (!(m_G > 0 && m_W > 0)) return ConfigError::NonPositiveMass;
    if (!(b > 0 && r > 0)) return ConfigError::NonPositiveLength;
    if (!(I_G >= 0 && I_W >= 0 && I_D >= 0)) return ConfigError::NegativeInertia;
    if (!(caster_front >= 0 && caster_back <= 0)) return ConfigError::CasterSide;
    if (wheels_per_side < 1 || wheels_per_side > kMaxWheelsPerSide) return ConfigError::BadWheelLayout;
    if (!(icr_factor == 0 || icr_factor >= 1)) return ConfigError::BadWheelLayout;
    if (!skid_steer()) return wheel_x[0] == 0 ? ConfigError::None : ConfigError::BadWheelLayout;
    if (caster_front != 0 || caster_back != 0) return ConfigError::BadWheelLayout;
    Scalar sum = 0, span = 0;
    for (int j = 0; j < wheels_per_side; ++j) {
      sum += wheel_x[j];
      span = std::fmax(span, std::fabs(wheel_x[j]));
      for (int k = 0; k < j; ++k)
        if (!(std::fabs(wheel_x[j] - wheel_x[k]) > Scalar(1e-6))) return ConfigError::BadWheelLayout;
    }
    if (!(std::fabs(sum) <= Scalar(1e-6) * Scalar(wheels_per_side) * std::fmax(span, Scalar(1))))
      return ConfigError::BadWheelLayout;
    return ConfigError::None;
  }

  /// The foremost and rearmost wheel contacts ahead of M (m): 0 and 0 for one wheel per side.
  Scalar front_wheel_x() const noexcept {
    Scalar x = wheel_x[0];
    for (int j = 1; j < wheels_per_side && j < kMaxWheelsPerSide; ++j) x = std::fmax(x, wheel_x[j]);
    return x;
  }
  Scalar rear_wheel_x() const noexcept {
    Scalar x = wheel_x[0];
    for (int j = 1; j < wheels_per_side && j < kMaxWheelsPerSide; ++j) x = std::fmin(x, wheel_x[j]);
    return x;
  }

  /// True when the platform rests on its wheels and casters with every load
  /// positive at standstill: G strictly between the axle and a caster on its
  /// side (or on the axle with a caster on either side); a skid-steer robot:
  /// G strictly between its rear and front wheels.
  bool statically_stable() const noexcept {
    if (skid_steer()) return a > rear_wheel_x() && a < front_wheel_x();
    if (a > 0) return caster_front > a;
    if (a < 0) return caster_back < a;
    return caster_front > 0 || caster_back < 0;
  }

  /// The ICR expansion factor chi >= 1 (docs/MODEL.md 17): icr_factor when
  /// given, 1 for a differential drive, else the quasi-static spin of the
  /// robot about M on a Coulomb floor with equal wheel loads: a side's rims
  /// turning at rho = chi b per unit yaw rate, wheel j slides at
  /// (b - rho, x_j) and the floor's forces, mu N along minus the sliding
  /// direction, have no yaw moment about M:
  ///   sum_j (b rho - (x_j^2 + b^2)) / sqrt((rho - b)^2 + x_j^2) = 0,
  /// each term increasing in rho; the root lies in [b, b + max x_j^2 / b]
  /// (bisection to round-off). Two wheels per side at +-L: chi = 1 + (L/b)^2.
  Scalar icr_expansion() const noexcept {
    if (icr_factor > 0) return icr_factor;
    if (!skid_steer()) return Scalar(1);
    Scalar x2max = 0;
    for (int j = 0; j < wheels_per_side; ++j) x2max = std::fmax(x2max, wheel_x[j] * wheel_x[j]);
    Scalar lo = b, hi = b + x2max / b;
    for (int it = 0; it < 200 && lo < hi; ++it) {
      const Scalar mid = lo + (hi - lo) / 2;
      if (!(mid > lo && mid < hi)) break;
      Scalar f = 0;
      for (int j = 0; j < wheels_per_side; ++j) {
        const Scalar x = wheel_x[j], d = mid - b;
        const Scalar q = std::sqrt(d * d + x * x);
        f += q > 0 ? (b * mid - (x * x + b * b)) / q : Scalar(0);
      }
      (f < 0 ? lo : hi) = mid;
    }
    return (lo + (hi - lo) / 2) / b;
  }

  /// What the controllers see (docs/MODEL.md 17): the robot itself for one
  /// wheel per side; for a skid-steer robot its equivalent differential drive,
  /// half track chi b, one wheel per side with a side's mass n m_W and spin
  /// inertia n I_W, I_D = n I_D + m_W sum_j x_j^2 (the wheels' yaw inertia
  /// about their side's centre), and the front and rear wheels as the
  /// casters: they carry the pitch moment (the tipping limits of robot_limits.hpp).
  RobotParameters equivalent_drive() const noexcept {
    if (!skid_steer()) return *this;
    RobotParameters e = *this;
    const Scalar n = Scalar(wheels_per_side);
    Scalar sx2 = 0;
    for (int j = 0; j < wheels_per_side && j < kMaxWheelsPerSide; ++j) sx2 += wheel_x[j] * wheel_x[j];
    e.b = icr_expansion() * b;
    e.m_W = n * m_W;
    e.I_W = n * I_W;
    e.I_D = n * I_D + m_W * sx2;
    e.caster_front = front_wheel_x();
    e.caster_back = rear_wheel_x();
    e.wheels_per_side = 1;
    e.wheel_x = {};
    e.icr_factor = 0;
    return e;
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
