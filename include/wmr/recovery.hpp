// Any-start supervisor for the controllers built on the tracking output of
// tracking.hpp (docs/MODEL.md, "Starting anywhere"). The paper's law, eq. (29),
// inverts h of eq. (17), whose determinant is -zeta1 r^2/(2b) (Remark 2): it is
// meaningful only while the target D lies ahead of the robot, and it is well
// conditioned only while D lies inside a cone around the heading. The paper's
// Examples never leave that domain (min zeta1 = 0.47 m = 0.95 C, max bearing
// 45 deg); a robot that starts with the target abeam, behind, or on top of it
// does, and there the law asks for torques of hundreds of N m and diverges.
//
// The supervisor leaves the law untouched inside its domain and hands the robot
// to a turn-toward-target law outside it (docs/MODEL.md 9.5a):
//   alpha = atan2(zeta2, zeta1),  rho = |zeta|              bearing and range of D
//   domain: |alpha| <= 46 deg and zeta1 >= 0.6 C             (the paper's Examples stay inside)
//   leave the domain -> recovery; back inside with |e| <= C -> hand-over
//   tau = tau_law                       while w = 1 (bit for bit: the law alone)
//   tau = w tau_law + (1 - w) tau_rec   w ramps 0 -> 1 over 0.5 s at the hand-over,
//                                       1 -> 0 over 50 ms on leaving the domain
// The recovery law drives the wheels to the speeds of "turn toward D, drive
// to C behind it":
//   u_ref = max(cos alpha, 0) sat(RT_pD_dot_1 + k (zeta1 - C), u_cap)
//   w_ref = sat(k_alpha alpha + w_D, w_cap),   w_D: bearing rate of the moving D
//   u_cap = 2 |pD_dot| + Lambda_1 C,  w_cap = u_cap / C,  k_alpha = 2 w_cap / pi,
//   with a torque limit also u_cap <= |pD_dot| + sqrt(2 a_u |zeta1 - C|), w_cap <= sqrt(2 a_w |alpha|):
//   no faster than the robot stops in what is left, a_u, a_w what half the limit gives
//   k = max(Lambda_1, k_alpha)
//   v_ref = [(u_ref + b w_ref)/r, (u_ref - b w_ref)/r]
//   tau_rec = Mhat (K dv + K^2/4 int dv),  dv = v_ref - v   (PI wheel loop, critically
//                                          damped; the integral stops while saturated)
// Every gain comes from the law's own (K, Lambda, C, Mhat, r, b), so the
// supervisor scales with the robot without settings of its own beyond the
// domain's edges. While w < 1 the law is not in charge: the caller freezes
// learning (Fault::Recovering).
#pragma once

#include <cmath>
#include <limits>

#include "wmr/config_error.hpp"
#include "wmr/status.hpp"
#include "wmr/tracking.hpp"
#include "wmr/types.hpp"

namespace wmr {

/// The edges of the law's domain and the hand-over. The defaults contain the
/// paper's Examples with margin (their bearing reaches 45 deg, zeta1 falls to
/// 0.95 C): there the supervisor never acts.
template <class Scalar>
struct RecoveryConfig {
  bool enabled{true};                         ///< false: the paper's law everywhere (--controller asmc-paper)
  Scalar cos_bearing_in{Scalar(0.69465837)};  ///< cos 46 deg: the law's domain is the cone |alpha| <= 46 deg ...
  Scalar zeta1_in{Scalar(0.6)};               ///< ... with zeta1 >= 0.6 C
  Scalar handover_radius{Scalar(1.0)};        ///< back to the law once inside its domain with |e| <= this times C
  Scalar ramp_time{Scalar(0.5)};              ///< s: w rises 0 -> 1 over this at the hand-over
  Scalar release_time{Scalar(0.05)};          ///< s: w falls 1 -> 0 over this on leaving the domain

