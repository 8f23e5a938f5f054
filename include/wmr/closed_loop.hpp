// The sampled-data closed loop (Section 4, MODEL-NOTES "Loop"): at
// t_k = k dt (k an integer step count, so t never drifts) the controller reads
// the measurement and returns tau_k, which is held over exactly one classic
// RK4 step of dt; slips and tau_d are evaluated at the stage times.
// The simulation also knows the true f(x) of eq. (23), logged beside fhat:
//   s' = h (v' + kappa) + Psi2,   f = s' - h Mhat^-1 tau
//   Psi2 = vt J (zeta_dot + R^T pD_dot) + vt_dot J zeta - [chi_dd; eta_dd]
#pragma once

#include <cmath>
#include <cstdint>

#include "wmr/control_output.hpp"
#include "wmr/plant.hpp"
#include "wmr/rk4.hpp"
#include "wmr/tracking.hpp"
#include "wmr/trajectory.hpp"

namespace wmr {

/// Everything one control period produced, at t_k (state before the step).
template <class Scalar>
struct StepRecord {
  std::int64_t k{0};
  Scalar t{0};
  TrajectoryPoint<Scalar> ref{};
  StateVector<Scalar> x = StateVector<Scalar>::Zero();
  Vector2<Scalar> p_P = Vector2<Scalar>::Zero();  ///< the tracked point P = p_M + C [cos th, sin th]
  Vector2<Scalar> e = Vector2<Scalar>::Zero();    ///< eq. (18), body frame; |e| = |p_D - p_P|
  Vector2<Scalar> s = Vector2<Scalar>::Zero();    ///< sliding vector, eq. (18)
  ControlOutput<Scalar> control{};                ///< tau_k, fhat, status
  Vector2<Scalar> f = Vector2<Scalar>::Zero();    ///< true f(x) (0 unless the controller estimates it)
  Scalar weight_norm{0};
};

/// Identity measurement filter (the default of ClosedLoop::step).
struct ExactMeasurement {
  template <class Scalar>
  void operator()(std::int64_t, Measurement<Scalar>&) const noexcept {}
};

template <class Scalar, class Controller>
class ClosedLoop {
 public:
  ClosedLoop(const SlippingWmr<Scalar>& plant, const Controller& controller, const Trajectory<Scalar>& trajectory,
             Scalar dt = Scalar(0.001)) noexcept
      : plant_(plant), controller_(controller), trajectory_(trajectory), dt_(dt) {
    const TrackingConfig<Scalar>& tc = controller_.config().tracking;
    truth_cfg_ = tc;
    truth_cfg_.zeta_dot_source = ZetaDotSource::PoseRate;
    C_ = tc.C;
    plant_.set_stage_shift(dt / Scalar(2));  // RK4's mid-point stages need no sin/cos/tanh
    reset();
  }

  /// M at the origin, theta = 0, wheels at rest, slips at 0 (MODEL-NOTES).
  void reset(const StateVector<Scalar>& x0 = StateVector<Scalar>::Zero()) noexcept {
    x_ = x0;
    k_ = 0;
    controller_.reset();
  }

  /// Compute the true f(x) of eq. (23) at every step (costs one extra tracking
  /// evaluation); only meaningful for controllers that estimate f.
  void set_log_true_f(bool on) noexcept { log_true_f_ = on; }

