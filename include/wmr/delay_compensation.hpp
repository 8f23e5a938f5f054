// Delay compensation (issue 22; docs/MODEL.md 15): a Smith-predictor-style
// step for any controller. The controller's measurement is `measurement_delay`
// control periods old and the torque it sends acts `actuation_delay` periods
// later; over the whole horizon N = measurement_delay + actuation_delay the
// compensator predicts, with the nominal model and the torques already sent,
// the state at which the torque being computed will act, and hands the
// controller that prediction (and the target of that time) instead:
//
//   wheels (eq. 13 without slip, with Mhat = ratio M, Bhat = ratio Bc and a
//   disturbance estimate d_hat):  Mhat v' = tau - Bhat(w) v - d_hat
//   body:  u = r (v_R + v_L) / 2 + du,  w = r (v_R - v_L) / (2 b) + dw,
//          the lateral speed l, du and dw (the slip's share of the measured
//          motion) held at their measured values over the horizon
//   pose:  theta' = w,  x' = u cos theta - l sin theta,  y' = u sin theta + l cos theta
//
// integrated by explicit Euler at the control period, one step per period of
// the horizon with the torque that acts in it (sent N periods before, zero
// before the first). d_hat is a first-order disturbance observer on the
// delayed measurements: d = tau - Bhat(w) v - Mhat (v_k - v_{k-1}) / dt with the
// torque that acted between them, low-passed at `disturbance_bandwidth`
// (0: no estimate). The target is moved ahead by the actuation delay with its
// own derivatives: p + p' T + p'' T^2 / 2, p' + p'' T (T = actuation_delay dt).
//
// Real-time safe: noexcept, no allocation (a ring of MaxHorizon + 1 torques),
// at most MaxHorizon model steps per control period (about 40 operations
// each). With both delays 0 it changes nothing, bit for bit. Limits: the
// prediction is the nominal model's; a slip that changes within the horizon,
// an unlearned model error and a wrongly assumed delay (tested at +-1 period
// and +-25%) are not compensated.
//
// Use: after the sensors, predict(m) on the measurement and ahead(ref) on
// the target the controller is given (ClosedLoop::step's two filters), and
// sent(tau) with every torque the controller sends.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "wmr/config_error.hpp"
#include "wmr/paper_values.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/tracking.hpp"
#include "wmr/trajectory.hpp"
#include "wmr/types.hpp"

namespace wmr {

template <class Scalar>
struct DelayCompensationConfig {
  int measurement_delay = 0;                                          ///< control periods the measurement is old
  int actuation_delay = 0;                                            ///< control periods before a sent torque acts
  Scalar dt{Scalar(paper::kDt)};                                      ///< control period (s)
  RobotParameters<Scalar> robot = RobotParameters<Scalar>::table1();  ///< the nominal robot
  Scalar mhat_ratio{Scalar(0.8)};                                     ///< Mhat = ratio M (the controllers')
  Scalar disturbance_bandwidth{20};                                   ///< rad/s; 0: no disturbance estimate

  /// The first problem, or None: delays >= 0, a finite dt > 0, a valid robot,
  /// ratio > 0, bandwidth >= 0 (the horizon's bound is the compensator's).
  ConfigError check() const noexcept {
    if (!std::isfinite(dt) || !std::isfinite(mhat_ratio) || !std::isfinite(disturbance_bandwidth))
      return ConfigError::NonFinite;
    if (!(dt > 0)) return ConfigError::NonPositiveDt;
    if (measurement_delay < 0 || actuation_delay < 0 || !(mhat_ratio > 0) || !(disturbance_bandwidth >= 0))
      return ConfigError::NonPositiveBound;
    return robot.check();
  }
};

template <class Scalar, int MaxHorizon = 2048>
class DelayCompensator {
  static_assert(MaxHorizon >= 1, "a horizon of at least one period");

 public:
  /// Set the configuration; a horizon longer than MaxHorizon is refused
  /// (NonPositiveBound) and the compensator then does nothing.
  ConfigError init(const DelayCompensationConfig<Scalar>& c) noexcept {
    cfg_ = c;
    status_ = c.check();
    if (status_ == ConfigError::None && c.measurement_delay + c.actuation_delay > MaxHorizon)
      status_ = ConfigError::NonPositiveBound;
    const ReducedDynamics<Scalar> d = ReducedDynamics<Scalar>::from(c.robot);
    M_hat_ = c.mhat_ratio * d.M();
    M_hat_inv_.setIdentity();
    if (!invert2(M_hat_, M_hat_inv_) && status_ == ConfigError::None) status_ = ConfigError::SingularMhat;
    Bc_hat_ = c.mhat_ratio * d.Bc;
    alpha_ = c.disturbance_bandwidth * c.dt;
    if (alpha_ > Scalar(1)) alpha_ = Scalar(1);
    horizon_ = status_ == ConfigError::None ? c.measurement_delay + c.actuation_delay : 0;
    reset();
    return status_;
  }

