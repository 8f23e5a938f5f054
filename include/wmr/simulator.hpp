// The paper's simulated robot as a plant (plant_concept.hpp): the slipping
// differential drive of plant.hpp (kinematics (5), dynamics (13), corrected as
// in docs/MODEL.md) advanced by one classic RK4 step per control period under
// a zero-order hold, at t_k = k dt from an integer step count (t never
// drifts), the last RK4 stage at t_{k+1} = (k + 1) dt exactly, so the
// exogenous signals (slips, tau_d) cached at that stage are the next
// measurement's. It sets the model's stage shift to dt/2 itself (RK4's two
// mid-point stages by the addition theorems, no sin/cos/tanh): no loop has to
// remember the model's caching knobs.
#pragma once

#include <cstdint>

#include "wmr/plant.hpp"
#include "wmr/plant_concept.hpp"
#include "wmr/rk4.hpp"
#include "wmr/tracking.hpp"

namespace wmr {

template <class Scalar_>
class SlippingSimulator {
 public:
  using Scalar = Scalar_;
  using Model = SlippingWmr<Scalar>;
  using State = StateVector<Scalar>;

  /// Table 1 robot, no slip, no disturbance, dt = 1 ms.
  SlippingSimulator() noexcept : SlippingSimulator(Model()) {}

  /// The model stepped at the control period dt from the start state x0
  /// (default: M at the origin, theta = 0, wheels at rest, slips at 0).
  explicit SlippingSimulator(const Model& model, Scalar dt = Scalar(0.001), const State& x0 = State::Zero()) noexcept
      : model_(model), dt_(dt) {
    model_.set_stage_shift(dt_ / Scalar(2));  // RK4's mid-point stages need no sin/cos/tanh
    reset(x0);
  }

  /// Copies take the model, state and step count; RK4's stage storage is
  /// scratch, filled at every step, and not copied.
  SlippingSimulator(const SlippingSimulator& o) noexcept : model_(o.model_), x_(o.x_), dt_(o.dt_), k_(o.k_) {}
  SlippingSimulator& operator=(const SlippingSimulator& o) noexcept {
    model_ = o.model_;
    x_ = o.x_;
    dt_ = o.dt_;
    k_ = o.k_;
    return *this;
  }

  /// Back to k = 0 at the start state x0.
  void reset(const State& x0 = State::Zero()) noexcept {
    x_ = x0;
    k_ = 0;
  }

  /// Replace the model (robot, slips, disturbance) mid-run, keeping the state
  /// and the step count (fault tests change the plant under the controller).
  void set_model(const Model& model) noexcept {
    model_ = model;
    model_.set_stage_shift(dt_ / Scalar(2));
  }

  // ---- sensors and actuation ------------------------------------------------

  /// What the robot's sensors give at t_k: the pose of M, its rate (eq. 5,
  /// with the slip), the wheel rates. Exact here: a noisy sensor is a filter
  /// of the loop (ClosedLoop::step) or another plant. It carries the cos/sin
  /// of its heading (Measurement::heading_cs), which compute_tracking reuses.
  /// measure() is the true measurement and true_heading() its heading_cs (plant_concept.hpp).
  static constexpr bool kMeasureIsTruth = true;

  Measurement<Scalar> measure() noexcept {
    Measurement<Scalar> m;
    m.pose = x_.template head<3>();
    m.pose_rate = model_.pose_rate(x_, time());
    m.wheel_rates = x_.template segment<2>(state::kPhidotR);
    m.heading_of = x_[state::kTheta];
    m.heading_cs = model_.heading(m.heading_of);  // cached by pose_rate(): the controller needs no sincos
    m.has_heading = true;
    return m;
  }

  /// Hold tau over one classic RK4 step from t_k to t_{k+1} = (k + 1) dt.
  void advance(const ControlVector<Scalar>& tau) noexcept {
    model_.set_torque(tau);
    stepper_.do_step(model_, x_, time(), dt_,
                     scalar_of_count<Scalar>(k_ + 1) * dt_);  // last stage at t_{k+1}: cached for the next step
    ++k_;
  }

  // ---- shared exogenous phases (exogenous_recording.hpp) ----------------------

