// The Kanayama backstepping baseline: the hitch-point reference puts P on D,
// the feed-forward is the derivative of the wheel-rate command, tracking under
// the paper's slip and tau_d from the paper's start and with the target
// behind, anti-windup, the interface (noexcept, NaN input, configuration
// errors, reset).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "sim_helpers.hpp"

using namespace wmr_test;

namespace {

using Bs = Backstepping<double>;
constexpr double kPi = 3.14159265358979323846;

Trajectory<double> path(int i) {
  return i == 0 ? Trajectory<double>::line()
                : (i == 1 ? Trajectory<double>::circle() : Trajectory<double>::figure_eight());
}
const char* path_name(int i) { return i == 0 ? "line" : (i == 1 ? "circle" : "figure8"); }

/// M at the origin, heading away from p_D(0) turned by offset_deg (0: the
/// target straight behind, +-90: abeam).
StateVector<double> target_behind(const Trajectory<double>& t, double offset_deg) {
  StateVector<double> x0 = StateVector<double>::Zero();
  const Vector2<double> p = t(0.0).p;
  x0[state::kTheta] = std::atan2(p.y(), p.x()) + kPi + offset_deg * kPi / 180.0;
  return x0;
}

}  // namespace

TEST_CASE("backstepping implements the controller interface, step and reset are noexcept", "[backstepping]") {
  STATIC_REQUIRE(check_controller<Bs, double>());
  STATIC_REQUIRE(check_controller<Backstepping<float>, float>());
  STATIC_REQUIRE(!Bs::kEstimatesF);
  const BacksteppingConfig<double> cfg = paper_backstepping();
  Bs c(cfg);
  Measurement<double> m;
  ControlOutput<double> out;
  const auto ref = Trajectory<double>::line()(0.0);
  STATIC_REQUIRE(noexcept(c.step(m, ref, out)));
  STATIC_REQUIRE(noexcept(c.reset()));
  STATIC_REQUIRE(noexcept(c.init(cfg)));
  STATIC_REQUIRE(noexcept(cfg.check()));
  CHECK(c.weight_norm() == 0);
  CHECK(c.init_status() == ConfigError::None);
  CHECK(c.config().tracking.C == paper::kC);
  CHECK(c.config().tracking.Lambda == Vector2<double>(2, 2));
}

TEST_CASE("backstepping: without slip or tau_d P lands on D, the reference heading lags the circle's by asin(C/R)",
          "[backstepping]") {
  // Measured steady |e| (mean over 15-20 s): 2e-13 / 3e-14 / 2e-6 m on line /
  // circle / figure8 (Mhat = M), 8e-5 m on the figure8 with Mhat = 0.8 M. A
  // reference that keeps M at p_D - C t(atan2 p_D') leaves P 29 mm off D on
  // the circle, 89 mm on the figure8 (measured with a modified copy).
  for (int i = 0; i < 3; ++i) {
    INFO(path_name(i));
    ClosedLoop<double, Bs> loop(paper_plant(false, false), Bs(paper_backstepping(1.0)), path(i));
    const TrackingMetrics m = run(loop, 20.0);
    CHECK(m.steady_error < 1e-5);
    if (i == 1) {
      const Vector2<double> pd = path(i)(loop.time()).pd;
      const double lag = std::remainder(std::atan2(pd.y(), pd.x()) - loop.controller().reference_heading(), 2 * kPi);
      CHECK(lag == Approx(std::asin(paper::kC / 3.0)).margin(1e-6));
    }
  }
  ClosedLoop<double, Bs> loop(paper_plant(false, false), Bs(paper_backstepping()), path(2));
  CHECK(run(loop, 20.0).steady_error < 5e-4);
}

TEST_CASE("backstepping: the feed-forward is the time derivative of the wheel-rate command", "[backstepping]") {
  // Finite differences of v_d against the mean of v_d' at both ends of each step
  // (figure8 after 2 s, with and without slip): measured worst 2.5e-4 rad/s^2
  // against |v_d'| up to 3.2 rad/s^2.
  for (bool slip : {false, true}) {
    INFO("slip " << slip);
    ClosedLoop<double, Bs> loop(paper_plant(slip, slip), Bs(paper_backstepping()), Trajectory<double>::figure_eight());
    Vector2<double> v_prev = Vector2<double>::Zero(), a_prev = Vector2<double>::Zero();
    double worst = 0, scale = 0;
    for (int k = 0; k < 20000; ++k) {
      loop.step();
      const Vector2<double> v = loop.controller().wheel_rate_command(),
                            a = loop.controller().wheel_acceleration_command();
      if (k > 2000) {
        worst = std::max(worst, ((v - v_prev) / 1e-3 - 0.5 * (a + a_prev)).norm());
        scale = std::max(scale, a.norm());
      }
      v_prev = v;
      a_prev = a;
    }
    INFO("worst " << worst << " scale " << scale);
    CHECK(scale > 1.0);
    CHECK(worst < 2e-3);
  }
}

