// The firmware application's pieces, each in its own translation unit so the
// footprint splits by object file (scripts/embedded-report.sh reads the map):
//   controller.cpp  the float SRWNN-ASMC controller and its reference: the firmware's own code
//   baseline.cpp    the feedback-linearisation baseline (run in the shadow of the ASMC, to measure it)
//   plant.cpp       the simulated robot: slipping plant + RK4 (a stand-in for the real robot)
//   main.cpp        the 1 kHz loop, statistics and output
// Each object lives in the file of its code (so its RAM counts there too).
// Calls across these files are never inlined: one call is one measured step.
#pragma once

#include "wmr/asmc.hpp"
#include "wmr/feedback_linearization.hpp"
#include "wmr/plant.hpp"
#include "wmr/rk4.hpp"
#include "wmr/trajectory.hpp"

namespace fw {

using Scalar = float;
using Controller = wmr::Asmc<Scalar, 1>;
using Baseline = wmr::FeedbackLinearization<Scalar>;
using Plant = wmr::SlippingWmr<Scalar>;
using State = wmr::StateVector<Scalar>;
using Stepper = wmr::Rk4<State>;
using Measurement = wmr::Measurement<Scalar>;
using Reference = wmr::TrajectoryPoint<Scalar>;
using Output = wmr::ControlOutput<Scalar>;
using Vec2 = wmr::Vector2<Scalar>;

/// The heading sensor model: a localisation or IMU reports the heading wrapped
/// into [-pi, pi] (unchanged, bit for bit, inside the range). Not the core's
/// wmr::wrap_heading, which only folds headings beyond 16 turns (a caller that
/// reports them unwrapped) so that newlib's sinf/cosf stay short.
inline Scalar wrap_heading(Scalar th) noexcept {
  const Scalar pi = Scalar(3.14159265358979323846);
  if (th >= -pi && th <= pi) return th;
  const Scalar two_pi = Scalar(6.28318530717958647692);
  return th - two_pi * std::round(th / two_pi);
}

// controller.cpp: the ASMC with the paper's settings (Mhat = 0.8 M) and the circle.
extern Controller controller;
void controller_init() noexcept;
wmr::StepStatus controller_step(const Measurement& m, const Reference& ref, Output& out) noexcept;
void reference(Scalar t, Reference& ref) noexcept;
Vec2 controller_error() noexcept;  ///< e of eq. (18) at the last step
Scalar controller_weight_norm() noexcept;

// baseline.cpp
extern Baseline baseline;
void baseline_init() noexcept;
wmr::StepStatus baseline_step(const Measurement& m, const Reference& ref, Output& out) noexcept;

// plant.cpp: Table 1 robot, the paper's slip profile and tau_d, RK4.
extern Plant plant;
extern State state;
/// Build the plant; RK4 steps will be of dt.
void plant_init(Scalar dt) noexcept;
/// What the robot's sensors give at t: pose, pose rate, wheel rates.
void plant_measure(Scalar t, Measurement& m) noexcept;
/// Hold tau over one RK4 step of dt from t = k dt to t_next = (k+1) dt.
void plant_step(Scalar t, Scalar dt, Scalar t_next, const wmr::ControlVector<Scalar>& tau) noexcept;
/// The tracked point P = p_M + C [cos th, sin th] of the current state.
Vec2 plant_tracked_point(Scalar C) noexcept;
bool plant_state_finite() noexcept;

}  // namespace fw
