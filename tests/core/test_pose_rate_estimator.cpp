// PoseRateEstimator (include/wmr/pose_rate_estimator.hpp): it follows a
// smooth trajectory's rate within its designed lag, it takes 1 mm / 1 mrad
// pose noise down by the designed factor (hundreds of times below a raw
// difference), its step and acceleration responses are the designed ones,
// the heading wraps without a spike, reset() reruns bit for bit, and init()
// refuses bad configs.
#include <cmath>
#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

#include "wmr/pose_rate_estimator.hpp"
#include "wmr/random.hpp"

using namespace wmr;

namespace {

using Est = PoseRateEstimator<double>;
using Cfg = PoseRateEstimatorConfig<double>;
constexpr double kPi = 3.14159265358979323846;

Est make(double bandwidth = 25, bool encoders = false, double dt = 1e-3) {
  Cfg c;
  c.dt = dt;
  c.bandwidth = bandwidth;
  c.use_encoders = encoders;
  Est e;
  REQUIRE(e.init(c) == ConfigError::None);
  return e;
}

/// A unicycle (no slip unless `slip` is added to x', y'): forward speed and
/// yaw rate, integrated finely; wheel rates for r = 0.15, b = 0.3.
struct Unicycle {
  double x = 0, y = 0, th = 0, t = 0;
  double slip_x = 0, slip_y = 0;
  static double v(double t) { return 0.5 + 0.2 * std::sin(t); }
  static double w(double t) { return 0.3 * std::cos(0.7 * t); }
  Measurement<double> measure() const {
    Measurement<double> m;
    m.pose << x, y, th;
    m.pose_rate << v(t) * std::cos(th) + slip_x, v(t) * std::sin(th) + slip_y, w(t);
    m.wheel_rates << (v(t) + 0.3 * w(t)) / 0.15, (v(t) - 0.3 * w(t)) / 0.15;
    return m;
  }
  void advance(double dt) {
    const int n = 50;
    const double h = dt / n;
    for (int i = 0; i < n; ++i) {  // midpoint rule, fine enough for the checks
      const double tm = t + h / 2, thm = th + h / 2 * w(t);
      x += h * (v(tm) * std::cos(thm) + slip_x);
      y += h * (v(tm) * std::sin(thm) + slip_y);
      th += h * w(tm);
      t += h;
    }
  }
};

}  // namespace

TEST_CASE("pose-rate estimator: the designed noise gain and lag time (closed forms)") {
  // sigma_v / sigma ~ sqrt(omega^3 dt / 4), lag ~ 2 / omega, for small omega dt.
  CHECK(Est::rate_noise_gain(25, 1e-3) == Approx(std::sqrt(25.0 * 25 * 25 * 1e-3 / 4)).epsilon(0.02));
  CHECK(Est::lag_time(25, 1e-3) == Approx(2.0 / 25).epsilon(0.02));
  CHECK(Est::rate_noise_gain(50, 1e-3) / Est::rate_noise_gain(25, 1e-3) == Approx(std::pow(2.0, 1.5)).epsilon(0.03));
  CHECK(Est::lag_time(50, 1e-3) / Est::lag_time(25, 1e-3) == Approx(0.5).epsilon(0.03));
  const Est e = make(25);
  const double rho = std::exp(-25 * 1e-3);
  CHECK(e.g() == Approx(1 - rho * rho));
  CHECK(e.h() == Approx((1 - rho) * (1 - rho)));
}

TEST_CASE("pose-rate estimator: on a smooth trajectory the rate converges within the designed lag") {
  for (bool encoders : {false, true}) {
    INFO((encoders ? "with encoders" : "pose only"));
    Est e = make(25, encoders);
    Unicycle u;
    double worst = 0;
    for (int k = 0; k < 20000; ++k) {
      const Measurement<double> m = u.measure();
      const Vector3<double> r = e.step(m);
      if (u.t > 1.0) worst = std::max(worst, (r - m.pose_rate).cwiseAbs().maxCoeff());
      u.advance(1e-3);
    }
    // Without encoders: the lag of the rate's own change. |a| <= |v'| + |v w|
    // = 0.2 + 0.7 * 0.3, so the bias is below lag_time * 0.41 = 33 mm/s.
    // With the encoders the rate is the encoders': only the integration error.
    if (encoders) {
      CHECK(worst < 1e-5);
    } else {
      CHECK(worst < Est::lag_time(25, 1e-3) * 0.41 * 1.05);
      CHECK(worst > 0.005);  // and it is a lag, not zero
    }
  }
}

