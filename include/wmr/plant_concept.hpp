// The plant interface (Section 4's "robot"): what ClosedLoop, the firmware and
// any other loop need from the thing being controlled, so that the slipping
// RK4 simulation of the paper (wmr::SlippingSimulator, simulator.hpp) and
// later plants (a MuJoCo model, a friction-limited plant, a motor model in
// front of the wheels) plug into the same loop. C++17: checked by a trait and
// static_asserts (wmr::check_plant<P>()), not C++20 concepts.
//
// A plant P provides, with Scalar = typename P::Scalar:
//   sensors, at the current time t_k = k dt:
//     Measurement<Scalar> measure() noexcept      pose, pose rate, wheel rates (tracking.hpp)
//   actuation:
//     void advance(const ControlVector<Scalar>& tau) noexcept
//                                                 hold tau over one control period dt
//                                                 (zero-order hold, the plant's own
//                                                 integration substeps), then k <- k + 1
//   time:
//     Scalar time() const noexcept                t_k = k dt (from the integer step count)
//     std::int64_t steps() const noexcept         k
//     Scalar dt() const noexcept                  the control period
//     void reset(const StateVector<Scalar>& x0) noexcept
//                                                 back to k = 0 at the start state x0
//   state:
//     StateVector<Scalar> state() const           true state at t_k (plant.hpp's layout)
// and, optional: the truth, for logging and metrics, never for the controller (issue 21
// item 5; read only through the *_of() functions at the end of this header, which give
// what a plant without it is taken to have):
//     Measurement<Scalar> true_measurement()      what exact sensors would give at t_k (absent: measure())
//     Vector2<Scalar> true_heading()              (cos theta, sin theta) of the true heading (absent:
//                                                 of true_measurement()'s theta)
//     const ExogenousSample<Scalar>& true_exogenous()
//                                                 true slips (rates, accelerations) and tau_d at t_k
//                                                 (absent: none)
//     Vector2<Scalar> true_wheel_acceleration(tau)
//                                                 true v' at t_k under tau (eq. 13), for f of eq. (23)
//                                                 (absent: NaN, so the logged f is NaN)
//     const RobotParameters<Scalar>& parameters() the plant's own robot (b, r, masses; absent:
//                                                 Table 1's, whose b only f of eq. 23 reads)
//   optional (detected, not required; has_true_wheel_torque_v<P>):
//     ControlVector<Scalar> true_wheel_torque(tau)
//                                                 the torque the wheels get at t_k for the
//                                                 command tau (a motor model's envelope at the
//                                                 state of t_k); a plant without it passes tau
//                                                 unchanged, and ClosedLoop logs tau itself
//     Vector3<Scalar> normal_loads(tau) const     [N_R, N_L, N_caster] at t_k under tau (N), for
//                                                 plants with loads (has_normal_loads_v<P>)
//     SupportFailure failure() const              the first time the robot stopped standing on
//                                                 its wheels and casters (has_support_failure_v<P>):
//                                                 loops end the run as diverged
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "wmr/plant.hpp"
#include "wmr/tracking.hpp"
#include "wmr/types.hpp"