TEST_CASE("paper setup (slip + tau_d): backstepping tracks line, circle and figure8 from the paper's start",
          "[backstepping]") {
  // Measured (40 s, mean |e| over the last 5 s): 5.3 / 7.2 / 15.4 mm; settled
  // (|e| < 0.2 m) at 1.3 / 1.4 / 1.3 s; max |e| after 5 s 72 / 70 / 82 mm (the
  // slip patch); max |tau| 658 / 385 / 244 N m in the first instant, 4.0 / 7.7 /
  // 4.4 N m after 1 s. With K_i = 0 the steady error is 42 / 42 / 39 mm.
  const double bound[] = {0.009, 0.012, 0.025};
  for (int i = 0; i < 3; ++i) {
    INFO(path_name(i));
    ClosedLoop<double, Bs> loop(paper_plant(), Bs(paper_backstepping()), path(i));
    const TrackingMetrics m = run(loop, 40.0);
    INFO("steady " << m.steady_error << " settle " << m.settle_time << " max after 5 s " << m.max_error_after);
    REQUIRE(loop.state_finite());
    CHECK(m.steady_error < bound[i]);
    CHECK(m.settle_time < 2.5);
    CHECK(m.max_error_after < 0.12);
    CHECK(m.max_torque_after < 12.0);

    BacksteppingConfig<double> no_i = paper_backstepping();
    no_i.K_i.setZero();
    ClosedLoop<double, Bs> p(paper_plant(), Bs(no_i), path(i));
    const double e_p = run(p, 40.0).steady_error;
    INFO("K_i = 0: " << e_p);
    CHECK(e_p > 2 * m.steady_error);
    CHECK(e_p > 0.03);
  }
}

TEST_CASE("backstepping converges with the target behind or abeam: no singularity, finite, settled", "[backstepping]") {
  // 20 s runs from M at the origin heading away from p_D(0) (offset 0, +-45 deg)
  // or with p_D(0) abeam (+-90 deg: zeta1 = 0, where h is singular). Measured:
  // settled at 0.8-1.6 s, steady |e| (15-20 s) 9.1 / 9.4 / 9.8 mm on line /
  // circle / figure8 whatever the start, max |tau| up to 1107 N m (first
  // instant), <= 7.4 N m after 1 s.
  for (int i = 0; i < 3; ++i) {
    for (double offset : {0.0, 45.0, -45.0, 90.0, -90.0}) {
      INFO(path_name(i) << " offset " << offset);
      ClosedLoop<double, Bs> loop(paper_plant(), Bs(paper_backstepping()), path(i));
      loop.reset(target_behind(path(i), offset));
      MetricsAccumulator acc(1e-3, 20.0);
      long singular = 0, degraded = 0;
      for (int k = 0; k < 20000; ++k) {
        const auto& r = loop.step();
        if (k == 0 && std::fabs(offset) < 50) CHECK(loop.truth().tracking().zeta[0] < -1.5);
        if (k == 0 && std::fabs(offset) > 50) CHECK(std::fabs(loop.truth().tracking().zeta[0]) < 1e-9);
        acc.add(r.t, r.e, r.control.tau);
        singular += r.control.status.has(Fault::SingularH);
        degraded += r.control.status.degraded();
      }
      const TrackingMetrics m = acc.result();
      INFO("steady " << m.steady_error << " settle " << m.settle_time << " max tau " << m.max_torque);
      REQUIRE(loop.state_finite());
      CHECK(singular == 0);
      CHECK(degraded == 0);
      CHECK(m.settle_time < 3.0);
      CHECK(m.steady_error < 0.015);
      CHECK(m.max_torque < 2000.0);
      CHECK(m.max_torque_after < 12.0);
    }
  }
}