  void reset() noexcept {
    for (ControlVector<Scalar>& t : sent_) t.setZero();
    calls_ = 0;
    d_hat_.setZero();
    have_last_ = false;
  }

  /// True when there is a delay to compensate.
  bool active() const noexcept { return horizon_ > 0; }

  /// The delayed measurement `m` (in place) becomes the prediction at the
  /// time the torque being computed will act.
  void predict(Measurement<Scalar>& m) noexcept {
    if (horizon_ == 0) return;
    const Scalar r = cfg_.robot.r, b = cfg_.robot.b, dt = cfg_.dt;
    bool finite = m.pose.allFinite() && m.pose_rate.allFinite() && m.wheel_rates.allFinite();
    if (!finite) return;  // the controller's own input guard handles it
    Vector2<Scalar> v = m.wheel_rates;
    // The disturbance observer, on two successive delayed measurements.
    if (have_last_ && alpha_ > Scalar(0)) {
      const ControlVector<Scalar> acted = sent_at(calls_ - 1 - horizon_);  // acted between them
      const Vector2<Scalar> acc = (v - last_v_) / dt;
      const Vector2<Scalar> d = acted - (Bc_hat_ * last_w_) * apply_J(last_v_) - M_hat_ * acc;
      if (d.allFinite()) d_hat_ += alpha_ * (d - d_hat_);
    }
    have_last_ = true;
    last_v_ = v;
    last_w_ = m.pose_rate[2];
    // The measured motion in the body frame, and the slip's share of it.
    Scalar th = m.pose[2];
    Scalar c = std::cos(th), s = std::sin(th);
    const Scalar u_meas = c * m.pose_rate[0] + s * m.pose_rate[1];
    const Scalar lat = -s * m.pose_rate[0] + c * m.pose_rate[1];
    const Scalar du = u_meas - r * (v[0] + v[1]) / Scalar(2);
    const Scalar dw = m.pose_rate[2] - r * (v[0] - v[1]) / (Scalar(2) * b);
    Scalar x = m.pose[0], y = m.pose[1];
    Scalar u = u_meas, w = m.pose_rate[2];
    for (int j = 0; j < horizon_; ++j) {
      const ControlVector<Scalar> tau = sent_at(calls_ - horizon_ + j);
      const Vector2<Scalar> vdot = M_hat_inv_ * (tau - (Bc_hat_ * w) * apply_J(v) - d_hat_);
      // Pose over the period with the motion at its start, then the wheels.
      x += dt * (u * c - lat * s);
      y += dt * (u * s + lat * c);
      th += dt * w;
      c = std::cos(th);
      s = std::sin(th);
      v += dt * vdot;
      u = r * (v[0] + v[1]) / Scalar(2) + du;
      w = r * (v[0] - v[1]) / (Scalar(2) * b) + dw;
    }
    m.pose << x, y, th;
    m.pose_rate << u * c - lat * s, u * s + lat * c, w;
    m.wheel_rates = v;
    m.has_heading = false;
  }

  /// The target the controller is given: ahead by the actuation delay.
  void ahead(TrajectoryPoint<Scalar>& ref) const noexcept {
    if (horizon_ == 0 || cfg_.actuation_delay == 0) return;
    const Scalar T = Scalar(cfg_.actuation_delay) * cfg_.dt;
    ref.p += T * ref.pd + (Scalar(0.5) * T * T) * ref.pdd;
    ref.pd += T * ref.pdd;
  }

  /// The torque the controller sent this period (call once per period, after it).
  void sent(const ControlVector<Scalar>& tau) noexcept {
    if (horizon_ == 0) return;
    sent_[static_cast<std::size_t>(calls_ % kRing)] = tau;
    ++calls_;
  }

  ConfigError init_status() const noexcept { return status_; }
  /// The disturbance estimate d_hat (N m at the wheels).
  const Vector2<Scalar>& disturbance() const noexcept { return d_hat_; }

 private:
  static constexpr std::int64_t kRing = MaxHorizon + 1;
  /// The torque sent at call k (zero before the first, k < 0).
  ControlVector<Scalar> sent_at(std::int64_t k) const noexcept {
    if (k < 0) return ControlVector<Scalar>::Zero();
    return sent_[static_cast<std::size_t>(k % kRing)];
  }

  DelayCompensationConfig<Scalar> cfg_{};
  ConfigError status_{ConfigError::NotInitialised};
  int horizon_ = 0;
  Matrix2<Scalar> M_hat_ = Matrix2<Scalar>::Identity(), M_hat_inv_ = Matrix2<Scalar>::Identity();
  Scalar Bc_hat_{0}, alpha_{0};
  std::array<ControlVector<Scalar>, static_cast<std::size_t>(kRing)> sent_{};
  std::int64_t calls_ = 0;
  Vector2<Scalar> d_hat_ = Vector2<Scalar>::Zero(), last_v_ = Vector2<Scalar>::Zero();
  Scalar last_w_{0};
  bool have_last_ = false;
};

}  // namespace wmr