  /// Record into `rec` the phases a run of this plant from k = 0 evaluates
  /// over `steps` steps (two entries a step; until `rec` is full). The phases
  /// depend on time alone: a copy of the model is evaluated at the times
  /// advance() gives it (the same RK4 code with a system that only asks for
  /// the exogenous signals), about what one run's slips and tau_d cost.
  void record_exogenous(ExogenousRecording<Scalar>& rec, std::int64_t steps) const noexcept {
    Model model = model_;
    model.record_exogenous(&rec);
    struct TimesOnly {  // the RK4 stages' times, nothing integrated
      Model& m;
      void operator()(const State&, State& dxdt, Scalar t) noexcept {
        m.exogenous(t);
        dxdt.setZero();
      }
    } sys{model};
    Rk4<State> stepper;
    State x = State::Zero();
    for (std::int64_t k = 0; k < steps && rec.size() < rec.capacity(); ++k)
      stepper.do_step(sys, x, scalar_of_count<Scalar>(k) * dt_, dt_, scalar_of_count<Scalar>(k + 1) * dt_);
    model.record_exogenous(nullptr);
  }
  /// Replay `rec` (made by record_exogenous of a plant with the same phase
  /// key) from the next evaluation on: the same bits as computing them. False
  /// (nothing changed) for another key.
  bool replay_exogenous(const ExogenousRecording<Scalar>* rec) noexcept { return model_.replay_exogenous(rec); }

  Scalar time() const noexcept { return scalar_of_count<Scalar>(k_) * dt_; }  ///< t_k = k dt
  std::int64_t steps() const noexcept { return k_; }
  Scalar dt() const noexcept { return dt_; }

  // ---- truth (logging and metrics) -------------------------------------------

  const State& state() const noexcept { return x_; }
  Vector3<Scalar> pose() const noexcept { return x_.template head<3>(); }
  /// The exact measurement (the same as measure(): this plant's sensors are exact).
  Measurement<Scalar> true_measurement() noexcept { return measure(); }
  /// (cos theta, sin theta) of the true heading (cached by the model).
  Vector2<Scalar> true_heading() noexcept { return model_.heading(x_[state::kTheta]); }
  /// True slips (rates, accelerations) and tau_d at t_k.
  const ExogenousSample<Scalar>& true_exogenous() noexcept { return model_.exogenous(time()); }
  /// True wheel accelerations v' at t_k under the command tau: eq. (13) with
  /// the torque the wheels get (true_wheel_torque).
  Vector2<Scalar> true_wheel_acceleration(const ControlVector<Scalar>& tau) noexcept {
    return model_.wheel_acceleration(x_, model_.exogenous(time()), model_.wheel_torque(x_, tau));
  }
  /// After advance(tau): the wheel accelerations at the start of that step,
  /// RK4's first stage, which is true_wheel_acceleration(tau) at the state
  /// before the step, bit for bit (the same function of the same values).
  Vector2<Scalar> first_stage_wheel_acceleration() const noexcept {
    return stepper_.last_derivative().template segment<2>(state::kPhidotR);
  }
  /// The torque the wheels get at t_k for the command tau: the motor envelope
  /// at the wheel rates of the state at t_k (the start of the step; tau itself
  /// without motors).
  ControlVector<Scalar> true_wheel_torque(const ControlVector<Scalar>& tau) const noexcept {
    return model_.wheel_torque(x_, tau);
  }
  const RobotParameters<Scalar>& parameters() const noexcept { return model_.parameters(); }
  /// The torque held over the last (or next) step.
  const ControlVector<Scalar>& torque() const noexcept { return model_.torque(); }
  const Model& model() const noexcept { return model_; }
  bool state_finite() const noexcept { return x_.allFinite(); }

 private:
  Model model_;
  Rk4<State> stepper_;
  State x_ = State::Zero();
  Scalar dt_;
  std::int64_t k_{0};
};

static_assert(check_plant<SlippingSimulator<double>>(), "SlippingSimulator implements the plant interface");
static_assert(check_plant<SlippingSimulator<float>>(), "SlippingSimulator implements the plant interface");

}  // namespace wmr
