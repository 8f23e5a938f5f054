// Simulated sensors (issue 11, "sensors as a robot has them"): from the
// plant's exact Measurement at step k, what a robot would see. A filter of
// ClosedLoop::step (closed_loop.hpp): the plant and what is logged (its
// truth) are untouched. In this order, at step k:
//   1. pose noise: x, y += sigma_m N(0,1), theta += sigma_rad N(0,1)
//   2. pose-rate noise (only when the rate is measured): x', y' += sigma_mps
//      N(0,1), theta' += sigma_radps N(0,1)
//   3. encoders with N counts per wheel turn: the wheel angle is the
//      trapezoidal integral of the exact wheel rate over the control periods
//      (the plant's state has no wheel angle), quantised to whole counts
//      (floor); the rate is (count_k - count_{k-1}) 2 pi / (N dt), 0 at the
//      first sample. Its resolution is 2 pi / (N dt): 1.5 rad/s for 4096
//      counts at 1 kHz.
//   4. delay of D control periods (0 <= D <= kMaxDelay): the controller gets
//      the sensed measurement of step k - D (pose, rate and wheel rates
//      alike); before step D, the first one.
//   5. --pose-rate estimated: the pose rate is replaced by the library's
//      PoseRateEstimator on the sensed, delayed pose (and wheel rates).
// Noise: Gaussian by Box-Muller from counter-based SplitMix64 streams
// (random.hpp, counter_stream): draw k of stream "pose" or "rate" is a pure
// function of (--noise-seed, stream, k), independent of --seed (the weights),
// of the other options and of wmr_batch's threads. A zero sigma draws nothing.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "wmr/pose_rate_estimator.hpp"
#include "wmr/random.hpp"
#include "wmr/tools/scenario.hpp"
#include "wmr/tools/sensor_noise.hpp"
#include "wmr/tracking.hpp"

namespace wmr {
namespace tools {

/// Streams of counter_stream (random.hpp).
inline constexpr std::uint64_t kPoseNoiseStream = 1, kRateNoiseStream = 2;

/// The sensors of a run: what the user sets (SensorNoise: pose_sigma, rate_sigma,
/// encoder_counts, delay; sensor_noise.hpp) and what the run and the robot give.
struct SensorConfig : SensorNoise {
  PoseRateSource pose_rate = PoseRateSource::Measured;
  std::uint64_t seed = 1;
  double dt = 1e-3;
  double bandwidth = 25;     ///< estimator omega (rad/s)
  double r = 0.15, b = 0.3;  ///< the robot's wheel radius and half separation (the encoders' rate)

  /// True when the sensors are the plant's exact ones (nothing to apply).
  bool exact() const noexcept {
    return pose_sigma[0] == 0 && pose_sigma[1] == 0 && rate_sigma[0] == 0 && rate_sigma[1] == 0 &&
           pose_rate == PoseRateSource::Measured && encoder_counts == 0 && delay == 0;
  }
};

/// The sensors of a scenario (its options and robot).
SensorConfig sensor_config(const Scenario& s);

template <class Scalar>
class SensorModel {
 public:
  explicit SensorModel(const SensorConfig& c) noexcept : cfg_(c) {
    if (cfg_.delay < 0) cfg_.delay = 0;
    if (cfg_.delay > kMaxDelay) cfg_.delay = kMaxDelay;
    PoseRateEstimatorConfig<Scalar> e;
    e.dt = Scalar(c.dt);
    e.bandwidth = Scalar(c.bandwidth);
    e.use_encoders = c.pose_rate == PoseRateSource::Estimated;
    e.r = Scalar(c.r);
    e.b = Scalar(c.b);
    estimator_error_ = estimator_.init(e);
    reset();
  }

  void reset() noexcept {
    calls_ = 0;
    angle_[0] = angle_[1] = 0;
    count_[0] = count_[1] = 0;
    last_rate_[0] = last_rate_[1] = 0;
    estimator_.reset();
  }

  /// ClosedLoop::step's filter: the exact measurement of step k in, the sensed one out.
  void operator()(std::int64_t k, Measurement<Scalar>& m) noexcept {
    const std::uint64_t uk = static_cast<std::uint64_t>(k);
    if (cfg_.pose_sigma[0] != 0 || cfg_.pose_sigma[1] != 0) add_noise(kPoseNoiseStream, uk, cfg_.pose_sigma, m.pose);
    if (cfg_.pose_rate == PoseRateSource::Measured && (cfg_.rate_sigma[0] != 0 || cfg_.rate_sigma[1] != 0))
      add_noise(kRateNoiseStream, uk, cfg_.rate_sigma, m.pose_rate);
    if (cfg_.encoder_counts > 0) quantise(m);
    if (cfg_.delay > 0) {
      const std::size_t n = static_cast<std::size_t>(cfg_.delay) + 1;
      ring_[static_cast<std::size_t>(calls_ % n)] = m;
      m = ring_[calls_ >= cfg_.delay ? static_cast<std::size_t>((calls_ + 1) % n) : 0];
    }
    ++calls_;
    if (cfg_.pose_rate != PoseRateSource::Measured) m.pose_rate = estimator_.step(m);
  }

  const SensorConfig& config() const noexcept { return cfg_; }
  const PoseRateEstimator<Scalar>& estimator() const noexcept { return estimator_; }
  ConfigError estimator_error() const noexcept { return estimator_error_; }

 private:
  /// v += sigma (x, y: sigma[0]; theta: sigma[1]) times draw k of `stream`.
  void add_noise(std::uint64_t stream, std::uint64_t k, const double (&sigma)[2], Vector3<Scalar>& v) const noexcept {
    SplitMix64 g = counter_stream(cfg_.seed, stream, k);
    double z[4];
    standard_normal_pair(g, z[0], z[1]);
    standard_normal_pair(g, z[2], z[3]);
    v[0] = Scalar(static_cast<double>(v[0]) + sigma[0] * z[0]);
    v[1] = Scalar(static_cast<double>(v[1]) + sigma[0] * z[1]);
    v[2] = Scalar(static_cast<double>(v[2]) + sigma[1] * z[2]);
  }

  void quantise(Measurement<Scalar>& m) noexcept {
    const double two_pi = 6.283185307179586476925286766559;
    const double n = static_cast<double>(cfg_.encoder_counts);
    for (int i = 0; i < 2; ++i) {
      const double w = static_cast<double>(m.wheel_rates[i]);
      if (calls_ > 0) angle_[i] += 0.5 * cfg_.dt * (last_rate_[i] + w);
      last_rate_[i] = w;
      const double c = std::floor(angle_[i] * n / two_pi);
      if (!std::isfinite(c) || std::fabs(c) > 9e18) {  // a diverged run: pass the rate on
        continue;
      }
      const long long count = static_cast<long long>(c);
      const long long diff = calls_ > 0 ? count - count_[i] : 0;
      count_[i] = count;
      m.wheel_rates[i] = Scalar(static_cast<double>(diff) * two_pi / (n * cfg_.dt));
    }
  }

  SensorConfig cfg_;
  std::int64_t calls_ = 0;
  double angle_[2] = {0, 0};
  long long count_[2] = {0, 0};
  double last_rate_[2] = {0, 0};
  std::array<Measurement<Scalar>, kMaxDelay + 1> ring_{};
  PoseRateEstimator<Scalar> estimator_;
  ConfigError estimator_error_ = ConfigError::None;
};

}  // namespace tools
}  // namespace wmr