TEST_CASE("backstepping anti-windup: no integration while torque-limited, bounded integrator, recovery",
          "[backstepping]") {
  // tau_max = 4.5 N m on the line (tau_d alone is up to 4 N m): limited on 9704
  // steps, for ~10 s; |iota| peaks at 0.19 rad; settled at 9.9 s, steady |e|
  // 5.3 mm as without a limit. A plain integrator of the same e_v (no
  // anti-windup) reaches 805 rad.
  BacksteppingConfig<double> cfg = paper_backstepping();
  cfg.tau_max = 4.5;
  ClosedLoop<double, Bs> loop(paper_plant(), Bs(cfg), Trajectory<double>::line());
  MetricsAccumulator acc(1e-3, 40.0);
  long limited = 0, moved_while_limited = 0;
  double peak = 0, naive = 0;
  Vector2<double> shadow = Vector2<double>::Zero();
  for (int k = 0; k < 40000; ++k) {
    const Vector2<double> before = loop.controller().integral();
    const auto& r = loop.step();
    acc.add(r.t, r.e, r.control.tau);
    CHECK_FALSE(r.control.tau.cwiseAbs().maxCoeff() > 4.5);
    if (r.control.status.has(Fault::TorqueLimited)) {
      ++limited;
      moved_while_limited += !(loop.controller().integral() == before);
    }
    const Vector2<double> v(r.x[state::kPhidotR], r.x[state::kPhidotL]);
    shadow += 1e-3 * (loop.controller().wheel_rate_command() - v);
    naive = std::max(naive, shadow.cwiseAbs().maxCoeff());
    peak = std::max(peak, loop.controller().integral().cwiseAbs().maxCoeff());
  }
  const TrackingMetrics m = acc.result();
  INFO("limited " << limited << " peak " << peak << " naive " << naive << " settle " << m.settle_time);
  REQUIRE(loop.state_finite());
  CHECK(limited > 5000);
  CHECK(moved_while_limited == 0);
  CHECK(peak < 0.3);
  CHECK(naive > 100.0);
  CHECK(m.settle_time < 13.0);
  CHECK(m.steady_error < 0.009);
}

TEST_CASE("backstepping: the integrator is clamped at integral_max", "[backstepping]") {
  BacksteppingConfig<double> cfg = paper_backstepping();
  cfg.integral_max = 0.05;
  ClosedLoop<double, Bs> loop(paper_plant(), Bs(cfg), Trajectory<double>::line());
  double peak = 0;
  for (int k = 0; k < 3000; ++k) {
    loop.step();
    peak = std::max(peak, loop.controller().integral().cwiseAbs().maxCoeff());
  }
  CHECK(peak == 0.05);
}

TEST_CASE("backstepping holds its torque, integrator and reference heading on a non-finite input", "[backstepping]") {
  Bs c(paper_backstepping());
  Measurement<double> m;
  ControlOutput<double> out;
  const auto traj = Trajectory<double>::circle();
  c.step(m, traj(0.0), out);
  c.step(m, traj(0.001), out);
  const ControlVector<double> good = out.tau;
  const Vector2<double> iota = c.integral();
  const double th_r = c.reference_heading();
  CHECK(good.allFinite());
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    m.wheel_rates[0] = bad;
    const StepStatus st = c.step(m, traj(0.002), out);
    CHECK(st.has(Fault::NonFiniteInput));
    CHECK(st.degraded());
    CHECK(out.tau == good);
    CHECK(c.integral() == iota);
    CHECK(c.reference_heading() == th_r);
  }
  m.wheel_rates[0] = 0;
  TrajectoryPoint<double> ref = traj(0.002);
  ref.p[1] = std::nan("");
  CHECK(c.step(m, ref, out).has(Fault::NonFiniteInput));
  CHECK(out.tau == good);
  // A reference at rest (|p_D'| = 0): no division by zero, the heading starts at the robot's.
  Bs d(paper_backstepping());
  m.pose << 0, 0, 0.3;
  const TrajectoryPoint<double> rest{Vector2<double>(2, 1), Vector2<double>::Zero(), Vector2<double>::Zero()};
  CHECK(d.step(m, rest, out).ok());
  CHECK(out.tau.allFinite());
  CHECK(d.reference_heading() == 0.3);
}

