// The pose rate as firmware has to make it (docs/MODEL.md, "Sensors and the
// pose-rate estimator"): localisation gives the pose [x_M, y_M, theta] once
// per control period dt, with noise; the controller needs its rate
// [x_M', y_M', theta'] *including the slip* (tracking.hpp, ZetaDotSource::
// PoseRate). A raw difference (z_k - z_{k-1}) / dt of 1 mm pose noise at
// 1 kHz has sqrt(2) * 1 mm / 1 ms = 1.4 m/s of noise: useless. This estimator
// filters it.
//
// Design: per coordinate, a critically damped second-order tracking filter
// (the fading-memory g-h filter, Brookner, "Tracking and Kalman Filtering
// Made Easy", ch. 1), with an optional known input u (the encoders' rate):
//   predict  p^- = p + dt ((u_{k-1} + u_k) / 2 + b)
//   residual r   = z_k - p^-                 (theta: wrapped to [-pi, pi])
//   update   p   = p^- + g r,   b = b + (h / dt) r
//   output   rate_k = u_k + b
// with both poles at rho = exp(-omega dt): g = 1 - rho^2, h = (1 - rho)^2
// (the characteristic polynomial z^2 - (2 - g - h) z + (1 - g) = (z - rho)^2).
// For small omega dt this is the continuous loop p' = u + b + 2 omega (z - p),
// b' = omega^2 (z - p): the rate estimate is the true rate through
// omega^2 / (s + omega)^2 (the part the input u does not explain: with the
// encoders, only the slip; without, the whole rate).
//
// Noise / lag trade-off (z white with standard deviation sigma per sample):
//   rate noise    sigma_v = sigma sqrt(2 h^2 / (g (4 - 2g - h))) / dt
//                         ~ sigma sqrt(omega^3 dt / 4)       (rate_noise_gain())
//   raw difference         sigma sqrt(2) / dt
//   lag           a constant acceleration a of the unexplained rate is
//                 followed with the bias a (g - h/2) / h * dt ~ 2 a / omega
//                 (lag_time()); a ramp (constant rate) is followed exactly
//                 (type 2: no steady error on position or rate).
//   step response of the rate: 1 - (1 + omega t) exp(-omega t).
// Default omega = 25 rad/s at dt = 1 ms: sigma_v = 1.98 sigma per second
// (1 mm -> 2.0 mm/s, 1 mrad -> 2.0 mrad/s, 715 times less than the raw
// difference), lag time 80 ms (the circle's 0.19 m/s^2 centripetal
// acceleration: a 15 mm/s rate bias without encoders; with them only the
// slip's acceleration lags). Doubling omega costs 2.8x the noise and halves
// the lag. Measured: tests/core/test_pose_rate_estimator.cpp.
//
// Heading: the residual is wrapped to [-pi, pi], so a heading measured in
// (-pi, pi] (jumping by 2 pi) and an unwrapped one give the same rate; the
// filtered heading is kept in [-pi, pi].
//
// Header-only, Eigen only, fixed sizes, no heap; init() checks the config,
// step() is noexcept.
#pragma once

#include <cmath>

#include "wmr/config_error.hpp"
#include "wmr/field.hpp"
#include "wmr/paper_values.hpp"
#include "wmr/tracking.hpp"
#include "wmr/types.hpp"

namespace wmr {

template <class Scalar>
struct PoseRateEstimatorConfig {
  Scalar dt{Scalar(paper::kDt)};  ///< control period, the pose's sample period (s)
  Scalar bandwidth{25};           ///< omega (rad/s): both poles at exp(-omega dt); 0 < omega dt <= 1
  bool use_encoders{false};       ///< complementary: the encoders' body rate as the known input u
  Scalar r{Scalar(0.15)};         ///< wheel radius (m), for the encoders' rate
  Scalar b{Scalar(0.3)};          ///< half wheel separation (m), for the encoders' rate

  /// Its field a user sets, declared once (field.hpp): the tools' --pose-rate-bandwidth
  /// (dt, r and b come from the run and the robot).
  template <class Self, class Visit>
  static void visit_fields(Self& c, Visit&& visit) {
    visit(c.bandwidth,
          FieldSpec{"pose-rate-bandwidth", "OMEGA", "omega", "rad/s", "the pose-rate estimator's bandwidth", 0.1, 1e4,
                    false, 0, 0, false, "at most 1/dt; rate noise ~ sigma sqrt(OMEGA^3 dt / 4), lag ~ 2 / OMEGA"});
  }

  /// The first problem, or ConfigError::None: all finite, dt > 0,
  /// 0 < bandwidth dt <= 1, and with encoders r, b > 0.
  ConfigError check() const noexcept {
    const Scalar all[] = {dt, bandwidth, r, b};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    if (!(dt > 0)) return ConfigError::NonPositiveDt;
    if (!(bandwidth > 0 && bandwidth * dt <= Scalar(1))) return ConfigError::BandwidthOutOfRange;
    if (use_encoders && !(r > 0 && b > 0)) return ConfigError::NonPositiveLength;
    return ConfigError::None;
  }
};

template <class Scalar>
class PoseRateEstimator {
 public:
  using Config = PoseRateEstimatorConfig<Scalar>;

