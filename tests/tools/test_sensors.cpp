// The simulated sensors (src/wmr/tools/sensors.hpp) and their options: the
// noise is deterministic per --noise-seed, has the asked statistics and does
// not depend on --seed, on other options or on wmr_batch's threads; the delay
// is an exact shift; the encoders quantise the wheel angle; the defaults are
// the exact sensors (nothing is applied); and in the closed loop 1 mm / 1 mrad
// pose noise with the estimated pose rate keeps the ASMC's steady error on the
// paper's circle within 5 mm of the exact sensors' (issue 11).
#include <cmath>
#include <limits>
#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

#include "run_ok.hpp"
#include "wmr/tools/batch.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/scenario.hpp"
#include "wmr/tools/sensors.hpp"

using namespace wmr;

namespace {
constexpr double kNoLimit = std::numeric_limits<double>::infinity();
}
using tools::SensorConfig;
using tools::SensorModel;

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

/// A measurement that differs at every step (pose k, 2k, 3k ...).
Measurement<double> exact(std::int64_t k) {
  Measurement<double> m;
  const double x = static_cast<double>(k);
  m.pose << 0.001 * x, -0.002 * x, 0.0005 * x;
  m.pose_rate << 1, -2, 0.5;
  m.wheel_rates << 3 + 0.001 * x, 2.5;
  return m;
}

std::vector<Measurement<double>> run(const SensorConfig& c, int n) {
  SensorModel<double> s(c);
  std::vector<Measurement<double>> out;
  for (int k = 0; k < n; ++k) {
    Measurement<double> m = exact(k);
    s(k, m);
    out.push_back(m);
  }
  return out;
}

bool same(const std::vector<Measurement<double>>& a, const std::vector<Measurement<double>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(a[i].pose.data(), b[i].pose.data(), sizeof(double) * 3) != 0 ||
        std::memcmp(a[i].pose_rate.data(), b[i].pose_rate.data(), sizeof(double) * 3) != 0 ||
        std::memcmp(a[i].wheel_rates.data(), b[i].wheel_rates.data(), sizeof(double) * 2) != 0)
      return false;
  return true;
}

double steady_error(const Scenario& s) { return run_ok(s).metrics.steady_error; }

}  // namespace

TEST_CASE("sensors: the defaults are the exact sensors, and the options set the model") {
  const Scenario d;
  CHECK(tools::sensor_config(d).exact());
  Scenario s;
  for (const char* name : {"pose-noise", "rate-noise", "encoder-counts", "delay"}) {
    Scenario t;
    const options::Option& o = *options::find(name);
    o.set(t, options::parse(o, {"1"}).value());
    INFO(name);
    CHECK(!tools::sensor_config(t).exact());
  }
  const options::Option& pr = *options::find("pose-rate");
  pr.set(s, options::parse(pr, {"estimated"}).value());
  CHECK(s.pose_rate == PoseRateSource::Estimated);
  CHECK(!tools::sensor_config(s).exact());
  // The seed, the period and the bandwidth alone change no sensor.
  Scenario t;
  t.noise_seed = 99;
  t.dt = 2e-3;
  t.pose_rate_estimator.bandwidth = 40;
  CHECK(tools::sensor_config(t).exact());
  CHECK(options::default_text(*options::find("pose-noise")) == "0 0");
  CHECK(options::default_text(*options::find("pose-rate")) == "measured");
  CHECK(options::default_text(*options::find("dt")) == "0.001");
  CHECK(options::default_text(*options::find("noise-seed")) == "1");
}

TEST_CASE("sensors: validate cross-checks the period, the duration and the bandwidth") {
  Scenario s;
  s.dt = 0.05;
  s.duration = 0.02;
  CHECK(options::validate(s).message().find("shorter than one control step") != std::string::npos);
  s = Scenario{};
  s.pose_rate = PoseRateSource::Estimated;
  s.dt = 0.01;
  s.pose_rate_estimator.bandwidth = 200;  // omega dt = 2
  CHECK(options::validate(s).message().find("--pose-rate-bandwidth times --dt") != std::string::npos);
  s.pose_rate = PoseRateSource::Measured;  // no estimator: nothing to check
  CHECK(options::validate(s).ok());
  CHECK(options::parse(*options::find("dt"), {"0.1"}).error().message().find("0.05], got 0.1") != std::string::npos);
  CHECK(options::parse(*options::find("delay"), {"1001"}).error().message().find("0 to 1000") != std::string::npos);
}

