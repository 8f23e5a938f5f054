// The sampled-data closed loop (Section 4, docs/MODEL.md "Loop"): at t_k = k dt
// the plant's sensors are read, the controller returns tau_k, the plant holds
// it over one control period. The composition, and nothing else:
//   m = plant.measure();  filter(k, m);  controller.step(m, ref(t_k), out);
//   record e, s, p_P (and the true f of eq. 23, the torque the wheels got) from
//   the plant's truth;  plant.advance(tau_k).
// The plant is any type with the interface of plant_concept.hpp (default: the
// paper's RK4 simulation, simulator.hpp), the controller any type with that of
// controller_concept.hpp; both are checked at compile time. What is logged
// comes from the plant's true state (truth.hpp), never from the controller's
// view: under a measurement fault the logged e is the true one.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "wmr/control_output.hpp"
#include "wmr/controller_concept.hpp"
#include "wmr/plant.hpp"
#include "wmr/plant_concept.hpp"
#include "wmr/simulator.hpp"
#include "wmr/tracking.hpp"
#include "wmr/trajectory.hpp"
#include "wmr/truth.hpp"

namespace wmr {

/// Everything one control period produced, at t_k (state before the step).
template <class Scalar>
struct StepRecord {
  std::int64_t k{0};
  Scalar t{0};
  TrajectoryPoint<Scalar> ref{};
  StateVector<Scalar> x = StateVector<Scalar>::Zero();  ///< the plant's true state
  Vector2<Scalar> p_P = Vector2<Scalar>::Zero();        ///< the tracked point P = p_M + C [cos th, sin th] (true)
  Vector2<Scalar> e = Vector2<Scalar>::Zero();          ///< eq. (18), body frame, true; |e| = |p_D - p_P|
  Vector2<Scalar> s = Vector2<Scalar>::Zero();          ///< sliding vector, eq. (18), true
  ControlOutput<Scalar> control{};                      ///< tau_k, fhat, status
  /// The torque the wheels got at t_k: the plant's motor envelope of tau_k at
  /// the state of t_k (plant_concept.hpp, true_wheel_torque); tau_k itself
  /// for a plant without motors.
  ControlVector<Scalar> tau_wheel = ControlVector<Scalar>::Zero();
  Vector2<Scalar> f = Vector2<Scalar>::Zero();  ///< true f(x) (0 unless the controller estimates it)
  /// The true slip speeds [gammadot_R, gammadot_L, etadot] at t_k (m/s): the
  /// plant's true_exogenous() (prescribed, or measured by a physics plant).
  Vector3<Scalar> slip_rate = Vector3<Scalar>::Zero();
  /// The largest lateral sliding speed of a drive wheel's contact at t_k (m/s; plant.hpp's ExogenousSample::skid).
  Scalar skid{0};
  /// The normal loads [N_R, N_L, N_caster] at t_k under tau_k (N): the
  /// plant's normal_loads() where it has them (friction_plant.hpp), NaN otherwise.
  Vector3<Scalar> normal_load = Vector3<Scalar>::Constant(std::numeric_limits<Scalar>::quiet_NaN());
  Scalar weight_norm{0};
};

namespace closed_loop_detail {
template <class P, class = void>
struct has_first_stage : std::false_type {};
template <class P>
struct has_first_stage<P, std::void_t<decltype(std::declval<const P&>().first_stage_wheel_acceleration())>>
    : std::true_type {};
/// The controller offers its tracking state of this step (controller_shell.hpp: exact_tracking()).
template <class C, class S, class = void>
struct has_exact_tracking : std::false_type {};
template <class C, class S>
struct has_exact_tracking<C, S, std::void_t<decltype(std::declval<const C&>().exact_tracking())>>
    : std::is_same<decltype(std::declval<const C&>().exact_tracking()), const TrackingState<S>*> {};
}  // namespace closed_loop_detail

/// Identity measurement filter (the default of ClosedLoop::step).
struct ExactMeasurement {
  template <class Scalar>
  void operator()(std::int64_t, Measurement<Scalar>&) const noexcept {}
};

/// Identity reference filter (the default of ClosedLoop::step): the
/// controller sees the target of t_k.
struct ExactReference {
  template <class Scalar>
  void operator()(std::int64_t, TrajectoryPoint<Scalar>&) const noexcept {}
};

/// The longest actuation delay ClosedLoop holds, in control periods.
inline constexpr int kMaxActuationDelay = 1000;

template <class Scalar, class Controller, class Plant = SlippingSimulator<Scalar>>
class ClosedLoop {
  static_assert(check_plant<Plant>(), "ClosedLoop's Plant must implement plant_concept.hpp");
  static_assert(std::is_same<typename Plant::Scalar, Scalar>::value, "the plant's scalar is the loop's");
  static_assert(check_controller<Controller, Scalar>(),
                "ClosedLoop's Controller must implement controller_concept.hpp");