  /// The first problem, or ConfigError::None: finite, 0 < cos_bearing_in <= 1,
  /// 0 < zeta1_in <= 1 (a fraction of C), handover radius > 0, times >= 0.
  ConfigError check() const noexcept {
    const Scalar all[] = {cos_bearing_in, zeta1_in, handover_radius, ramp_time, release_time};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    if (!(cos_bearing_in > Scalar(0) && cos_bearing_in <= Scalar(1) && zeta1_in > Scalar(0) && zeta1_in <= Scalar(1) &&
          handover_radius > Scalar(0) && ramp_time >= Scalar(0) && release_time >= Scalar(0)))
      return ConfigError::BadRecoveryDomain;
    return ConfigError::None;
  }

  /// True when D lies in the law's domain (the cone and zeta1 >= zeta1_in C).
  bool in_domain(const TrackingConfig<Scalar>& tc, const Vector2<Scalar>& zeta) const noexcept {
    const Scalar z1 = zeta[0], z2 = zeta[1];
    return z1 >= zeta1_in * tc.C && z1 * z1 >= cos_bearing_in * cos_bearing_in * (z1 * z1 + z2 * z2);
  }
};

namespace recovery_detail {
template <class Scalar>
inline Scalar clamp_abs(Scalar x, Scalar lim) noexcept {
  return x > lim ? lim : (x < -lim ? -lim : x);
}
}  // namespace recovery_detail

/// The recovery law's wheel-speed reference (header comment) from the
/// tracking state of this step.
template <class Scalar>
inline Vector2<Scalar> recovery_wheel_reference(
    const TrackingConfig<Scalar>& tc, const TrackingState<Scalar>& ts, const TrajectoryPoint<Scalar>& ref,
    Scalar yaw_accel = std::numeric_limits<Scalar>::infinity(),
    Scalar forward_accel = std::numeric_limits<Scalar>::infinity()) noexcept {
  using recovery_detail::clamp_abs;
  const Scalar z1 = ts.zeta[0], z2 = ts.zeta[1];
  const Scalar rho2 = z1 * z1 + z2 * z2;
  const Scalar rho = std::sqrt(rho2);
  const Scalar alpha = rho > Scalar(0) ? Scalar(std::atan2(z2, z1)) : Scalar(0);
  const Scalar cos_a = rho > Scalar(0) ? z1 / rho : Scalar(1);
  const Scalar speed_D = std::sqrt(ref.pd[0] * ref.pd[0] + ref.pd[1] * ref.pd[1]);
  const Scalar u_cap = Scalar(2) * speed_D + tc.Lambda[0] * tc.C;
  const Scalar w_cap = u_cap / tc.C;
  const Scalar k_alpha = w_cap * Scalar(0.63661977236758134);  // 2/pi: the full turn rate at 90 deg
  // Bearing rate of D seen from a robot at rest: (zeta x RT_pD_dot) / rho^2, for rho >= C.
  const Scalar w_D = rho > tc.C ? (z1 * ts.RT_pD_dot[1] - z2 * ts.RT_pD_dot[0]) / rho2 : Scalar(0);
  const Scalar k_rho = k_alpha > tc.Lambda[0] ? k_alpha : tc.Lambda[0];
  // With a torque limit, no faster than the robot can stop in what is left (issue 22): the
  // braking curves sqrt(2 a |alpha|) and sqrt(2 a |zeta1 - C|), a the yaw and forward
  // accelerations half the limit gives (+inf without a limit: the caps as they were).
  const Scalar w_brake = std::sqrt(Scalar(2) * yaw_accel * std::fabs(alpha));
  const Scalar u_brake = std::sqrt(Scalar(2) * forward_accel * std::fabs(z1 - tc.C)) + speed_D;
  const Scalar u_lim = u_brake < u_cap ? u_brake : u_cap, w_lim = w_brake < w_cap ? w_brake : w_cap;
  const Scalar u_ref =
      (cos_a > Scalar(0) ? cos_a : Scalar(0)) * clamp_abs(ts.RT_pD_dot[0] + k_rho * (z1 - tc.C), u_lim);
  const Scalar w_ref = clamp_abs(k_alpha * alpha + w_D, w_lim);
  return Vector2<Scalar>((u_ref + tc.b * w_ref) / tc.r, (u_ref - tc.b * w_ref) / tc.r);
}

/// The supervisor's state (caller-owned, inside the controller): the weight w
/// of the law and whether the robot has left the law's domain.
template <class Scalar>
class RecoverySupervisor {
 public:
  void reset() noexcept {
    w_ = Scalar(1);
    recovering_ = false;
    started_ = false;
    integral_.setZero();
  }