TEST_CASE("sensors: the same noise seed gives the same noise, another seed another") {
  SensorConfig c;
  c.pose_sigma[0] = 1e-3;
  c.pose_sigma[1] = 2e-3;
  c.rate_sigma[0] = 0.01;
  c.rate_sigma[1] = 0.02;
  c.seed = 5;
  const auto a = run(c, 500), b = run(c, 500);
  CHECK(same(a, b));
  c.seed = 6;
  CHECK(!same(a, run(c, 500)));
  // Draw k is a function of (seed, k) alone: the pose noise does not move when
  // the rate noise is off, nor when other sensors are on.
  SensorConfig p;
  p.pose_sigma[0] = 1e-3;
  p.pose_sigma[1] = 2e-3;
  p.seed = 5;
  p.encoder_counts = 4096;
  const auto q = run(p, 500);
  for (std::size_t k = 0; k < q.size(); ++k)
    REQUIRE(std::memcmp(q[k].pose.data(), a[k].pose.data(), sizeof(double) * 3) == 0);
  // A model applied from step 100 on gives the draws of steps 100.. (counter-based).
  SensorModel<double> late(c);
  SensorModel<double> early(c);
  for (int k = 0; k < 100; ++k) {
    Measurement<double> m = exact(k);
    early(k, m);
  }
  for (int k = 100; k < 110; ++k) {
    Measurement<double> m1 = exact(k), m2 = exact(k);
    early(k, m1);
    late(k, m2);
    REQUIRE(std::memcmp(m1.pose.data(), m2.pose.data(), sizeof(double) * 3) == 0);
  }
}

TEST_CASE("sensors: pose and rate noise have the asked mean and standard deviation, independently") {
  SensorConfig c;
  c.pose_sigma[0] = 1e-3;   // m
  c.pose_sigma[1] = 3e-3;   // rad
  c.rate_sigma[0] = 0.05;   // m/s
  c.rate_sigma[1] = 0.002;  // rad/s
  c.seed = 12345;
  const int n = 40000;
  SensorModel<double> s(c);
  double sum[6] = {}, sq[6] = {}, xy = 0;
  for (int k = 0; k < n; ++k) {
    Measurement<double> m = exact(k);
    const Measurement<double> e = m;
    s(k, m);
    const double d[6] = {m.pose[0] - e.pose[0],           m.pose[1] - e.pose[1],
                         m.pose[2] - e.pose[2],           m.pose_rate[0] - e.pose_rate[0],
                         m.pose_rate[1] - e.pose_rate[1], m.pose_rate[2] - e.pose_rate[2]};
    for (int i = 0; i < 6; ++i) {
      sum[i] += d[i];
      sq[i] += d[i] * d[i];
    }
    xy += d[0] * d[1];
    REQUIRE(m.wheel_rates == e.wheel_rates);  // untouched without encoders
  }
  const double sigma[6] = {1e-3, 1e-3, 3e-3, 0.05, 0.05, 0.002};
  for (int i = 0; i < 6; ++i) {
    const double mean = sum[i] / n, sd = std::sqrt(sq[i] / n - mean * mean);
    INFO("channel " << i << ": mean " << mean << ", sd " << sd);
    CHECK(std::fabs(mean) < 4 * sigma[i] / std::sqrt(double(n)));
    CHECK(sd == Approx(sigma[i]).epsilon(0.02));
  }
  CHECK(std::fabs(xy / n) < 0.03 * 1e-6);  // x and y noise uncorrelated
}

TEST_CASE("sensors: with the estimated pose rate the rate noise is not applied, the estimator's rate is") {
  SensorConfig c;
  c.rate_sigma[0] = 1;
  c.pose_rate = PoseRateSource::EstimatedPoseOnly;
  SensorModel<double> s(c);
  Measurement<double> m;
  for (int k = 0; k < 2000; ++k) {
    m = exact(k);
    s(k, m);
  }
  // pose = k * (0.001, -0.002, 0.0005) per ms: rate (1, -2, 0.5), followed exactly (a ramp).
  CHECK(m.pose_rate[0] == Approx(1).margin(1e-9));
  CHECK(m.pose_rate[1] == Approx(-2).margin(1e-9));
  CHECK(m.pose_rate[2] == Approx(0.5).margin(1e-9));
}

TEST_CASE("sensors: a delay of N control periods is an exact shift by N steps") {
  for (int d : {1, 3, 17, tools::kMaxDelay}) {
    SensorConfig c;
    c.delay = d;
    const auto out = run(c, d + 200);
    for (int k = 0; k < d + 200; ++k) {
      const Measurement<double> want = exact(k >= d ? k - d : 0);
      INFO("delay " << d << " step " << k);
      REQUIRE(out[static_cast<std::size_t>(k)].pose == want.pose);
      REQUIRE(out[static_cast<std::size_t>(k)].pose_rate == want.pose_rate);
      REQUIRE(out[static_cast<std::size_t>(k)].wheel_rates == want.wheel_rates);
    }
  }
  // Noise is drawn at the step it is sensed, then delayed with the measurement.
  SensorConfig n;
  n.pose_sigma[0] = 1e-3;
  const auto undelayed = run(n, 300);
  n.delay = 7;
  const auto delayed = run(n, 300);
  for (std::size_t k = 7; k < 300; ++k) REQUIRE(delayed[k].pose == undelayed[k - 7].pose);
}