 public:
  /// The loop over a plant (already at its start state) and a controller.
  ClosedLoop(const Plant& plant, const Controller& controller, const Trajectory<Scalar>& trajectory) noexcept
      : plant_(plant),
        controller_(controller),
        trajectory_(trajectory),
        truth_(parameters_of(plant_), tracking_config_of<Scalar>(controller_)) {
    controller_.reset();
  }

  /// The paper's simulation of `model` at the control period dt (Plant =
  /// SlippingSimulator), from M at the origin, theta = 0, wheels at rest.
  ClosedLoop(const SlippingWmr<Scalar>& model, const Controller& controller, const Trajectory<Scalar>& trajectory,
             Scalar dt = Scalar(0.001)) noexcept
      : ClosedLoop(Plant(model, dt), controller, trajectory) {}

  /// Plant back to k = 0 at x0 (default: M at the origin, theta = 0, wheels
  /// at rest, slips at 0), controller reset.
  void reset(const StateVector<Scalar>& x0 = StateVector<Scalar>::Zero()) noexcept {
    plant_.reset(x0);
    controller_.reset();
    if (act_delay_ > 0)
      for (ControlVector<Scalar>& t : act_ring_) t.setZero();
  }

  /// Compute the true f(x) of eq. (23) at every step; only meaningful for
  /// controllers that estimate f.
  void set_log_true_f(bool on) noexcept { log_true_f_ = on; }

  /// Log the controller's own tracking state as the truth's where it is the
  /// same function of the same values (on by default; off: computed again, for
  /// the test that both give the same bits). Only with exact sensors
  /// (ExactMeasurement, ExactReference, a plant whose measure() is the truth:
  /// measure_is_truth_v), a controller that offers it for this step
  /// (exact_tracking()) and the truth's geometry (Truth::same_geometry).
  void set_reuse_tracking(bool on) noexcept { reuse_tracking_ = on; }

  /// The torque the controller sends at t_k acts on the plant from t_{k+n}
  /// on (n control periods of actuation delay, 0 .. kMaxActuationDelay; the
  /// plant gets zero torque before the first one arrives). 0: none (the default).
  void set_actuation_delay(int n) noexcept {
    act_delay_ = n < 0 ? 0 : (n > kMaxActuationDelay ? kMaxActuationDelay : n);
    for (ControlVector<Scalar>& t : act_ring_) t.setZero();
  }

