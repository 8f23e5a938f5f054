// The slipping differential-drive robot: kinematics (5) with longitudinal and
// lateral slip and the reduced dynamics (13), corrected as in docs/MODEL.md:
//   Omega = r (v1 + v2)/2 + (gdR + gdL)/2,  w = r (v1 - v2)/(2b) + (gdR - gdL)/(2b)
//   x_M' = Omega cos(th) - etad sin(th),  y_M' = Omega sin(th) + etad cos(th),  th' = w
//   M v' + B(w) v + Q gdd + (1/r) B(w) gd + Cc w etad [1;1] + G etadd + tau_d(t) = tau
// The torque is an input held by the caller (zero-order hold over a step).
// With drive motors (motor.hpp, MotorLimits) the wheel gets the motor's
// torque envelope of the held command, evaluated at the wheel rates of every
// RK4 stage (the motor acts continuously); without (the default, infinity)
// the held command itself, by the very code path of a plant without motors.
// Bearing friction (bearing_friction.hpp; none by default) is subtracted from
// what the wheel gets, at the same stage wheel rates: unmodelled by every controller.
// This is the model (the stepper's system function); the plant a loop steps is
// wmr::SlippingSimulator (simulator.hpp), which owns one and configures its
// caches (stage shift, heading): loops do not call those knobs themselves.
#pragma once

#include <cmath>
#include <cstring>
#include <limits>

#include "wmr/eigen_config.hpp"  // before Eigen: its asserts routed (Debug without a heap)
#include <Eigen/Core>

#include "wmr/bearing_friction.hpp"
#include "wmr/disturbance.hpp"
#include "wmr/exogenous_recording.hpp"
#include "wmr/motor.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/slip.hpp"
#include "wmr/types.hpp"

namespace wmr {

/// Plant state: the pose of M, the wheel rates, and (for logging) the slip
/// coordinates, which start at 0 and are integrated from the slip rates.
template <class Scalar>
using StateVector = Eigen::Matrix<Scalar, 8, 1>;

namespace state {
enum Index : int { kX = 0, kY = 1, kTheta = 2, kPhidotR = 3, kPhidotL = 4, kGammaR = 5, kGammaL = 6, kEta = 7 };
}

/// Everything exogenous at one instant: slips (rates, accelerations) and tau_d.
template <class Scalar>
struct ExogenousSample {
  SlipSample<Scalar> slip;
  Vector2<Scalar> tau_d = Vector2<Scalar>::Zero();
  /// The largest lateral sliding speed of a drive wheel's contact, max_j
  /// |etadot + x_j theta'| (m/s; x_j the wheel ahead of M: a skid-steer
  /// robot's turn skids its wheels sideways); NaN: |slip.rate[2]| (one wheel a side at x = 0).
  Scalar skid = std::numeric_limits<Scalar>::quiet_NaN();
};

template <class Scalar>
class SlippingWmr {
 public:
  SlippingWmr() noexcept : SlippingWmr(RobotParameters<Scalar>::table1()) {}
  /// `motor`: the drive motors in front of both wheels (motor.hpp); `bearing`:
  /// the wheels' bearing friction (bearing_friction.hpp). The defaults, no
  /// limit and no friction, are the paper's robot.
  explicit SlippingWmr(const RobotParameters<Scalar>& p, const SlipProfile<Scalar>& slip = SlipProfile<Scalar>::none(),
                       const Disturbance<Scalar>& dist = Disturbance<Scalar>::none(),
                       const MotorLimits<Scalar>& motor = MotorLimits<Scalar>::none(),
                       const BearingFriction<Scalar>& bearing = BearingFriction<Scalar>::none()) noexcept
      : params_(p),
        dyn_(ReducedDynamics<Scalar>::from(p)),
        slip_(slip),
        dist_(dist),
        motor_(motor),
        bearing_(bearing),
        drive_on_(motor.active() || bearing.active()) {
    invert2(dyn_.M(), M_inv_);
    half_r_ = p.r / Scalar(2);
    r_over_2b_ = p.r / (Scalar(2) * p.b);
    inv_2b_ = Scalar(1) / (Scalar(2) * p.b);
    match_disturbance_to_slip();
  }

  /// The torque held over the next integration step (zero-order hold): the
  /// command; with motors the wheel gets wheel_torque(x, command) at each stage.
  void set_torque(const ControlVector<Scalar>& tau) noexcept { tau_ = tau; }
  const ControlVector<Scalar>& torque() const noexcept { return tau_; }

  /// The drive motors (MotorLimits::none() without), and whether they limit anything.
  const MotorLimits<Scalar>& motor() const noexcept { return motor_; }
  bool has_motor() const noexcept { return motor_.active(); }
  /// The wheels' bearing friction (BearingFriction::none() without).
  const BearingFriction<Scalar>& bearing() const noexcept { return bearing_; }