TEST_CASE("sensors: encoders quantise the wheel angle to whole counts") {
  for (long long counts : {64LL, 1024LL, 4096LL}) {
    SensorConfig c;
    c.encoder_counts = counts;
    SensorModel<double> s(c);
    const double q = kTwoPi / (static_cast<double>(counts) * c.dt);  // the rate quantum
    double angle = 0, sensed = 0;
    const double w = 7.3;  // rad/s, constant
    for (int k = 0; k < 5000; ++k) {
      Measurement<double> m;
      m.wheel_rates << w, -w / 3;
      s(k, m);
      if (k > 0) angle += w * c.dt;
      for (int i = 0; i < 2; ++i) {
        const double n = m.wheel_rates[i] / q;
        INFO("counts " << counts << " step " << k << " rate " << m.wheel_rates[i]);
        REQUIRE(std::fabs(n - std::round(n)) < 1e-9);  // whole counts per period
      }
      sensed += m.wheel_rates[0] * c.dt;
      // The summed counts are the angle, within one count.
      REQUIRE(std::fabs(sensed - angle) <= kTwoPi / static_cast<double>(counts) + 1e-9);
    }
    // Over the 4999 periods, the mean sensed rate is the true one within one count.
    CHECK(std::fabs(sensed / (4999 * c.dt) - w) <= q / 4999 + 1e-9);
  }
}

TEST_CASE("sensors: wmr_batch's noisy runs do not depend on the number of threads") {
  batch::Plan p;
  p.base.duration = 0.5;
  p.base.tau_max = kNoLimit;  // the paper's: a torque held at its limit in 0.5 s would hide the noise
  REQUIRE(p.set("noise-seed", "1..3").ok());
  REQUIRE(p.set("pose-noise", "0.001").ok());
  REQUIRE(p.set("pose-rate", "estimated,pose-only").ok());
  REQUIRE(p.set("delay", "0,2").ok());
  batch::RunOptions one, three;
  one.jobs = 1;
  three.jobs = 3;
  const auto a = batch::run(p, 0, p.size(), one), b = batch::run(p, 0, p.size(), three);
  REQUIRE(a.size() == 12u);
  REQUIRE(b.size() == a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(std::memcmp(&a[i].result.metrics.rms_error, &b[i].result.metrics.rms_error, sizeof(double)) == 0);
    CHECK(a[i].result.max_weight_norm == b[i].result.max_weight_norm);
  }
  CHECK(a[0].result.metrics.rms_error != a[1].result.metrics.rms_error);  // another noise seed, another run
}

TEST_CASE("sensors: the weights' seed and the noise seed are independent") {
  Scenario s;
  s.duration = 1;
  s.tau_max = kNoLimit;  // the paper's: a torque held at its limit in 1 s would hide the noise
  s.sensors.pose_sigma[0] = s.sensors.pose_sigma[1] = 1e-3;
  const double base = run_ok(s).metrics.rms_error;
  Scenario t = s;
  t.noise_seed = 2;
  CHECK(run_ok(t).metrics.rms_error != base);
  // The weights' seed is not the sensors': the sensors of --seed 77 are --seed 1's.
  Scenario u = s;
  u.seed = 77;
  CHECK(tools::sensor_config(u).seed == tools::sensor_config(s).seed);
}

TEST_CASE("sensors: 1 mm / 1 mrad pose noise with the estimated rate keeps the circle's steady error within 5 mm") {
  Scenario s;  // the paper's circle, 40 s, the paper's unlimited torque (--preset paper)
  s.tau_max = kNoLimit;
  const double exact_sensors = steady_error(s);
  s.sensors.pose_sigma[0] = 1e-3;
  s.sensors.pose_sigma[1] = 1e-3;
  s.pose_rate = PoseRateSource::Estimated;
  const double noisy = steady_error(s);
  INFO("steady error: exact sensors " << exact_sensors << " m, 1 mm / 1 mrad + estimated rate " << noisy << " m");
  CHECK(std::isfinite(noisy));
  CHECK(std::fabs(noisy - exact_sensors) < 0.005);
  // The estimator from the pose alone lags the circle's centripetal
  // acceleration (2 a / omega = 15 mm/s at 25 rad/s): measurably worse.
  s.pose_rate = PoseRateSource::EstimatedPoseOnly;
  CHECK(steady_error(s) > noisy + 0.005);
}