  /// One control period. `filter(k, measurement)` may corrupt the measurement
  /// before the controller sees it (fault injection); the plant is untouched.
  template <class Filter = ExactMeasurement>
  const StepRecord<Scalar>& step(Filter&& filter = Filter{}) noexcept {
    const Scalar t = Scalar(k_) * dt_;
    rec_.k = k_;
    rec_.t = t;
    rec_.ref = trajectory_(t);
    rec_.x = x_;

    Measurement<Scalar> m;
    m.pose = x_.template head<3>();
    m.pose_rate = plant_.pose_rate(x_, t);
    m.wheel_rates = x_.template segment<2>(state::kPhidotR);
    const Measurement<Scalar> exact = m;
    filter(k_, m);
    controller_.step(m, rec_.ref, rec_.control);

    const Vector2<Scalar> cs = plant_.heading(x_[state::kTheta]);  // cached by pose_rate above
    rec_.p_P << x_[state::kX] + C_ * cs[0], x_[state::kY] + C_ * cs[1];
    rec_.e = controller_.tracking().e;
    rec_.s = controller_.tracking().s;
    rec_.weight_norm = controller_.weight_norm();
    if constexpr (Controller::kEstimatesF) {
      if (log_true_f_) rec_.f = true_f(exact, rec_.ref, t, rec_.control.tau);
    }

    plant_.set_torque(rec_.control.tau);
    stepper_.do_step(plant_, x_, t, dt_, Scalar(k_ + 1) * dt_);  // last stage at t_{k+1}: cached for the next step
    ++k_;
    return rec_;
  }

  /// The true f(x) at the exact measurement, with tau held (eq. 23).
  Vector2<Scalar> true_f(const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref, Scalar t,
                         const ControlVector<Scalar>& tau) noexcept {
    if constexpr (!Controller::kEstimatesF) {
      return Vector2<Scalar>::Zero();  // f is the ASMC's; the baseline has no estimate to compare
    } else {
      StepStatus ignored;
      const Vector2<Scalar> cs = plant_.heading(m.pose[2]);  // cached when m.pose[2] is the state's
      compute_tracking(truth_cfg_, m, ref, truth_, ignored, cs[0], cs[1]);
      const ExogenousSample<Scalar>& ex = plant_.exogenous(t);
      const Vector2<Scalar> vdot = plant_.wheel_acceleration(x_, ex, tau);
      const Scalar inv_2b = Scalar(1) / (Scalar(2) * truth_cfg_.b);
      const Scalar vt = (ex.slip.rate[0] - ex.slip.rate[1]) * inv_2b;
      const Scalar vt_dot = (ex.slip.accel[0] - ex.slip.accel[1]) * inv_2b;
      const Vector2<Scalar> slip_acc(Scalar(0.5) * (ex.slip.accel[0] + ex.slip.accel[1]), ex.slip.accel[2]);
      const Vector2<Scalar> Psi2 = vt * apply_J(Vector2<Scalar>(truth_.zeta_dot + truth_.RT_pD_dot)) +
                                   vt_dot * apply_J(truth_.zeta) - slip_acc;
      const Vector2<Scalar> s_dot = truth_.h * (vdot + truth_.kappa) + Psi2;
      return s_dot - truth_.h * (controller_.M_hat_inverse() * tau);
    }
  }

  /// True once the state is no longer finite.
  bool state_finite() const noexcept { return x_.allFinite(); }

  std::int64_t steps() const noexcept { return k_; }
  Scalar time() const noexcept { return Scalar(k_) * dt_; }
  Scalar dt() const noexcept { return dt_; }
  const StateVector<Scalar>& state() const noexcept { return x_; }
  const StepRecord<Scalar>& last() const noexcept { return rec_; }
  SlippingWmr<Scalar>& plant() noexcept { return plant_; }
  Controller& controller() noexcept { return controller_; }
  const Controller& controller() const noexcept { return controller_; }
  const Trajectory<Scalar>& trajectory() const noexcept { return trajectory_; }

 private:
  SlippingWmr<Scalar> plant_;
  Controller controller_;
  Trajectory<Scalar> trajectory_;
  Rk4<StateVector<Scalar>> stepper_;
  StateVector<Scalar> x_ = StateVector<Scalar>::Zero();
  StepRecord<Scalar> rec_{};
  TrackingConfig<Scalar> truth_cfg_{};
  TrackingState<Scalar> truth_{};
  Scalar dt_;
  Scalar C_{0.5};
  std::int64_t k_{0};
  bool log_true_f_{true};
};

}  // namespace wmr