TEST_CASE("pose-rate estimator: with the encoders a constant slip velocity is found from the pose") {
  Est e = make(25, true);
  Unicycle u;
  u.slip_x = 0.05;
  u.slip_y = -0.03;  // the encoders do not see it
  Vector3<double> r;
  Measurement<double> m;
  for (int k = 0; k < 3000; ++k) {
    m = u.measure();
    r = e.step(m);
    u.advance(1e-3);
  }
  CHECK(std::fabs(r[0] - m.pose_rate[0]) < 1e-4);
  CHECK(std::fabs(r[1] - m.pose_rate[1]) < 1e-4);
  CHECK(std::fabs(r[2] - m.pose_rate[2]) < 1e-5);
}

TEST_CASE("pose-rate estimator: 1 mm / 1 mrad pose noise, measured noise reduction against raw differencing") {
  for (double bw : {25.0, 50.0}) {
    Est e = make(bw);
    SplitMix64 g(2024);
    Measurement<double> m;
    const double sx = 1e-3, sth = 1e-3;
    double prev[3] = {0, 0, 0};
    double sum_est[3] = {}, sq_est[3] = {}, sq_raw[3] = {};
    int n = 0;
    for (int k = 0; k < 60000; ++k) {
      double z[4];
      standard_normal_pair(g, z[0], z[1]);
      standard_normal_pair(g, z[2], z[3]);
      m.pose << 1.0 + sx * z[0], -2.0 + sx * z[1], 0.5 + sth * z[2];
      const Vector3<double> r = e.step(m);
      if (k > 2000) {
        for (int i = 0; i < 3; ++i) {
          sum_est[i] += r[i];
          sq_est[i] += r[i] * r[i];
          const double raw = (m.pose[i] - prev[i]) / 1e-3;
          sq_raw[i] += raw * raw;
        }
        ++n;
      }
      for (int i = 0; i < 3; ++i) prev[i] = m.pose[i];
    }
    const double designed = Est::rate_noise_gain(bw, 1e-3) * 1e-3;
    for (int i = 0; i < 3; ++i) {
      const double mean = sum_est[i] / n, sd = std::sqrt(sq_est[i] / n - mean * mean);
      const double raw_sd = std::sqrt(sq_raw[i] / n);
      INFO("bandwidth " << bw << " coordinate " << i << ": estimate sd " << sd << ", raw sd " << raw_sd);
      CHECK(raw_sd == Approx(std::sqrt(2.0)).epsilon(0.02));  // 1.4 m/s from 1 mm at 1 kHz
      CHECK(sd == Approx(designed).epsilon(0.15));            // 2.0 mm/s at 25 rad/s, 5.6 at 50
      CHECK(raw_sd / sd > (bw == 25.0 ? 600 : 200));          // the measured reduction: ~715 and ~250
    }
  }
}

TEST_CASE("pose-rate estimator: ramp and acceleration responses are the designed ones") {
  const double w = 25, dt = 1e-3, v0 = 0.8;
  Est e = make(w);
  Measurement<double> m;
  std::vector<double> rate;
  for (int k = 0; k < 2000; ++k) {  // at rest, then x = v0 t from t = 0 (k = 0 is the first sample)
    m.pose << v0 * k * dt, 0, 0;
    rate.push_back(e.step(m)[0] / v0);
  }
  // The rate's step response 1 - (1 + w t) exp(-w t), sampled: within 2 %.
  for (double wt : {1.0, 2.0, 4.0, 8.0}) {
    const int k = static_cast<int>(std::lround(wt / (w * dt)));
    INFO("omega t = " << wt);
    CHECK(rate[static_cast<std::size_t>(k)] == Approx(1 - (1 + wt) * std::exp(-wt)).margin(0.02));
  }
  CHECK(std::fabs(rate.back() - 1) < 1e-9);  // a ramp is followed exactly (type 2)

  // A constant acceleration: the rate lags by lag_time * a (~2 a / omega).
  for (double bw : {25.0, 50.0}) {
    Est f = make(bw);
    const double a = 0.3;
    double bias = 0;
    for (int k = 0; k < 5000; ++k) {
      const double t = k * dt;
      m.pose << 0, 0.5 * a * t * t, 0;
      bias = a * t - f.step(m)[1];
    }
    INFO("bandwidth " << bw);
    CHECK(bias == Approx(Est::lag_time(bw, dt) * a).epsilon(0.01));
    CHECK(bias == Approx(2 * a / bw).epsilon(0.03));
  }
}