TEST_CASE("BacksteppingConfig::check and init report each configuration error", "[backstepping][config]") {
  const BacksteppingConfig<double> good = paper_backstepping();
  CHECK(good.check() == ConfigError::None);
  CHECK(BacksteppingConfig<double>::from_robot(turtlebot3()).check() == ConfigError::None);
  CHECK(Bs().init_status() == ConfigError::NotInitialised);
  auto expect = [](const BacksteppingConfig<double>& c, ConfigError e) {
    INFO(to_string(e));
    CHECK(c.check() == e);
    Bs f;
    CHECK(f.init(c) == e);
    CHECK(Bs(c).init_status() == e);
    // Reported, not refused: steps still give a finite torque.
    Measurement<double> m;
    ControlOutput<double> out;
    for (int k = 0; k < 3; ++k) {
      f.step(m, Trajectory<double>::line()(0.001 * k), out);
      CHECK(out.tau.allFinite());
    }
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  BacksteppingConfig<double> c = good;
  c.tracking.b = 0;
  expect(c, ConfigError::NonPositiveLength);
  c = good;
  c.tracking.C = 0;
  expect(c, ConfigError::LookaheadBelowFloor);
  c = good;
  c.k_y = nan;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.K_i[1] = inf;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.dt = nan;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.integral_max = inf;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.tau_max = nan;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.dt = -1e-3;
  expect(c, ConfigError::NonPositiveDt);
  for (int which = 0; which < 4; ++which) {
    c = good;
    (which == 0 ? c.k_x : which == 1 ? c.k_y : which == 2 ? c.k_theta : c.K_p[0]) = 0;
    expect(c, ConfigError::NonPositiveGain);
  }
  c = good;
  c.K_i[0] = -1;
  expect(c, ConfigError::NegativeGain);
  c = good;
  c.tau_max = -5;
  expect(c, ConfigError::NonPositiveBound);
  c = good;
  c.integral_max = 0;
  expect(c, ConfigError::NonPositiveBound);
  c = good;
  c.M_hat.setZero();
  expect(c, ConfigError::SingularMhat);
  c = good;
  c.K_i.setZero();  // a P wheel loop is valid
  expect(c, ConfigError::None);
}

TEST_CASE("backstepping reset() restarts integrator and reference heading: a rerun is byte-identical",
          "[backstepping]") {
  ClosedLoop<double, Bs> loop(paper_plant(), Bs(paper_backstepping()), Trajectory<double>::circle());
  std::vector<double> first, second;
  for (int k = 0; k < 3000; ++k) {
    const auto& r = loop.step();
    first.insert(first.end(), {r.control.tau[0], r.control.tau[1], r.e[0], r.e[1]});
  }
  CHECK(loop.controller().integral() != Vector2<double>::Zero());
  loop.reset();
  CHECK(loop.controller().integral() == Vector2<double>::Zero());
  for (int k = 0; k < 3000; ++k) {
    const auto& r = loop.step();
    second.insert(second.end(), {r.control.tau[0], r.control.tau[1], r.e[0], r.e[1]});
  }
  REQUIRE(first.size() == second.size());
  CHECK(std::memcmp(first.data(), second.data(), first.size() * sizeof(double)) == 0);
}

TEST_CASE("backstepping: the any-start supervisor acts only under a torque limit, with the target behind",
          "[backstepping]") {
  // Without a limit Kanayama's law reaches any start (the test above) and the supervisor stays out;
  // with one it drives from outside the law's domain (docs/MODEL.md 9.5a), the integrator frozen.
  BacksteppingConfig<double> cfg = paper_backstepping();
  for (const double tau_max : {std::numeric_limits<double>::infinity(), 5.0}) {
    cfg.tau_max = tau_max;
    ClosedLoop<double, Bs> loop(paper_plant(), Bs(cfg), path(0));
    loop.reset(target_behind(path(0), 0.0));
    long recovering = 0, integrating_while_recovering = 0;
    Vector2<double> iota = loop.controller().integral();
    for (int k = 0; k < 3000; ++k) {
      const auto& r = loop.step();
      const bool rec = r.control.status.has(Fault::Recovering);
      recovering += rec;
      if (rec && loop.controller().integral() != iota) ++integrating_while_recovering;
      iota = loop.controller().integral();
    }
    INFO("tau_max " << tau_max << ": " << recovering << " steps recovering");
    if (std::isinf(tau_max)) {
      CHECK(recovering == 0);
    } else {
      CHECK(recovering > 100);
      CHECK(integrating_while_recovering == 0);
    }
  }
}