  /// The torque the wheels get at state x for the command tau: the motor
  /// envelope at x's wheel rates (motor_torque, motor.hpp), less the bearing
  /// friction at them; tau itself without either.
  ControlVector<Scalar> wheel_torque(const StateVector<Scalar>& x, const ControlVector<Scalar>& tau) const noexcept {
    if (!drive_on_) return tau;
    return drive_torque(motor_, bearing_, tau, Vector2<Scalar>(x[state::kPhidotR], x[state::kPhidotL]));
  }

  /// Slips and disturbance at t. The last evaluation is cached: RK4's two
  /// mid-point stages, and the measurement and first stage, share a time.
  /// tau_d reuses the slip profile's sin/cos of bit-identical arguments (the
  /// paper's tau_d frequencies 0.5 and 0.4 are slip frequencies too).
  /// With set_stage_shift(h), a time equal to the cached one plus h (RK4's
  /// mid-point after its first stage) is reached by the addition theorems
  /// from the cached phases, without any sin, cos or tanh call.
  const ExogenousSample<Scalar>& exogenous(Scalar t) noexcept {
    if (!(t == cache_t_)) refresh(t);
    return cache_;
  }

  /// Evaluate the exogenous signals at t_c + h from those at the cached t_c
  /// by the addition theorems (deliberately not bit-identical to evaluating
  /// at t_c + h directly: a few ulp apart). SlippingSimulator sets h = dt/2,
  /// the RK4 mid-point, which then costs no transcendental call; h <= 0 turns it off.
  void set_stage_shift(Scalar h) noexcept {
    slip_shift_ = h > Scalar(0) ? slip_.shift(h) : SlipShift<Scalar>{};  // h = 0: off
    dist_shift_ = h > Scalar(0) ? dist_.shift(h) : DisturbanceShift<Scalar>{};
    cache_t_ = std::numeric_limits<Scalar>::quiet_NaN();
    replay_ = nullptr;  // the key changed: a recording no longer applies
    recording_.p = nullptr;
  }

  /// The key of this plant's phases (exogenous_recording.hpp): its slip
  /// profile's and disturbance's phase parameters and the stage shift.
  ExogenousPhaseKey<Scalar> phase_key() const noexcept {
    ExogenousPhaseKey<Scalar> k;
    k.v[0] = slip_shift_.h;
    slip_.phase_key(k.v + 1);
    dist_.phase_key(k.v + 1 + ExogenousPhaseKey<Scalar>::kSlip);
    return k;
  }

  /// From the next evaluation on (the cache emptied), take the phases from
  /// `rec` while its times match this plant's, then compute on (exact: see
  /// exogenous_recording.hpp). Refused (false, nothing changed) when `rec`
  /// was made under another key; null stops replaying. Call it before the
  /// first evaluation, where record_exogenous starts: emptying a full cache
  /// mid-run may change the next evaluation's last bits (as set_stage_shift).
  bool replay_exogenous(const ExogenousRecording<Scalar>* rec) noexcept {
    if (rec && rec->key() != phase_key()) return false;
    replay_ = rec;
    replay_next_ = 0;
    recording_.p = nullptr;
    cache_t_ = std::numeric_limits<Scalar>::quiet_NaN();
    return true;
  }

  /// Evaluations taken from the replayed recording so far (since replay_exogenous).
  std::size_t replayed() const noexcept { return replay_next_; }

  /// From the next evaluation on (the cache emptied), append every
  /// evaluation's phases to `rec` (until it is full); null stops. Copies of
  /// this plant do not record (SlippingSimulator::record_exogenous records on
  /// a copy of its own).
  void record_exogenous(ExogenousRecording<Scalar>* rec) noexcept {
    recording_.p = rec;
    replay_ = nullptr;
    if (rec) rec->start(phase_key());
    cache_t_ = std::numeric_limits<Scalar>::quiet_NaN();
  }

  /// (cos theta, sin theta). The last angle is cached by its bit pattern: the
  /// measurement, RK4's first stage and the truth's p_P, e and f (truth.hpp)
  /// all use the heading of the same state.
  Vector2<Scalar> heading(Scalar theta) noexcept {
    if (std::memcmp(&theta, &heading_theta_, sizeof(Scalar)) != 0) {
      heading_ = Vector2<Scalar>(std::cos(theta), std::sin(theta));
      heading_theta_ = theta;
    }
    return heading_;
  }

  /// Rate of the pose (x_M', y_M', theta') at state x and time t: eq. (5).
  Vector3<Scalar> pose_rate(const StateVector<Scalar>& x, Scalar t) noexcept {
    const ExogenousSample<Scalar>& ex = exogenous(t);
    const Vector2<Scalar> cs = heading(x[state::kTheta]);
    return pose_rate(x, ex, cs[0], cs[1]);
  }