TEST_CASE("pose-rate estimator: the heading wraps across +-pi without a spike") {
  Est wrapped = make(25), unwrapped = make(25);
  const double rate = 1.3;  // rad/s, starting just below +pi: crosses the cut many times
  double worst = 0, worst_diff = 0;
  for (int k = 0; k < 20000; ++k) {
    const double th = kPi - 0.2 + rate * k * 1e-3;
    Measurement<double> a, b;
    a.pose << 0, 0, std::remainder(th, 2 * kPi);  // as localisation gives it: in [-pi, pi]
    b.pose << 0, 0, th;
    const double ra = wrapped.step(a)[2], rb = unwrapped.step(b)[2];
    if (k > 1000) worst = std::max(worst, std::fabs(ra - rate));
    worst_diff = std::max(worst_diff, std::fabs(ra - rb));
    CHECK(std::fabs(wrapped.pose()[2]) <= kPi);
  }
  CHECK(worst < 1e-6);
  CHECK(worst_diff < 1e-6);
}

TEST_CASE("pose-rate estimator: reset() reruns bit for bit, and a copy continues identically") {
  Est e = make(30, true);
  auto run = [](Est& est, int n) {
    std::vector<double> out;
    Unicycle u;
    SplitMix64 g(9);
    for (int k = 0; k < n; ++k) {
      Measurement<double> m = u.measure();
      double z0, z1;
      standard_normal_pair(g, z0, z1);
      m.pose[0] += 1e-3 * z0;
      m.pose[2] += 1e-3 * z1;
      const Vector3<double> r = est.step(m);
      out.insert(out.end(), {r[0], r[1], r[2]});
      u.advance(1e-3);
    }
    return out;
  };
  const std::vector<double> a = run(e, 3000);
  e.reset();
  const std::vector<double> b = run(e, 3000);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
  // A copy taken mid-run continues as the original does.
  Est c = e;
  Measurement<double> m;
  for (int k = 0; k < 100; ++k) {
    m.pose << 0.01 * k, std::sin(0.01 * k), 3.1 + 0.002 * k;
    m.wheel_rates << 2, 1;
    const Vector3<double> r1 = e.step(m), r2 = c.step(m);
    REQUIRE(std::memcmp(r1.data(), r2.data(), sizeof(double) * 3) == 0);
  }
}

TEST_CASE("pose-rate estimator: init() refuses bad configs with the first problem, and changes nothing") {
  struct Case {
    void (*edit)(Cfg&);
    ConfigError want;
  };
  const Case cases[] = {
      {[](Cfg& c) { c.dt = 0; }, ConfigError::NonPositiveDt},
      {[](Cfg& c) { c.dt = -1e-3; }, ConfigError::NonPositiveDt},
      {[](Cfg& c) { c.bandwidth = 0; }, ConfigError::BandwidthOutOfRange},
      {[](Cfg& c) { c.bandwidth = -5; }, ConfigError::BandwidthOutOfRange},
      {[](Cfg& c) { c.bandwidth = 1001; }, ConfigError::BandwidthOutOfRange},  // above 1/dt
      {[](Cfg& c) { c.bandwidth = std::nan(""); }, ConfigError::NonFinite},
      {[](Cfg& c) { c.dt = INFINITY; }, ConfigError::NonFinite},
      {[](Cfg& c) {
         c.use_encoders = true;
         c.r = 0;
       },
       ConfigError::NonPositiveLength},
      {[](Cfg& c) {
         c.use_encoders = true;
         c.b = -0.3;
       },
       ConfigError::NonPositiveLength},
  };
  for (const Case& c : cases) {
    Cfg cfg;
    c.edit(cfg);
    CHECK(cfg.check() == c.want);
    Est e;
    CHECK(e.init(cfg) == c.want);
    CHECK(!e.initialised());
    Measurement<double> m;
    m.pose << 1, 2, 3;
    e.step(m);
    m.pose << 2, 3, 4;
    CHECK(e.step(m).isZero());  // never initialised: no rate
  }
  Cfg ok;
  ok.r = 0;  // the wheel geometry only matters with the encoders
  CHECK(ok.check() == ConfigError::None);
  ok.bandwidth = 1000;  // omega dt = 1: the limit itself is allowed
  CHECK(ok.check() == ConfigError::None);
  CHECK(std::string(to_string(ConfigError::BandwidthOutOfRange)).find("bandwidth") != std::string::npos);
}

TEST_CASE("pose-rate estimator: float works as double does, to float precision") {
  PoseRateEstimator<float> f;
  PoseRateEstimatorConfig<float> c;
  REQUIRE(f.init(c) == ConfigError::None);
  Est d = make(25);
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * 1e-3;
    Measurement<double> md;
    md.pose << std::sin(t), 0.3 * t, std::remainder(2.0 * t, 2 * kPi);
    Measurement<float> mf;
    mf.pose = md.pose.cast<float>();
    worst = std::max(worst, (f.step(mf).cast<double>() - d.step(md)).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 2e-3);
}
