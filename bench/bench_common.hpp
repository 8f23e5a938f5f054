// Shared set-up of the benchmarks and the callgrind probe: the paper's
// Section 4 scenario of wmr/paper.hpp (Table 1 robot, "paper" slips and tau_d,
// Mhat = 0.8 M, K = 6, Lambda = 2, 1 ms; what src/wmr/tools/scenario.cpp builds by default), plus
// the Boost.Odeint peer of our RK4 stepper on the same plant.
#pragma once

#include <cstdint>
#include <type_traits>
#include <utility>

#include <boost/numeric/odeint/external/eigen/eigen_algebra.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "wmr/wmr.hpp"

namespace wmr_bench {

using namespace wmr;

// scripts/perf-report.sh builds these sources against an older tree too (the
// baseline): without wmr/paper.hpp there, the set-up is spelled out as it was.
#if __has_include("wmr/paper.hpp")
template <class Scalar>
SlippingWmr<Scalar> paper_plant(bool slip = true, bool dist = true) {
  return paper::model<Scalar>(slip, dist);
}

template <class Scalar>
AsmcConfig<Scalar> paper_asmc() {
  return paper::asmc_config<Scalar>();
}

template <class Scalar>
FeedbackLinearizationConfig<Scalar> paper_fl() {
  return paper::feedback_linearization_config<Scalar>();
}

template <class Scalar, int PN = 1>
ClosedLoop<Scalar, Asmc<Scalar, PN>> asmc_loop(const Trajectory<Scalar>& traj = paper::example2<Scalar>()) {
  return ClosedLoop<Scalar, Asmc<Scalar, PN>>(paper::plant<Scalar>(), Asmc<Scalar, PN>(paper_asmc<Scalar>()), traj);
}

// The paper's law alone: no any-start supervisor, traction control compiled out
// (issue 14's goals are stated with the later issues' additions off and on).
#if __has_include("wmr/traction.hpp")
template <class Scalar>
using PaperLawAsmc = Asmc<Scalar, 1, NoTractionControl<Scalar>>;
#else
template <class Scalar>
using PaperLawAsmc = Asmc<Scalar, 1>;
#endif
template <class Scalar>
ClosedLoop<Scalar, PaperLawAsmc<Scalar>> asmc_paper_law_loop() {
  AsmcConfig<Scalar> c = paper_asmc<Scalar>();
  c.recovery.enabled = false;
  return ClosedLoop<Scalar, PaperLawAsmc<Scalar>>(paper::plant<Scalar>(), PaperLawAsmc<Scalar>(c),
                                                  paper::example2<Scalar>());
}

template <class Scalar>
ClosedLoop<Scalar, FeedbackLinearization<Scalar>> fl_loop(const Trajectory<Scalar>& traj = paper::example2<Scalar>()) {
  return ClosedLoop<Scalar, FeedbackLinearization<Scalar>>(paper::plant<Scalar>(),
                                                           FeedbackLinearization<Scalar>(paper_fl<Scalar>()), traj);
}
#else  // the baseline tree
template <class Scalar>
SlippingWmr<Scalar> paper_plant(bool slip = true, bool dist = true) {
  return SlippingWmr<Scalar>(RobotParameters<Scalar>::table1(),
                             slip ? SlipProfile<Scalar>::paper() : SlipProfile<Scalar>::none(),
                             dist ? Disturbance<Scalar>::paper() : Disturbance<Scalar>::none());
}

template <class Scalar>
AsmcConfig<Scalar> paper_asmc() {
  return AsmcConfig<Scalar>::from_robot(RobotParameters<Scalar>::table1(), Scalar(0.5), Scalar(0.8));
}

template <class Scalar>
FeedbackLinearizationConfig<Scalar> paper_fl() {
  return FeedbackLinearizationConfig<Scalar>::from_robot(RobotParameters<Scalar>::table1(), Scalar(0.5), Scalar(0.8));
}

template <class Scalar, int PN = 1>
ClosedLoop<Scalar, Asmc<Scalar, PN>> asmc_loop(const Trajectory<Scalar>& traj = Trajectory<Scalar>::circle()) {
  return ClosedLoop<Scalar, Asmc<Scalar, PN>>(paper_plant<Scalar>(), Asmc<Scalar, PN>(paper_asmc<Scalar>()), traj,
                                              Scalar(0.001));
}

template <class Scalar>
ClosedLoop<Scalar, Asmc<Scalar, 1>> asmc_paper_law_loop() {
  AsmcConfig<Scalar> c = paper_asmc<Scalar>();
#if __has_include("wmr/recovery.hpp")
  c.recovery.enabled = false;
#endif
  return ClosedLoop<Scalar, Asmc<Scalar, 1>>(paper_plant<Scalar>(), Asmc<Scalar, 1>(c), Trajectory<Scalar>::circle(),
                                             Scalar(0.001));
}

template <class Scalar>
ClosedLoop<Scalar, FeedbackLinearization<Scalar>> fl_loop(
    const Trajectory<Scalar>& traj = Trajectory<Scalar>::circle()) {
  return ClosedLoop<Scalar, FeedbackLinearization<Scalar>>(
      paper_plant<Scalar>(), FeedbackLinearization<Scalar>(paper_fl<Scalar>()), traj, Scalar(0.001));
}
#endif

template <class P, class = void>
struct HasMeasure : std::false_type {};
template <class P>
struct HasMeasure<P, std::void_t<decltype(std::declval<P&>().measure())>> : std::true_type {};

/// What the loop's controller sees at the loop's current step (exact sensors):
/// the plant's measure() (plant_concept.hpp), or on the baseline tree the
/// measurement assembled from the state as its ClosedLoop did.
template <class Loop>
auto loop_measurement(Loop& loop) {
  auto& plant = loop.plant();
  if constexpr (HasMeasure<std::decay_t<decltype(plant)>>::value) {
    return plant.measure();
  } else {
    using Scalar = std::decay_t<decltype(loop.time())>;
    Measurement<Scalar> m;
    const StateVector<Scalar> x = loop.state();
    m.pose = x.template head<3>();
    m.pose_rate = plant.pose_rate(x, loop.time());
    m.wheel_rates = x.template segment<2>(state::kPhidotR);
    return m;
  }
}

// ---- the integrator peer ----------------------------------------------------

using State = StateVector<double>;
using OdeintRk4 =
    boost::numeric::odeint::runge_kutta4<State, double, State, double, boost::numeric::odeint::vector_space_algebra>;

/// A torque that is not constant over the run (so the wheel rates move), held
/// over each step like the controller's: tau_k = [4 + 2 sin(k/500), 3.5 + cos(k/700)].
inline ControlVector<double> open_loop_torque(std::int64_t k) {
  const double u = static_cast<double>(k);
  return ControlVector<double>(4.0 + 2.0 * std::sin(u / 500.0), 3.5 + std::cos(u / 700.0));
}

/// The plant as both steppers see it: one out-of-line call per RHS
/// evaluation, so the compiler treats the two alike (handed the plant itself,
/// GCC inlines all four evaluations into our do_step and spills; through
/// odeint's layers it does not: that measures inlining luck, not the stepper).
struct PlantSystem {
  SlippingWmr<double>* plant;
  __attribute__((noinline)) void operator()(const State& x, State& dxdt, double t) const noexcept {
    (*plant)(x, dxdt, t);
  }
};

// scripts/perf-report.sh builds these sources against an older tree too (the
// baseline): what it lacks is detected, and the call is the old one there.
template <class P, class = void>
struct HasStageShift : std::false_type {};
template <class P>
struct HasStageShift<P, std::void_t<decltype(std::declval<P&>().set_stage_shift(0.0))>> : std::true_type {};
template <class R, class Sys, class = void>
struct HasTNext : std::false_type {};
template <class R, class Sys>
struct HasTNext<
    R, Sys,
    std::void_t<decltype(std::declval<R&>().do_step(std::declval<Sys&>(), std::declval<State&>(), 0.0, 0.0, 0.0))>>
    : std::true_type {};

template <class P>
void enable_stage_shift(P& plant, double h) {
  if constexpr (HasStageShift<P>::value) plant.set_stage_shift(h);
}
/// rk.do_step(sys, x, t, dt, t_next) where the stepper has it, else (t, dt).
template <class R, class Sys>
void step_to(R& rk, Sys& sys, State& x, double t, double dt, double t_next) {
  if constexpr (HasTNext<R, Sys>::value)
    rk.do_step(sys, x, t, dt, t_next);
  else
    rk.do_step(sys, x, t, dt);
}

/// The plant as ClosedLoop configures it: RK4 mid-points by the addition
/// theorems (SlippingWmr::set_stage_shift). Both steppers get this plant.
inline SlippingWmr<double> stepped_plant(bool slip, bool dist, double dt) {
  SlippingWmr<double> plant = paper_plant<double>(slip, dist);
  enable_stage_shift(plant, dt / 2);
  return plant;
}

/// n open-loop steps of our Rk4 on `plant` from x over t_k = k dt, as
/// ClosedLoop drives it: the last stage at t_{k+1} = (k+1) dt from the step
/// count (with_t_next), or with Odeint's call do_step(sys, x, t, dt).
inline void run_ours(SlippingWmr<double>& plant, Rk4<State>& rk, State& x, std::int64_t k0, std::int64_t n, double dt,
                     bool with_t_next = true) {
  PlantSystem sys{&plant};
  for (std::int64_t k = k0; k < k0 + n; ++k) {
    plant.set_torque(open_loop_torque(k));
    const double t = static_cast<double>(k) * dt;
    step_to(rk, sys, x, t, dt, with_t_next ? static_cast<double>(k + 1) * dt : t + dt);
  }
}

/// The same with Boost.Odeint's classic runge_kutta4 (its interface has no
/// end time: the last stage is at t + dt).
inline void run_odeint(SlippingWmr<double>& plant, OdeintRk4& rk, State& x, std::int64_t k0, std::int64_t n,
                       double dt) {
  const PlantSystem sys{&plant};
  for (std::int64_t k = k0; k < k0 + n; ++k) {
    plant.set_torque(open_loop_torque(k));
    rk.do_step(sys, x, static_cast<double>(k) * dt, dt);
  }
}

/// A cheap linear system x' = A x (A a fixed 8x8 band) to expose the pure
/// stepper overhead of both integrators.
struct LinearSystem {
  void operator()(const State& x, State& dxdt, double) const noexcept {
    for (int i = 0; i < 8; ++i) dxdt[i] = -0.5 * x[i] + 0.25 * x[(i + 1) % 8] - 0.125 * x[(i + 7) % 8];
  }
};

}  // namespace wmr_bench