  /// Wheel accelerations v' under torque tau AT THE WHEEL (after the motor
  /// envelope, wheel_torque): eq. (13) solved with M^-1.
  Vector2<Scalar> wheel_acceleration(const StateVector<Scalar>& x, const ExogenousSample<Scalar>& ex,
                                     const ControlVector<Scalar>& tau) const noexcept {
    const Vector2<Scalar> v(x[state::kPhidotR], x[state::kPhidotL]);
    const Vector2<Scalar> gd(ex.slip.rate[0], ex.slip.rate[1]);
    const Vector2<Scalar> gdd(ex.slip.accel[0], ex.slip.accel[1]);
    const Scalar etad = ex.slip.rate[2], etadd = ex.slip.accel[2];
    const Scalar w = yaw_rate(v, gd);
    // B(w) v + (1/r) B(w) gd = Bc w J (v + gd/r)
    const Vector2<Scalar> Bterm = (dyn_.Bc * w) * apply_J(Vector2<Scalar>(v + dyn_.inv_r * gd));
    const Vector2<Scalar> Qgdd(dyn_.Q1 * gdd[0] + dyn_.Q2 * gdd[1], dyn_.Q2 * gdd[0] + dyn_.Q1 * gdd[1]);
    const Scalar Cterm = dyn_.Cc * w * etad;
    const Scalar Gterm = dyn_.Gc * etadd;
    const Vector2<Scalar> rhs(tau[0] - Bterm[0] - Qgdd[0] - Cterm - Gterm - ex.tau_d[0],
                              tau[1] - Bterm[1] - Qgdd[1] - Cterm + Gterm - ex.tau_d[1]);
    return M_inv_ * rhs;
  }

  /// The system function for the stepper: dxdt = f(x, t) with the held
  /// torque, through the motor envelope at this stage's wheel rates.
  void operator()(const StateVector<Scalar>& x, StateVector<Scalar>& dxdt, Scalar t) noexcept {
    const ExogenousSample<Scalar>& ex = exogenous(t);
    const Vector2<Scalar> cs = heading(x[state::kTheta]);
    dxdt.template head<3>() = pose_rate(x, ex, cs[0], cs[1]);
    if (drive_on_) {
      dxdt.template segment<2>(state::kPhidotR) = wheel_acceleration(x, ex, wheel_torque(x, tau_));
    } else {
      dxdt.template segment<2>(state::kPhidotR) = wheel_acceleration(x, ex, tau_);  // no motor model
    }
    dxdt.template tail<3>() = ex.slip.rate;
  }

  const RobotParameters<Scalar>& parameters() const noexcept { return params_; }
  const ReducedDynamics<Scalar>& dynamics() const noexcept { return dyn_; }
  const SlipProfile<Scalar>& slip() const noexcept { return slip_; }
  const Disturbance<Scalar>& disturbance() const noexcept { return dist_; }

  /// True yaw rate w = mu + vt (eq. 4).
  Scalar yaw_rate(const Vector2<Scalar>& v, const Vector2<Scalar>& gd) const noexcept {
    return r_over_2b_ * (v[0] - v[1]) + inv_2b_ * (gd[0] - gd[1]);
  }

 private:
  Vector3<Scalar> pose_rate(const StateVector<Scalar>& x, const ExogenousSample<Scalar>& ex, Scalar c,
                            Scalar s) const noexcept {
    const Scalar v1 = x[state::kPhidotR], v2 = x[state::kPhidotL];
    const Scalar gdR = ex.slip.rate[0], gdL = ex.slip.rate[1], etad = ex.slip.rate[2];
    const Scalar Omega = half_r_ * (v1 + v2) + Scalar(0.5) * (gdR + gdL);  // eq. (3)
    const Scalar w = r_over_2b_ * (v1 - v2) + inv_2b_ * (gdR - gdL);       // eq. (4)
    return Vector3<Scalar>(Omega * c - etad * s, Omega * s + etad * c, w);
  }

  WMR_NOINLINE void refresh(Scalar t) noexcept {  // out of line: the RHS that calls it stays inlined (types.hpp)
    if (replay_) {
      if (const ExogenousPhases<Scalar>* e = replay_->at(replay_next_, t)) {  // what compute_phases(t) gives here
        ++replay_next_;
        slip_phase_ = e->slip;
        dist_phase_ = e->dist;
        finish_refresh(t);
        return;
      }
      replay_ = nullptr;  // another time than the recording's: compute from here on, from the same phases
    }
    compute_phases(t);
    if (recording_.p) recording_.p->push(t, slip_phase_, dist_phase_);
    finish_refresh(t);
  }

