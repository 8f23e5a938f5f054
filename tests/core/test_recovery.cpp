// The any-start supervisor (recovery.hpp): silent inside the paper's domain
// (the paper's Examples bit for bit), in charge outside it, and the robot
// back on the path from every bearing of the target.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "sim_helpers.hpp"

using namespace wmr_test;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The plant with M at `x0, y0`, heading `th0`, wheels at rest (the paper's slip and tau_d).
SlippingSimulator<double> plant_at(double x0, double y0, double th0) {
  StateVector<double> x = StateVector<double>::Zero();
  x[state::kX] = x0;
  x[state::kY] = y0;
  x[state::kTheta] = th0;
  return SlippingSimulator<double>(paper_plant(), 1e-3, x);
}

struct Outcome3 {
  bool finite = true;
  bool recovered = false;  ///< Fault::Recovering was set at some step
  TrackingMetrics m;
  Outcome outcome = Outcome::Lost;
};

template <class Controller>
Outcome3 run_from(const Controller& c, const Trajectory<double>& traj, double x0, double y0, double th0,
                  double seconds) {
  ClosedLoop<double, Controller> loop(plant_at(x0, y0, th0), c, traj);
  MetricsAccumulator acc(1e-3, seconds);
  Outcome3 o;
  const long n = static_cast<long>(seconds * 1000 + 0.5);
  for (long k = 0; k < n; ++k) {
    const auto& r = loop.step();
    acc.add(r.t, r.e, r.control.tau);
    o.recovered = o.recovered || r.control.status.has(Fault::Recovering);
    if (!loop.state_finite() || !(r.e.norm() < 1e3)) {
      o.finite = false;
      break;
    }
  }
  o.m = acc.result(!o.finite);
  o.outcome = acc.outcome(!o.finite);
  return o;
}

/// The start that puts the target D(0) at distance rho and bearing beta
/// (relative to the heading th0 = 0) of the robot.
void start_for(const Trajectory<double>& traj, double rho, double beta, double& x0, double& y0) {
  const Vector2<double> d = traj(0.0).p;
  x0 = d[0] - rho * std::cos(beta);
  y0 = d[1] - rho * std::sin(beta);
}

}  // namespace

TEST_CASE("recovery: inside the domain the supervisor never acts: the paper's Examples bit for bit", "[recovery]") {
  AsmcConfig<double> with = paper_asmc();
  AsmcConfig<double> without = paper_asmc();
  without.recovery.enabled = false;
  REQUIRE(with.recovery.enabled);
  for (const Trajectory<double>& traj :
       {Trajectory<double>::line(), Trajectory<double>::circle(), Trajectory<double>::figure_eight()}) {
    ClosedLoop<double, Asmc<double>> a(paper_plant(), Asmc<double>(with), traj);
    ClosedLoop<double, Asmc<double>> b(paper_plant(), Asmc<double>(without), traj);
    bool same = true, recovering = false;
    for (int k = 0; k < 40000 && same; ++k) {
      const auto& ra = a.step();
      const auto& rb = b.step();
      same = ra.control.tau == rb.control.tau && ra.x == rb.x && ra.control.status.flags == rb.control.status.flags;
      recovering = recovering || ra.control.status.has(Fault::Recovering);
    }
    CHECK(same);
    CHECK_FALSE(recovering);
  }
}