namespace wmr {

/// Why a plant with normal loads stopped carrying the robot.
enum class SupportFailure : std::uint8_t {
  None = 0,
  RearUp,     ///< the platform pitched nose-up with no caster behind (the drive torques' reaction)
  PitchDown,  ///< the platform pitched nose-down with no caster ahead (braking)
  NoseOver,   ///< the casters carry the whole weight: both wheels lift
  WheelLift,  ///< one wheel's load reached zero (cornering)
};

inline constexpr const char* to_string(SupportFailure f) noexcept {
  switch (f) {
    case SupportFailure::None: return "none";
    case SupportFailure::RearUp: return "the robot reared up (the wheel torques' reaction lifted the caster)";
    case SupportFailure::PitchDown: return "the robot pitched forward (no caster ahead to carry the braking)";
    case SupportFailure::NoseOver: return "the robot nosed over onto its caster (both wheel loads reached zero)";
    case SupportFailure::WheelLift: return "a wheel lifted (its normal load reached zero in a turn)";
  }
  return "unknown";
}

namespace plant_detail {

using std::void_t;

#define WMR_PLANT_TRAIT(name, expr, type) \
  template <class P, class = void>        \
  struct name : std::false_type {};       \
  template <class P>                      \
  struct name<P, void_t<decltype(expr)>>  \
      : std::integral_constant<bool, std::is_convertible<decltype(expr), type>::value&& noexcept(expr)> {};

template <class P>
using S = typename P::Scalar;
WMR_PLANT_TRAIT(has_measure, std::declval<P&>().measure(), Measurement<S<P>>)
WMR_PLANT_TRAIT(has_advance, (std::declval<P&>().advance(std::declval<const ControlVector<S<P>>&>()), 0), int)
WMR_PLANT_TRAIT(has_time, std::declval<const P&>().time(), S<P>)
WMR_PLANT_TRAIT(has_steps, std::declval<const P&>().steps(), std::int64_t)
WMR_PLANT_TRAIT(has_dt, std::declval<const P&>().dt(), S<P>)
WMR_PLANT_TRAIT(has_reset, (std::declval<P&>().reset(std::declval<const StateVector<S<P>>&>()), 0), int)
WMR_PLANT_TRAIT(has_state, std::declval<const P&>().state(), StateVector<S<P>>)
WMR_PLANT_TRAIT(has_true_measurement, std::declval<P&>().true_measurement(), Measurement<S<P>>)
WMR_PLANT_TRAIT(has_true_heading, std::declval<P&>().true_heading(), Vector2<S<P>>)
WMR_PLANT_TRAIT(has_true_exogenous, std::declval<P&>().true_exogenous(), const ExogenousSample<S<P>>&)
WMR_PLANT_TRAIT(has_true_wheel_acceleration,
                std::declval<P&>().true_wheel_acceleration(std::declval<const ControlVector<S<P>>&>()), Vector2<S<P>>)
WMR_PLANT_TRAIT(has_parameters, std::declval<const P&>().parameters(), const RobotParameters<S<P>>&)
WMR_PLANT_TRAIT(has_true_wheel_torque, std::declval<P&>().true_wheel_torque(std::declval<const ControlVector<S<P>>&>()),
                ControlVector<S<P>>)
WMR_PLANT_TRAIT(has_normal_loads, std::declval<const P&>().normal_loads(std::declval<const ControlVector<S<P>>&>()),
                Vector3<S<P>>)
WMR_PLANT_TRAIT(has_support_failure, std::declval<const P&>().failure(), SupportFailure)
#undef WMR_PLANT_TRAIT

template <class P, class = void>
struct has_scalar : std::false_type {};
template <class P>
struct has_scalar<P, void_t<typename P::Scalar>> : std::true_type {};

template <class P, bool = has_scalar<P>::value>
struct all : std::false_type {};
template <class P>
struct all<P, true> : std::integral_constant<bool, has_measure<P>::value && has_advance<P>::value &&
                                                       has_time<P>::value && has_steps<P>::value && has_dt<P>::value &&
                                                       has_reset<P>::value && has_state<P>::value> {};

}  // namespace plant_detail

/// True when P provides the whole plant interface above (every call noexcept).
template <class P>
inline constexpr bool is_plant_v = plant_detail::all<P>::value;

/// True when P reports the torque its wheels get (optional, see above).
template <class P>
inline constexpr bool has_true_wheel_torque_v = plant_detail::has_true_wheel_torque<P>::value;

/// True when P reports normal loads / support failures (optional, see above).
template <class P>
inline constexpr bool has_normal_loads_v = plant_detail::has_normal_loads<P>::value;
template <class P>
inline constexpr bool has_support_failure_v = plant_detail::has_support_failure<P>::value;

/// static_assert each part of the plant interface, one message per missing
/// member (use: static_assert(check_plant<P>())).
template <class P>
constexpr bool check_plant() noexcept {
  static_assert(plant_detail::has_scalar<P>::value, "a plant names its scalar type: using Scalar = ...");
  if constexpr (plant_detail::has_scalar<P>::value) {
    using namespace plant_detail;
    static_assert(has_measure<P>::value, "a plant provides Measurement<Scalar> measure() noexcept");
    static_assert(has_advance<P>::value, "a plant provides void advance(const ControlVector<Scalar>&) noexcept");
    static_assert(has_time<P>::value, "a plant provides Scalar time() const noexcept (t_k = k dt)");
    static_assert(has_steps<P>::value, "a plant provides std::int64_t steps() const noexcept");
    static_assert(has_dt<P>::value, "a plant provides Scalar dt() const noexcept");
    static_assert(has_reset<P>::value, "a plant provides void reset(const StateVector<Scalar>& x0) noexcept");
    static_assert(has_state<P>::value, "a plant provides its true StateVector<Scalar> state() const noexcept");
  }
  return is_plant_v<P>;
}

/// True when P gives the whole truth (every optional truth member above): a simulation plant does.
template <class P>
inline constexpr bool has_truth_v = plant_detail::has_true_measurement<P>::value&&
    plant_detail::has_true_heading<P>::value&& plant_detail::has_true_exogenous<P>::value&&
        plant_detail::has_true_wheel_acceleration<P>::value&& plant_detail::has_parameters<P>::value;

// ---- the truth, read in one place: the plant's own where it has it, else what is said above ----

template <class P>
Measurement<typename P::Scalar> true_measurement_of(P& p) noexcept {
  if constexpr (plant_detail::has_true_measurement<P>::value) {
    return p.true_measurement();
  } else {
    return p.measure();
  }
}

/// True when the plant declares `static constexpr bool kMeasureIsTruth = true`:
/// measure() is its true measurement, and true_heading() the measurement's
/// heading_cs whenever it carries one for its own pose (its sensors are exact).
/// ClosedLoop then logs the controller's own tracking state as the truth's
/// (the same function of the same values) instead of computing it again.
template <class P, class = void>
struct measure_is_truth : std::false_type {};
template <class P>
struct measure_is_truth<P, std::void_t<decltype(P::kMeasureIsTruth)>>
    : std::integral_constant<bool, P::kMeasureIsTruth> {};
template <class P>
inline constexpr bool measure_is_truth_v = measure_is_truth<P>::value;

/// (cos, sin) of the true heading; `m`: true_measurement_of(p) at this step.
template <class P>
Vector2<typename P::Scalar> true_heading_of(P& p, const Measurement<typename P::Scalar>& m) noexcept {
  if constexpr (plant_detail::has_true_heading<P>::value) {
    (void)m;
    return p.true_heading();
  } else {
    return Vector2<typename P::Scalar>(std::cos(m.pose[2]), std::sin(m.pose[2]));
  }
}

template <class P>
const ExogenousSample<typename P::Scalar>& true_exogenous_of(P& p) noexcept {
  if constexpr (plant_detail::has_true_exogenous<P>::value) {
    return p.true_exogenous();
  } else {
    (void)p;
    static const ExogenousSample<typename P::Scalar> none{};
    return none;
  }
}

template <class P>
Vector2<typename P::Scalar> true_wheel_acceleration_of(P& p, const ControlVector<typename P::Scalar>& tau) noexcept {
  if constexpr (plant_detail::has_true_wheel_acceleration<P>::value) {
    return p.true_wheel_acceleration(tau);
  } else {
    (void)p;
    (void)tau;
    return Vector2<typename P::Scalar>::Constant(std::numeric_limits<typename P::Scalar>::quiet_NaN());
  }
}

template <class P>
RobotParameters<typename P::Scalar> parameters_of(const P& p) noexcept {
  if constexpr (plant_detail::has_parameters<P>::value) {
    return p.parameters();
  } else {
    (void)p;
    return RobotParameters<typename P::Scalar>::table1();
  }
}

}  // namespace wmr