  /// The slip and tau_d phases at t (from the cached ones at t - h by the
  /// addition theorems where the stage shift applies).
  void compute_phases(Scalar t) noexcept {
    const bool shifted = slip_shift_.h > Scalar(0) && t == cache_t_ + slip_shift_.h;
    if (shifted && slip_.advance(slip_phase_, cache_t_, slip_shift_)) {
      Disturbance<Scalar>::advance(dist_phase_, dist_shift_);
    } else {
      slip_phase_ = slip_.phase(t);
      const Scalar* sine[2] = {nullptr, nullptr};
      const Scalar* cosine[2] = {nullptr, nullptr};
      for (int i = 0; i < 2; ++i) {
        const int j = dist_src_[i];
        if (j >= 3) {
          sine[i] = &slip_phase_.s1[j - 3];
          cosine[i] = &slip_phase_.c1[j - 3];
        } else if (j >= 0) {
          sine[i] = &slip_phase_.s0[j];
          cosine[i] = &slip_phase_.c0[j];
        }
      }
      dist_phase_ = dist_.phase(t, sine, cosine);
    }
  }

  /// The samples at t from the phases (arithmetic only: amplitudes and scales).
  void finish_refresh(Scalar t) noexcept {
    cache_.slip = slip_.sample(slip_phase_);
    cache_.tau_d = dist_.sample(dist_phase_, t);
    cache_t_ = t;
  }

  /// Which slip phase holds tau_d channel i's sin/cos (omega_i t): 0-2 the
  /// slip channel's w0 t, 3-5 its w1 t (a window that does not repeat: tw = t),
  /// -1 none. Matched by the frequencies' bits once, so the products have the
  /// same bits at every t and so do their sin/cos (what the per-evaluation memo
  /// search of SinCosMemo found; where it found an unrelated argument with the
  /// same bits, sin/cos of omega_i t computed directly are those values too).
  void match_disturbance_to_slip() noexcept {
    for (int i = 0; i < 2; ++i) {
      dist_src_[i] = -1;
      if (!slip_.active() || !dist_.active() || !dist_.oscillates(i)) continue;
      const Scalar w = dist_.omega(i);
      for (int j = 0; j < 3 && dist_src_[i] < 0; ++j) {
        const Scalar w0 = slip_.channel(j).w0, w1 = slip_.channel(j).w1;
        if (std::memcmp(&w, &w0, sizeof(Scalar)) == 0)
          dist_src_[i] = j;
        else if (!(slip_.period() > Scalar(0)) && std::memcmp(&w, &w1, sizeof(Scalar)) == 0)
          dist_src_[i] = 3 + j;
      }
    }
  }

  RobotParameters<Scalar> params_;
  ReducedDynamics<Scalar> dyn_;
  SlipProfile<Scalar> slip_;
  Disturbance<Scalar> dist_;
  MotorLimits<Scalar> motor_{};
  BearingFriction<Scalar> bearing_{};
  bool drive_on_{false};  // motor_.active() || bearing_.active(), once
  Matrix2<Scalar> M_inv_ = Matrix2<Scalar>::Identity();
  Scalar half_r_{}, r_over_2b_{}, inv_2b_{};
  ControlVector<Scalar> tau_ = ControlVector<Scalar>::Zero();
  ExogenousSample<Scalar> cache_{};
  Scalar cache_t_{std::numeric_limits<Scalar>::quiet_NaN()};
  SlipPhase<Scalar> slip_phase_{};  // the phases behind cache_
  DisturbancePhase<Scalar> dist_phase_{};
  SlipShift<Scalar> slip_shift_{};  // h == 0: no stage shift
  DisturbanceShift<Scalar> dist_shift_{};
  int dist_src_[2] = {-1, -1};                          // match_disturbance_to_slip()
  const ExogenousRecording<Scalar>* replay_ = nullptr;  // replay_exogenous(): phases read from here
  std::size_t replay_next_ = 0;                         // its next entry
  /// record_exogenous()'s recording: phases appended here. A copy of the plant never records (it is
  /// null in every copy): two plants appending to one recording would interleave their sequences.
  struct RecordingTarget {
    ExogenousRecording<Scalar>* p = nullptr;
    RecordingTarget() noexcept = default;
    RecordingTarget(const RecordingTarget&) noexcept {}
    RecordingTarget& operator=(const RecordingTarget&) noexcept {
      p = nullptr;
      return *this;
    }
  };
  RecordingTarget recording_{};
  Vector2<Scalar> heading_ = Vector2<Scalar>(Scalar(1), Scalar(0));
  Scalar heading_theta_{0};  // (cos 0, sin 0) = (1, 0): +0 only, -0 has other bits
};

}  // namespace wmr