TEST_CASE("recovery: from 16 bearings of the target at 1 and 3 m the ASMC settles on line and circle", "[recovery]") {
  // The paper's law alone diverges from some of these (checked below), so the
  // bound is the supervisor's doing.
  int paper_failures = 0;
  for (const Trajectory<double>& traj : {Trajectory<double>::line(), Trajectory<double>::circle()}) {
    for (double rho : {1.0, 3.0}) {
      for (int k = 0; k < 16; ++k) {
        const double beta = -kPi + 2 * kPi * k / 16;
        double x0, y0;
        start_for(traj, rho, beta, x0, y0);
        const Outcome3 o = run_from(Asmc<double>(paper_asmc()), traj, x0, y0, 0.0, 30.0);
        INFO("rho " << rho << " bearing " << beta * 180 / kPi << " deg: steady " << o.m.steady_error
                    << " m, settled at " << o.m.settle_time << " s, peak " << o.m.max_torque << " N m");
        REQUIRE(o.finite);
        CHECK(o.outcome == Outcome::Ok);
        CHECK(o.m.steady_error < 0.12);  // measured at most 0.10 m (the paper's law at 30 s)
        CHECK(o.m.settle_time < 20.0);
        CHECK(o.m.max_torque < 1000.0);
        // Outside the cone the supervisor acted; inside (|beta| <= 45 deg, zeta1 >= 0.6 C) it did not.
        if (std::fabs(beta) > 47 * kPi / 180) CHECK(o.recovered);
        if (std::fabs(beta) < 45 * kPi / 180 && rho * std::cos(beta) > 0.35) CHECK_FALSE(o.recovered);

        AsmcConfig<double> bare = paper_asmc();
        bare.recovery.enabled = false;
        const Outcome3 p = run_from(Asmc<double>(bare), traj, x0, y0, 0.0, 30.0);
        if (!p.finite || p.outcome != Outcome::Ok) ++paper_failures;
      }
    }
  }
  INFO("the paper's law alone fails from " << paper_failures << " of 64 starts");
  CHECK(paper_failures >= 12);  // measured 24 of 64
}

TEST_CASE("recovery: the feedback-linearisation baselines come back from behind too", "[recovery]") {
  const Trajectory<double> traj = Trajectory<double>::circle();
  for (int k = 0; k < 16; ++k) {
    const double beta = -kPi + 2 * kPi * k / 16;
    double x0, y0;
    start_for(traj, 2.0, beta, x0, y0);
    INFO("bearing " << beta * 180 / kPi << " deg");
    const Outcome3 fli = run_from(FeedbackLinearizationIntegral<double>(paper_fli()), traj, x0, y0, 0.0, 30.0);
    REQUIRE(fli.finite);
    CHECK(fli.outcome == Outcome::Ok);
    CHECK(fli.m.steady_error < 0.02);  // integral action: measured about 10 mm
    const Outcome3 fl = run_from(FeedbackLinearization<double>(paper_fl()), traj, x0, y0, 0.0, 30.0);
    REQUIRE(fl.finite);
    CHECK(fl.m.steady_error < 0.25);  // no integral action: the disturbance leaves about 0.15 m
  }
}

TEST_CASE("recovery: the hand-over ramps w from 0 to 1 and no learning happens before it ends", "[recovery]") {
  const Trajectory<double> traj = Trajectory<double>::circle();
  double x0, y0;
  start_for(traj, 2.0, kPi, x0, y0);  // target straight behind
  const AsmcConfig<double> cfg = paper_asmc();
  ClosedLoop<double, Asmc<double>> loop(plant_at(x0, y0, 0.0), Asmc<double>(cfg), traj);
  const double w0 = loop.controller().weight_norm();
  int recovering_steps = 0, last_recovering = -1;
  double weights_at_handover = -1;
  for (int k = 0; k < 20000; ++k) {
    const auto& r = loop.step();
    if (r.control.status.has(Fault::Recovering)) {
      ++recovering_steps;
      last_recovering = k;
      CHECK(loop.controller().weight_norm() == w0);  // frozen while the law is not in charge
    } else if (last_recovering >= 0 && weights_at_handover < 0) {
      weights_at_handover = loop.controller().weight_norm();
    }
  }
  REQUIRE(recovering_steps > 0);
  REQUIRE(last_recovering < 19000);  // the robot was handed back
  CHECK(loop.last().e.norm() < 0.2);
  // The ramp takes ramp_time / dt steps (500 at the defaults), within the recovery's last steps.
  CHECK(recovering_steps >= static_cast<int>(cfg.recovery.ramp_time / cfg.dt) - 1);
}