  /// Not usable until init(): step() leaves the rate at 0.
  PoseRateEstimator() noexcept = default;

  /// Check and take the config, then reset(). On an error nothing changes.
  ConfigError init(const Config& c) noexcept {
    const ConfigError e = c.check();
    if (e != ConfigError::None) return e;
    cfg_ = c;
    const Scalar rho = Scalar(std::exp(-c.bandwidth * c.dt));
    g_ = Scalar(1) - rho * rho;
    h_ = (Scalar(1) - rho) * (Scalar(1) - rho);
    h_over_dt_ = h_ / c.dt;
    ready_ = true;
    reset();
    return ConfigError::None;
  }

  /// Forget every sample: the next step() starts at its pose with rate u (0 without encoders).
  void reset() noexcept {
    pose_.setZero();
    bias_.setZero();
    u_prev_.setZero();
    rate_.setZero();
    started_ = false;
  }

  /// One sample (pose and, with use_encoders, wheel rates) at t_k; returns the
  /// estimated pose rate [x', y', theta'] at t_k.
  const Vector3<Scalar>& step(const Measurement<Scalar>& m) noexcept {
    if (!ready_) return rate_;
    const Vector3<Scalar> u = encoder_rate(m);
    if (!started_) {
      pose_ = m.pose;
      pose_[2] = wrap_pi(pose_[2]);
      u_prev_ = u;
      rate_ = u;
      started_ = true;
      return rate_;
    }
    const Scalar half_dt = cfg_.dt / Scalar(2);
    for (int i = 0; i < 3; ++i) {
      const Scalar pred = pose_[i] + half_dt * (u_prev_[i] + u[i]) + cfg_.dt * bias_[i];
      Scalar res = m.pose[i] - pred;
      if (i == 2) res = wrap_pi(res);
      pose_[i] = pred + g_ * res;
      bias_[i] += h_over_dt_ * res;
    }
    pose_[2] = wrap_pi(pose_[2]);
    u_prev_ = u;
    rate_ = u + bias_;
    return rate_;
  }

  const Vector3<Scalar>& rate() const noexcept { return rate_; }
  /// The filtered pose (heading in [-pi, pi]).
  const Vector3<Scalar>& pose() const noexcept { return pose_; }
  const Config& config() const noexcept { return cfg_; }
  bool initialised() const noexcept { return ready_; }
  Scalar g() const noexcept { return g_; }
  Scalar h() const noexcept { return h_; }

  /// The rate noise per unit of white pose noise (1/s): sigma_v / sigma.
  static Scalar rate_noise_gain(Scalar bandwidth, Scalar dt) noexcept {
    const Scalar rho = Scalar(std::exp(-bandwidth * dt));
    const Scalar g = Scalar(1) - rho * rho, h = (Scalar(1) - rho) * (Scalar(1) - rho);
    return Scalar(std::sqrt(Scalar(2) * h * h / (g * (Scalar(4) - Scalar(2) * g - h)))) / dt;
  }
  /// The rate's bias per unit of constant acceleration (s): ~ 2 / bandwidth.
  static Scalar lag_time(Scalar bandwidth, Scalar dt) noexcept {
    const Scalar rho = Scalar(std::exp(-bandwidth * dt));
    const Scalar g = Scalar(1) - rho * rho, h = (Scalar(1) - rho) * (Scalar(1) - rho);
    return (g - h / Scalar(2)) / h * dt;
  }

 private:
  static Scalar wrap_pi(Scalar a) noexcept {
    const Scalar pi = Scalar(3.14159265358979323846264338327950288);
    if (a > pi || a < -pi) return Scalar(std::remainder(a, Scalar(2) * pi));
    return a;
  }

  /// The encoders' rate in the world frame at the filtered heading (predicted to t_k): forward
  /// speed r (v1 + v2) / 2, yaw rate r (v1 - v2) / (2 b) (no slip); 0 without encoders.
  Vector3<Scalar> encoder_rate(const Measurement<Scalar>& m) const noexcept {
    if (!cfg_.use_encoders) return Vector3<Scalar>::Zero();
    const Scalar v1 = m.wheel_rates[0], v2 = m.wheel_rates[1];
    const Scalar fwd = cfg_.r * (v1 + v2) / Scalar(2);
    const Scalar th = started_ ? pose_[2] + cfg_.dt * rate_[2] : m.pose[2];  // the heading predicted for t_k
    return Vector3<Scalar>(fwd * Scalar(std::cos(th)), fwd * Scalar(std::sin(th)),
                           cfg_.r * (v1 - v2) / (Scalar(2) * cfg_.b));
  }

  Config cfg_{};
  Scalar g_{0}, h_{0}, h_over_dt_{0};
  Vector3<Scalar> pose_ = Vector3<Scalar>::Zero();
  Vector3<Scalar> bias_ = Vector3<Scalar>::Zero();  ///< the rate the input u does not explain
  Vector3<Scalar> u_prev_ = Vector3<Scalar>::Zero();
  Vector3<Scalar> rate_ = Vector3<Scalar>::Zero();
  bool ready_{false};
  bool started_{false};
};

}  // namespace wmr
