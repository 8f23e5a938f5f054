// What the model-based baselines share (feedback_linearization.hpp and the
// baselines of docs/MODEL.md "Baselines"): the nominal model they cancel, and
// the torque limit they apply with its status.
//   Mhat = ratio M,  Bc_hat = ratio Bc          (eq. 13, the ASMC's Mhat of Section 4)
//   tau_i <- clamp(tau_i, -tau_max, tau_max)   (a NaN is clipped to +tau_max: finite)
#pragma once

#include "wmr/field.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/status.hpp"
#include "wmr/tracking.hpp"
#include "wmr/types.hpp"

namespace wmr {

/// The wheel-rate loop's gains of backstepping and pure pursuit, each times
/// Mhat: K_p (1/s) and K_i (1/s^2), a 10 rad/s loop (backstepping.hpp).
inline constexpr double kWheelLoopKp = 20;
inline constexpr double kWheelLoopKi = 100;
/// Their declarations (field.hpp), the same in both laws' visit_gains: the tools' --wheel-kp, --wheel-ki.
inline constexpr FieldSpec kWheelLoopKpSpec{
    "wheel-kp", "KP", "k", "1/s", "the wheel-rate loop's proportional gain, times Mhat", 0, 1e6, true, 0.05, 200, true};
inline constexpr FieldSpec kWheelLoopKiSpec{
    "wheel-ki", "KI", "k", "1/s^2", "the wheel-rate loop's integral gain, times Mhat", 0, 1e6, false, 1, 10000, true};

/// Fill a baseline configuration's tracking geometry (r, b of the robot, the
/// look-ahead C) and its nominal model (M_hat, Bc_hat = ratio times the robot's).
template <class Config, class Scalar>
inline void set_nominal_model(Config& c, const RobotParameters<Scalar>& p, Scalar C, Scalar mhat_ratio) noexcept {
  c.tracking.r = p.r;
  c.tracking.b = p.b;
  c.tracking.C = C;
  const ReducedDynamics<Scalar> d = ReducedDynamics<Scalar>::from(p);
  c.M_hat = mhat_ratio * d.M();
  c.Bc_hat = mhat_ratio * d.Bc;
}

/// One forward-Euler step of an integrator, x_{k+1} = x_k + dt e_k, each
/// component clamped to [-bound, bound]; a component that would become
/// non-finite (only with a bad dt) keeps its last finite value. The integral
/// state of fl-i, backstepping's and pure pursuit's wheel loops.
template <class Scalar>
WMR_INLINE void integrate_clamped(Vector2<Scalar>& x, const Vector2<Scalar>& e, Scalar dt, Scalar bound) noexcept {
  for (int i = 0; i < 2; ++i) {
    const Scalar next = x[i] + dt * e[i];
    if (!std::isfinite(next)) continue;
    x[i] = next > bound ? bound : (next < -bound ? -bound : next);
  }
}

/// |tau_i| <= limit, Fault::TorqueLimited when it acted. A NaN component is
/// set to +limit, so the result is finite for any finite limit.
template <class Scalar>
inline void limit_torque(ControlVector<Scalar>& tau, Scalar limit, StepStatus& st) noexcept {
  for (int i = 0; i < 2; ++i) {
    if (!(tau[i] <= limit)) {
      tau[i] = limit;
      st.set(Fault::TorqueLimited);
    }
    if (!(tau[i] >= -limit)) {
      tau[i] = -limit;
      st.set(Fault::TorqueLimited);
    }
  }
}

}  // namespace wmr