TEST_CASE("recovery: the turn-toward-target reference turns toward D and drives only when D is ahead", "[recovery]") {
  const TrackingConfig<double> tc = paper_asmc().tracking;
  TrackingState<double> ts;
  TrajectoryPoint<double> ref{Vector2<double>::Zero(), Vector2<double>(1, 0), Vector2<double>::Zero()};  // 1 m/s
  auto reference = [&](double z1, double z2) {
    ts.zeta << z1, z2;
    ts.RT_pD_dot << 1, 0;
    return recovery_wheel_reference(tc, ts, ref);
  };
  // D on the left, behind: turn left (right wheel faster), in place (v_R = -v_L).
  Vector2<double> v = reference(-2, 1);
  CHECK(v[0] > 0);
  CHECK(v[0] == Approx(-v[1]));
  // On the right: turn right.
  v = reference(-2, -1);
  CHECK(v[0] < 0);
  CHECK(v[0] == Approx(-v[1]));
  // Straight ahead and far: drive straight at the speed cap 2 |pD_dot| + Lambda C.
  v = reference(5, 0);
  CHECK(v[0] == Approx(v[1]));
  CHECK(v[0] * tc.r == Approx(2 * 1.0 + tc.Lambda[0] * tc.C));
  // Ahead at exactly C: match D's speed.
  v = reference(tc.C, 0);
  CHECK((v[0] + v[1]) * tc.r / 2 == Approx(1.0));
}

TEST_CASE("recovery: RecoveryConfig::check reports each bad edge", "[recovery][config]") {
  CHECK(RecoveryConfig<double>{}.check() == ConfigError::None);
  auto bad = [](auto edit, ConfigError e) {
    RecoveryConfig<double> c;
    edit(c);
    CHECK(c.check() == e);
    AsmcConfig<double> a = paper_asmc();
    a.recovery = c;
    CHECK(a.check() == e);
    FeedbackLinearizationConfig<double> f = paper_fl();
    f.recovery = c;
    CHECK(f.check() == e);
  };
  bad([](RecoveryConfig<double>& c) { c.cos_bearing_in = std::nan(""); }, ConfigError::NonFinite);
  bad([](RecoveryConfig<double>& c) { c.cos_bearing_in = 0; }, ConfigError::BadRecoveryDomain);
  bad([](RecoveryConfig<double>& c) { c.cos_bearing_in = 1.5; }, ConfigError::BadRecoveryDomain);
  bad([](RecoveryConfig<double>& c) { c.zeta1_in = 0; }, ConfigError::BadRecoveryDomain);
  bad([](RecoveryConfig<double>& c) { c.zeta1_in = 2; }, ConfigError::BadRecoveryDomain);
  bad([](RecoveryConfig<double>& c) { c.handover_radius = 0; }, ConfigError::BadRecoveryDomain);
  bad([](RecoveryConfig<double>& c) { c.ramp_time = -1; }, ConfigError::BadRecoveryDomain);
  bad([](RecoveryConfig<double>& c) { c.release_time = std::numeric_limits<double>::infinity(); },
      ConfigError::NonFinite);
  // A disabled supervisor is still checked (its edges are part of the configuration).
  RecoveryConfig<double> off;
  off.enabled = false;
  CHECK(off.check() == ConfigError::None);
}

TEST_CASE("recovery: the supervisor's step is noexcept and its torque finite for any finite state", "[recovery]") {
  RecoverySupervisor<double> sup;
  const RecoveryConfig<double> rc;
  const TrackingConfig<double> tc = paper_asmc().tracking;
  const Matrix2<double> M_hat = paper_asmc().M_hat;
  TrackingState<double> ts;
  Measurement<double> m;
  TrajectoryPoint<double> ref{Vector2<double>::Zero(), Vector2<double>(1, 0), Vector2<double>::Zero()};
  ControlVector<double> tau(1e300, -1e300);
  StepStatus st;
  const Vector2<double> K(6, 6);
  STATIC_REQUIRE(noexcept(sup.apply(rc, tc, ts, m, ref, K, M_hat, 1e-3, 1.0, tau, st)));
  for (double z : {0.0, 1e-300, -1e6, 1e100, -1e150}) {
    ts.zeta << z, -z;
    ts.e << z - tc.C, -z;
    m.wheel_rates << z, z;
    tau << 1, 1;
    sup.reset();
    sup.apply(rc, tc, ts, m, ref, K, M_hat, 1e-3, 1.0, tau, st);
    INFO("zeta " << z);
    CHECK(tau.allFinite());
  }
}
