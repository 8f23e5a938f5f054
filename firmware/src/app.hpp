// The firmware application's pieces, each in its own translation unit so the
// footprint splits by object file (scripts/embedded-report.sh reads the map):
//   controller.cpp  the float SRWNN-ASMC controller and its reference: the firmware's own code
//   baseline.cpp    the feedback-linearisation baseline (run in the shadow of the ASMC, to measure it)
//   plant.cpp       the simulated robot: the core's plant (wmr::SlippingSimulator:
//                   slipping robot + RK4 + step count; a stand-in for the real robot)
//   main.cpp        the 1 kHz loop, the truth it logs (wmr::Truth), statistics and output
// Each object lives in the file of its code (so its RAM counts there too).
// Calls across these files are never inlined: one call is one measured step.
#pragma once

#include "wmr/asmc.hpp"
#include "wmr/feedback_linearization.hpp"
#include "wmr/paper.hpp"
#include "wmr/simulator.hpp"
#include "wmr/trajectory.hpp"

namespace fw {

using Scalar = float;
#if defined(FW_SETUP_USER)
// A user's set-up (WMR_FW_SETUP=user; docs/EMBEDDED.md, "As a user builds it"): the
// types the README and the examples name, traction control compiled in (off in
// the paper's configuration), and a heading sensor that reports the angle alone.
using Controller = wmr::Asmc<Scalar>;
using Baseline = wmr::FeedbackLinearization<Scalar>;
inline constexpr bool kSensorGivesCosSin = false;
inline constexpr const char* kSetupName = "user set-up: wmr::Asmc<float>, the heading as an angle (no cos/sin)";
#else
// The paper's robot on the paper's plant: no friction-limited floor, so traction
// control (traction.hpp) is compiled out (NoTractionControl: 3.4 KB less flash);
// the simulator hands the controller its heading's cos/sin (Measurement::heading_cs).
using Controller = wmr::Asmc<Scalar, 1, wmr::NoTractionControl<Scalar>>;
using Baseline = wmr::FeedbackLinearization<Scalar, wmr::NoTractionControl<Scalar>>;
inline constexpr bool kSensorGivesCosSin = true;
inline constexpr const char* kSetupName =
    "paper set-up: Asmc<float, 1, NoTractionControl<float>>, the plant's cos/sin of the heading";
#endif
using Plant = wmr::SlippingSimulator<Scalar>;
using State = wmr::StateVector<Scalar>;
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

/// The sensors as the set-up has them: the heading wrapped into [-pi, pi], and
/// in the user's set-up without the simulator's cos/sin (a real heading sensor
/// gives an angle; the controller then computes cos and sin itself).
inline void sensor(Measurement& m) noexcept {
  m.pose[2] = wrap_heading(m.pose[2]);
  if (!kSensorGivesCosSin) m.has_heading = false;
}

// controller.cpp: the ASMC with the paper's settings (wmr::paper: Mhat = 0.8 M) and the circle.
extern Controller controller;
/// Initialise the controller; false when its configuration is refused (wmr::ConfigError).
bool controller_init() noexcept;
wmr::StepStatus controller_step(const Measurement& m, const Reference& ref, Output& out) noexcept;
void reference(Scalar t, Reference& ref) noexcept;
Scalar controller_weight_norm() noexcept;

// baseline.cpp
extern Baseline baseline;
bool baseline_init() noexcept;
wmr::StepStatus baseline_step(const Measurement& m, const Reference& ref, Output& out) noexcept;

// plant.cpp: the paper's simulated robot (Table 1, its slip profile and tau_d,
// RK4 at the control period: wmr::paper::plant), the core's plant interface.
extern Plant plant;
void plant_init() noexcept;
/// What the robot's sensors give at t_k: pose (heading wrapped, as a heading
/// sensor reports it), pose rate, wheel rates.
void plant_measure(Measurement& m) noexcept;
/// Hold tau over one control period (one RK4 step from t_k to t_{k+1}).
void plant_step(const wmr::ControlVector<Scalar>& tau) noexcept;

}  // namespace fw
