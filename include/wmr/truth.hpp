// The truth beside the plant: the tracking output of eq. (16)-(18) and the
// f(x) of eq. (23) computed from the plant's TRUE state with the PLANT's
// geometry (b, r), for logging and metrics; never shown to the controller.
// The tracked point's look-ahead C and Lambda are the controller's design
// choices (taken from its TrackingConfig), as is Mhat in eq. (23):
//   p_P = p_M + C [cos th, sin th],  e = R^T (p_D - p_M) - [C; 0]  (|e| = |p_D - p_P|)
//   s = edot + Lambda e,  edot = zeta_dot from the true pose rate             eq. (18)
//   s' = h (v' + kappa) + Psi2,  f = s' - h Mhat^-1 tau                       eq. (22)-(23)
//   Psi2 = vt J (zeta_dot + R^T pD_dot) + vt_dot J zeta - [chi_dd; eta_dd]
// The formulas are the controller's own (compute_tracking, with the heading
// wrapped as the controller wraps it), so with an exact measurement and the
// same geometry e and s equal the controller's bit for bit.
#pragma once

#include <cmath>
#include <cstring>

#include "wmr/plant_concept.hpp"
#include "wmr/tracking.hpp"
#include "wmr/trajectory.hpp"

namespace wmr {

template <class Scalar>
class Truth {
 public:
  Truth() noexcept { cfg_.zeta_dot_source = ZetaDotSource::PoseRate; }

  /// `plant`: the plant's robot (b, r); `design`: the controller's tracking
  /// output (C, Lambda, zeta1 floor). zeta_dot is always the true one.
  Truth(const RobotParameters<Scalar>& plant, const TrackingConfig<Scalar>& design) noexcept : cfg_(design) {
    cfg_.r = plant.r;
    cfg_.b = plant.b;
    cfg_.zeta_dot_source = ZetaDotSource::PoseRate;
  }

  /// The tracking output at the plant's current time t_k for the target ref(t_k).
  template <class Plant>
  void track(Plant& plant, const TrajectoryPoint<Scalar>& ref) noexcept {
    locate(plant, true_measurement_of(plant));
    StepStatus ignored;
    compute_tracking(cfg_, m_, ref, ts_, ignored, cs_[0], cs_[1]);
  }

  /// The same as track() from what a controller computed at this step: `m`,
  /// the plant's measure() at t_k (a plant whose measure() is the truth,
  /// measure_is_truth_v), and `ts`, compute_tracking's state from m and the same
  /// target with this truth's config (same_geometry()). The same function of
  /// the same values: e, s and f equal track()'s bit for bit, with the
  /// measurement and the tracking output computed once a step (issue 27).
  template <class Plant>
  void adopt(Plant& plant, const Measurement<Scalar>& m, const TrackingState<Scalar>& ts) noexcept {
    locate(plant, m);
    ts_ = ts;
  }

  /// True when a controller's tracking config `c` is this truth's bit for bit
  /// (r, b of the plant, C, Lambda, the zeta1 floor, the true pose rate as
  /// zeta_dot): then its tracking state from the true measurement is the truth's.
  bool same_geometry(const TrackingConfig<Scalar>& c) const noexcept {
    const auto same = [](Scalar a, Scalar b) { return std::memcmp(&a, &b, sizeof(Scalar)) == 0; };
    return same(c.r, cfg_.r) && same(c.b, cfg_.b) && same(c.C, cfg_.C) && same(c.Lambda[0], cfg_.Lambda[0]) &&
           same(c.Lambda[1], cfg_.Lambda[1]) && same(c.zeta1_floor, cfg_.zeta1_floor) &&
           c.zeta_dot_source == cfg_.zeta_dot_source;
  }

  /// The true f(x) of eq. (23) with tau held and the controller's Mhat^-1, at
  /// the state of the last track() (call it first, at the same step).
  template <class Plant>
  Vector2<Scalar> f(Plant& plant, const ControlVector<Scalar>& tau, const Matrix2<Scalar>& M_hat_inv) noexcept {
    return f(true_exogenous_of(plant), true_wheel_acceleration_of(plant, tau), tau, M_hat_inv);
  }

  /// The same from the exogenous signals `ex` and the wheel accelerations
  /// `vdot` at t_k under tau (a plant's first RK4 stage: ClosedLoop).
  Vector2<Scalar> f(const ExogenousSample<Scalar>& ex, const Vector2<Scalar>& vdot, const ControlVector<Scalar>& tau,
                    const Matrix2<Scalar>& M_hat_inv) const noexcept {
    const Scalar inv_2b = Scalar(1) / (Scalar(2) * cfg_.b);
    const Scalar vt = (ex.slip.rate[0] - ex.slip.rate[1]) * inv_2b;
    const Scalar vt_dot = (ex.slip.accel[0] - ex.slip.accel[1]) * inv_2b;
    const Vector2<Scalar> slip_acc(Scalar(0.5) * (ex.slip.accel[0] + ex.slip.accel[1]), ex.slip.accel[2]);
    const Vector2<Scalar> Psi2 =
        vt * apply_J(Vector2<Scalar>(ts_.zeta_dot + ts_.RT_pD_dot)) + vt_dot * apply_J(ts_.zeta) - slip_acc;
    const Vector2<Scalar> s_dot = ts_.h * (vdot + ts_.kappa) + Psi2;
    return s_dot - ts_.h * (M_hat_inv * tau);
  }

  const Vector2<Scalar>& p_P() const noexcept { return p_P_; }  ///< the tracked point P
  const Vector2<Scalar>& e() const noexcept { return ts_.e; }   ///< eq. (18), body frame
  const Vector2<Scalar>& s() const noexcept { return ts_.s; }   ///< eq. (18)
  const TrackingState<Scalar>& tracking() const noexcept { return ts_; }
  const Measurement<Scalar>& measurement() const noexcept { return m_; }  ///< the exact one
  const TrackingConfig<Scalar>& config() const noexcept { return cfg_; }

 private:
  /// The true measurement m, the heading's cos/sin and the tracked point P.
  template <class Plant>
  void locate(Plant& plant, const Measurement<Scalar>& m) noexcept {
    m_ = m;
    const Scalar th = m_.pose[2];
    const Scalar th_w = wrap_heading(th);
    // The plant's cached heading, unless the controller would wrap it (beyond 16 turns).
    cs_ = (th_w == th) ? true_heading_of(plant, m_) : Vector2<Scalar>(std::cos(th_w), std::sin(th_w));
    p_P_ << m_.pose[0] + cfg_.C * cs_[0], m_.pose[1] + cfg_.C * cs_[1];
  }

  TrackingConfig<Scalar> cfg_{};
  Measurement<Scalar> m_{};
  TrackingState<Scalar> ts_{};
  Vector2<Scalar> cs_ = Vector2<Scalar>(Scalar(1), Scalar(0));
  Vector2<Scalar> p_P_ = Vector2<Scalar>::Zero();
};

}  // namespace wmr