  /// One control period. `filter(k, measurement)` may corrupt the measurement
  /// before the controller sees it (fault injection, sensors, a delay
  /// compensator's prediction) and `ref_filter(k, ref)` change the target it
  /// is given (a compensator's look-ahead); the plant and what is logged (from
  /// the plant's truth and the true target) are untouched.
  template <class Filter = ExactMeasurement, class RefFilter = ExactReference>
  const StepRecord<Scalar>& step(Filter&& filter = Filter{}, RefFilter&& ref_filter = RefFilter{}) noexcept {
    const Scalar t = plant_.time();
    rec_.k = plant_.steps();
    rec_.t = t;
    rec_.ref = trajectory_(t);
    rec_.x = plant_.state();

    Measurement<Scalar> m = plant_.measure();
    filter(rec_.k, m);
    if constexpr (std::is_same<std::decay_t<RefFilter>, ExactReference>::value) {
      controller_.step(m, rec_.ref, rec_.control);
    } else {
      TrajectoryPoint<Scalar> seen = rec_.ref;
      ref_filter(rec_.k, seen);
      controller_.step(m, seen, rec_.control);
    }

    constexpr bool kMayAdopt = std::is_same<std::decay_t<Filter>, ExactMeasurement>::value &&
                               std::is_same<std::decay_t<RefFilter>, ExactReference>::value &&
                               measure_is_truth_v<Plant> &&
                               closed_loop_detail::has_exact_tracking<Controller, Scalar>::value;
    if constexpr (kMayAdopt) {
      // Checked every step: a controller re-initialised through controller() may have another geometry.
      const TrackingState<Scalar>* ts = reuse_tracking_ ? controller_.exact_tracking() : nullptr;
      if (ts && same_geometry_as_truth())
        truth_.adopt(plant_, m, *ts);
      else
        truth_.track(plant_, rec_.ref);
    } else {
      truth_.track(plant_, rec_.ref);
    }
    rec_.p_P = truth_.p_P();
    rec_.e = truth_.e();
    rec_.s = truth_.s();
    {
      const auto& ex = true_exogenous_of(plant_);  // one call: it may compute the sample
      rec_.slip_rate = ex.slip.rate;
      rec_.skid = std::isnan(ex.skid) ? std::abs(ex.slip.rate[2]) : ex.skid;
    }
    rec_.weight_norm = weight_norm_of<Scalar>(controller_);
    // The torque that acts now: the one sent act_delay_ periods ago (zero before it).
    ControlVector<Scalar> acting = rec_.control.tau;
    if (act_delay_ > 0) {
      const std::size_t n = static_cast<std::size_t>(act_delay_) + 1;
      const std::size_t k = static_cast<std::size_t>(rec_.k);
      act_ring_[k % n] = rec_.control.tau;
      acting = act_ring_[(k + 1) % n];  // sent at k - act_delay_ (zero while k < act_delay_)
    }
    // True f: a plant that integrates by RK4 gives its wheel accelerations at
    // t_k as the step's first stage (SlippingSimulator), so f is completed
    // after advance() from them instead of evaluating eq. (13) again.
    constexpr bool kFirstStage = closed_loop_detail::has_first_stage<Plant>::value;
    ExogenousSample<Scalar> ex_k;
    if constexpr (estimates_f_v<Controller>) {
      if (log_true_f_) {
        if constexpr (kFirstStage)
          ex_k = true_exogenous_of(plant_);
        else
          rec_.f = truth_.f(plant_, acting, controller_.M_hat_inverse());
      }
    }

    if constexpr (has_true_wheel_torque_v<Plant>) {
      rec_.tau_wheel = plant_.true_wheel_torque(acting);
    } else {
      rec_.tau_wheel = acting;
    }
    if constexpr (has_normal_loads_v<Plant>) rec_.normal_load = plant_.normal_loads(acting);
    plant_.advance(acting);
    if constexpr (estimates_f_v<Controller> && kFirstStage) {
      if (log_true_f_)
        rec_.f = truth_.f(ex_k, plant_.first_stage_wheel_acceleration(), acting, controller_.M_hat_inverse());
    }
    return rec_;
  }

  /// True once the state is no longer finite.
  bool state_finite() const noexcept { return plant_.state().allFinite(); }

  std::int64_t steps() const noexcept { return plant_.steps(); }
  Scalar time() const noexcept { return plant_.time(); }
  Scalar dt() const noexcept { return plant_.dt(); }
  decltype(auto) state() const noexcept { return plant_.state(); }
  const StepRecord<Scalar>& last() const noexcept { return rec_; }
  Plant& plant() noexcept { return plant_; }
  const Plant& plant() const noexcept { return plant_; }
  Controller& controller() noexcept { return controller_; }
  const Controller& controller() const noexcept { return controller_; }
  const Trajectory<Scalar>& trajectory() const noexcept { return trajectory_; }
  const Truth<Scalar>& truth() const noexcept { return truth_; }

 private:
  /// The controller's tracking geometry is the truth's (read in place: no copy of its config).
  bool same_geometry_as_truth() const noexcept {
    if constexpr (controller_detail::has_tracking_config<Controller, Scalar>::value) {
      return truth_.same_geometry(controller_.config().tracking);
    } else {
      return truth_.same_geometry(TrackingConfig<Scalar>{});
    }
  }

  Plant plant_;
  Controller controller_;
  Trajectory<Scalar> trajectory_;
  Truth<Scalar> truth_;
  int act_delay_ = 0;
  std::array<ControlVector<Scalar>, kMaxActuationDelay + 1> act_ring_{};
  StepRecord<Scalar> rec_{};
  bool log_true_f_{true};
  bool reuse_tracking_{true};
};

}  // namespace wmr