  /// Apply the supervisor to the law's torque `tau` (in place) for the
  /// tracking state `ts` of this step: unchanged while the robot stays in the
  /// law's domain (w = 1), else blended with the recovery law and
  /// Fault::Recovering set. Returns w.
  Scalar apply(const RecoveryConfig<Scalar>& rc, const TrackingConfig<Scalar>& tc, const TrackingState<Scalar>& ts,
               const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref, const Vector2<Scalar>& K,
               const Matrix2<Scalar>& M_hat, Scalar dt, Scalar tau_max, ControlVector<Scalar>& tau,
               StepStatus& st) noexcept {
    if (!rc.enabled) return Scalar(1);
    const bool inside = rc.in_domain(tc, ts.zeta);
    if (!inside) {
      if (!recovering_) integral_.setZero();  // a fresh wheel loop for each recovery
      recovering_ = true;
    } else if (recovering_ && ts.e.squaredNorm() <= (rc.handover_radius * tc.C) * (rc.handover_radius * tc.C)) {
      recovering_ = false;  // back in the domain and near the path: hand over
    }
    const Scalar target = recovering_ ? Scalar(0) : Scalar(1);
    if (!started_) {
      w_ = target;  // the first step starts in the right mode (no ramp out of a wild law)
      started_ = true;
    } else if (w_ < target) {
      w_ = rc.ramp_time > Scalar(0) ? w_ + dt / rc.ramp_time : Scalar(1);
      if (w_ > Scalar(1)) w_ = Scalar(1);
    } else if (w_ > target) {
      w_ = rc.release_time > Scalar(0) ? w_ - dt / rc.release_time : Scalar(0);
      if (w_ < Scalar(0)) w_ = Scalar(0);
    }
    if (w_ == Scalar(1)) return w_;
    // The wheel-speed PI loop: tau_rec = Mhat (K dv + K^2/4 int dv), critically damped
    // on the wheels' inertia; the integral rejects tau_d, and stops while saturated.
    // The accelerations half the torque limit gives the wheels' common and differential modes
    // (eigenvalues m11 + m12 and m11 - m12 of Mhat): forward r a, yaw r a / b.
    Scalar yaw_accel = std::numeric_limits<Scalar>::infinity(), fwd_accel = yaw_accel;
    if (tau_max < std::numeric_limits<Scalar>::infinity()) {
      const Scalar half = Scalar(0.5) * tau_max * tc.r;
      const Scalar diff = M_hat(0, 0) - M_hat(0, 1), common = M_hat(0, 0) + M_hat(0, 1);
      if (diff > Scalar(0)) yaw_accel = half / (diff * tc.b);
      if (common > Scalar(0)) fwd_accel = half / common;
    }
    const Vector2<Scalar> dv = recovery_wheel_reference(tc, ts, ref, yaw_accel, fwd_accel) - m.wheel_rates;
    const Vector2<Scalar> KI = K.cwiseProduct(K) / Scalar(4);
    const ControlVector<Scalar> rec = M_hat * (K.cwiseProduct(dv) + KI.cwiseProduct(integral_));
    if (rec.cwiseAbs().maxCoeff() <= tau_max) integral_ += dt * dv;
    tau = (w_ == Scalar(0)) ? rec : ControlVector<Scalar>(w_ * tau + (Scalar(1) - w_) * rec);
    st.set(Fault::Recovering);
    return w_;
  }

  Scalar weight() const noexcept { return w_; }
  bool recovering() const noexcept { return recovering_; }

 private:
  Scalar w_{1};
  Vector2<Scalar> integral_ = Vector2<Scalar>::Zero();  ///< int (v_ref - v) dt of the recovery's wheel loop
  bool recovering_{false};
  bool started_{false};
};

}  // namespace wmr
