// The SRWNN ASMC (eqs. 29-30) on the paper's examples, against the baseline,
// and its safeguards (returned status, finite torque, no exceptions).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "sim_helpers.hpp"

using namespace wmr_test;

namespace {
template <class Ctrl, class Cfg>
TrackingMetrics paper_run(const Trajectory<double>& tr, const Cfg& cfg, bool slip = true, bool dist = true) {
  ClosedLoop<double, Ctrl> loop(paper_plant(slip, dist), Ctrl(cfg), tr);
  loop.set_log_true_f(false);
  return run(loop, 40.0);
}
}  // namespace

TEST_CASE("paper setup: the ASMC tracks within a few cm, several times better than the baseline", "[asmc]") {
  // Measured (zero-output init, seed 1): mean |e| over the last 5 s of 40 s
  // line 2.53 cm, circle 3.25 cm; baseline 14.5 cm on both. The model notes
  // expects "a few centimetres ... several times smaller than the baseline's".
  // The bounds leave ~35% margin for toolchain differences yet catch a
  // controller that does not learn (Gamma = 0 gives ~7 cm, see below).
  struct Case {
    const char* name;
    Trajectory<double> tr;
    double asmc_bound;
  };
  for (const Case& c :
       {Case{"line", Trajectory<double>::line(), 0.035}, Case{"circle", Trajectory<double>::circle(), 0.045}}) {
    const TrackingMetrics a = paper_run<Asmc<double>>(c.tr, paper_asmc());
    const TrackingMetrics f = paper_run<FeedbackLinearization<double>>(c.tr, paper_fl());
    INFO(c.name << ": ASMC " << a.steady_error << " m, baseline " << f.steady_error << " m, max tau after 1 s "
                << a.max_torque_after);
    CHECK(a.steady_error < c.asmc_bound);
    CHECK(f.steady_error > 4.0 * a.steady_error);
    CHECK(a.max_torque_after < 10.0);  // bounded torques (Figures 8 and 11)
  }
}

TEST_CASE("learning matters: Gamma = 0 (plain sliding mode) tracks worse than the tuned networks", "[asmc]") {
  AsmcConfig<double> no_learning = paper_asmc();
  no_learning.Gamma = 0;
  const TrackingMetrics a = paper_run<Asmc<double>>(Trajectory<double>::circle(), paper_asmc());
  const TrackingMetrics z = paper_run<Asmc<double>>(Trajectory<double>::circle(), no_learning);
  INFO("tuned " << a.steady_error << " untuned " << z.steady_error);
  CHECK(z.steady_error > 1.5 * a.steady_error);
}

TEST_CASE("the networks' estimate approaches the true f(x) of eq. (23)", "[asmc]") {
  ClosedLoop<double, Asmc<double>> loop(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::circle());
  double early = 0, late = 0;
  for (long k = 0; k < 40000; ++k) {
    const auto& r = loop.step();
    const double d = (r.control.fhat - r.f).norm();
    if (r.t >= 1 && r.t < 5) early += d / 4000;
    if (r.t >= 35) late += d / 5000;
  }
  INFO("mean |fhat - f| over 1-5 s " << early << ", over 35-40 s " << late);
  CHECK(late < 0.75 * early);
}

TEST_CASE("step() is noexcept and rejects a non-finite measurement, holding the last torque", "[asmc]") {
  Asmc<double> ctrl(paper_asmc());
  Measurement<double> m;
  m.wheel_rates << 1, 1;
  const TrajectoryPoint<double> ref = Trajectory<double>::circle()(0.0);
  ControlOutput<double> out;
  STATIC_REQUIRE(noexcept(ctrl.step(m, ref, out)));
  REQUIRE(ctrl.step(m, ref, out).ok());
  const ControlVector<double> good = out.tau;
  const auto w = ctrl.network(0).weights();
  m.pose[0] = std::numeric_limits<double>::quiet_NaN();
  const StepStatus st = ctrl.step(m, ref, out);
  CHECK(st.has(Fault::NonFiniteInput));
  CHECK(out.tau == good);
  CHECK(ctrl.network(0).weights() == w);  // nothing learnt from garbage
  m.pose[0] = 0;
  m.pose_rate[2] = std::numeric_limits<double>::infinity();
  CHECK(ctrl.step(m, ref, out).has(Fault::NonFiniteInput));
}

TEST_CASE("target beside the robot (zeta1 = 0): h regularised, torque finite, status says so", "[asmc]") {
  Asmc<double> ctrl(paper_asmc());
  Measurement<double> m;
  const TrajectoryPoint<double> ref{Vector2<double>(0, 1), Vector2<double>(0.1, 0), Vector2<double>::Zero()};
  ControlOutput<double> out;
  const StepStatus st = ctrl.step(m, ref, out);
  CHECK(st.has(Fault::SingularH));
  CHECK(out.tau.allFinite());
}

TEST_CASE("non-finite weights are restored to their initial values", "[asmc]") {
  Asmc<double> ctrl(paper_asmc());
  const auto w0 = ctrl.network(1).weights();
  ctrl.network(1).weights()[0] = std::numeric_limits<double>::quiet_NaN();
  Measurement<double> m;
  m.wheel_rates << 3, 2;
  ControlOutput<double> out;
  const StepStatus st = ctrl.step(m, Trajectory<double>::line()(0.0), out);
  CHECK(st.has(Fault::NonFiniteOutput));
  CHECK(st.has(Fault::WeightReset));
  CHECK(out.tau.allFinite());
  CHECK(ctrl.network(1).weights() == w0);
}

TEST_CASE("weight norm bound", "[asmc]") {
  AsmcConfig<double> c = paper_asmc();
  c.weight_norm_max = 1.0;  // tighter than the initial weights (norm ~1.7 per network)
  Asmc<double> ctrl(c);
  Measurement<double> m;
  m.wheel_rates << 3, 2;
  ControlOutput<double> out;
  const StepStatus st = ctrl.step(m, Trajectory<double>::line()(0.0), out);
  CHECK(st.has(Fault::WeightClamped));
  CHECK(ctrl.network(0).weights().norm() == Approx(1.0));
}

TEST_CASE("torque limit saturates and stops learning (anti-windup)", "[asmc]") {
  AsmcConfig<double> c = paper_asmc();
  c.tau_max = 2.0;
  Asmc<double> ctrl(c);
  const auto w0 = ctrl.network(0).weights();
  Measurement<double> m;
  m.wheel_rates << 3, 2;
  ControlOutput<double> out;
  const StepStatus st = ctrl.step(m, Trajectory<double>::line()(0.0), out);
  CHECK(st.has(Fault::TorqueLimited));
  CHECK(out.tau.cwiseAbs().maxCoeff() == 2.0);
  CHECK(ctrl.network(0).weights() == w0);  // saturated: the weights do not integrate the error
  // Unsaturated, the same step learns.
  Asmc<double> free_ctrl(paper_asmc());
  free_ctrl.step(m, Trajectory<double>::line()(0.0), out);
  CHECK(free_ctrl.network(0).weights() != w0);
}

TEST_CASE("a stale (repeated) measurement is reported and not learnt from", "[asmc]") {
  Asmc<double> ctrl(paper_asmc());
  Measurement<double> m;
  m.pose << 0.1, 0.2, 0.3;
  m.wheel_rates << 3, 2;
  ControlOutput<double> out;
  const Trajectory<double> tr = Trajectory<double>::circle();
  CHECK_FALSE(ctrl.step(m, tr(0.0), out).has(Fault::StaleInput));
  const auto w = ctrl.network(0).weights();
  CHECK(ctrl.step(m, tr(0.001), out).has(Fault::StaleInput));  // target moved, sensor did not
  CHECK(ctrl.network(0).weights() == w);
  m.pose[0] += 1e-6;
  CHECK_FALSE(ctrl.step(m, tr(0.002), out).has(Fault::StaleInput));
}

TEST_CASE("the paper's initial weights (all U[0,1]) are available and differ from the default", "[asmc]") {
  AsmcConfig<double> c = paper_asmc();
  c.init = WeightInit::Paper;
  Asmc<double> paper(c);
  Asmc<double> zero(paper_asmc());
  CHECK(paper.network(0).weights().head<4>().minCoeff() > 0);
  CHECK(zero.network(0).weights().head<4>().norm() == 0);
}

// ---- configuration checks ---------------------------------------------------

TEST_CASE("AsmcConfig::check and Asmc::init report each configuration error", "[asmc][config]") {
  const AsmcConfig<double> good = paper_asmc();
  CHECK(good.check() == ConfigError::None);
  CHECK(Asmc<double>().init_status() == ConfigError::NotInitialised);
  CHECK(Asmc<double>(good).init_status() == ConfigError::None);

  auto expect = [](const AsmcConfig<double>& c, ConfigError e) {
    INFO(to_string(e));
    CHECK(c.check() == e);
    Asmc<double> a;
    CHECK(a.init(c) == e);
    CHECK(a.init_status() == e);
    CHECK(Asmc<double>(c).init_status() == e);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  AsmcConfig<double> c = good;
  c.M_hat << 1, 2, 2, 4;  // det 0
  expect(c, ConfigError::SingularMhat);
  c = good;
  c.M_hat.setZero();
  expect(c, ConfigError::SingularMhat);
  expect(AsmcConfig<double>{}, ConfigError::SingularMhat);  // Mhat is set by from_robot
  c = good;
  c.dt = 0;
  expect(c, ConfigError::NonPositiveDt);
  c.dt = -1e-3;
  expect(c, ConfigError::NonPositiveDt);
  c = good;
  c.K[1] = 0;
  expect(c, ConfigError::NonPositiveGain);
  c = good;
  c.tracking.Lambda[0] = -2;
  expect(c, ConfigError::NonPositiveGain);
  c = good;
  c.input_scale[2] = 0;
  expect(c, ConfigError::NonPositiveGain);
  c = good;
  c.Gamma = -0.005;
  expect(c, ConfigError::NegativeGain);
  c = good;
  c.sigma = -1;
  expect(c, ConfigError::NegativeGain);
  c = good;
  c.Gamma = nan;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.M_hat(0, 1) = nan;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.tracking.C = nan;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.tau_max = nan;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.tau_max = 0;
  expect(c, ConfigError::NonPositiveBound);
  c = good;
  c.dilation_floor = 0;
  expect(c, ConfigError::NonPositiveBound);
  c = good;
  c.tracking.b = 0;
  expect(c, ConfigError::NonPositiveLength);
  c = good;
  c.tracking.C = 0.04;  // below the 0.05 m floor of |zeta1|
  expect(c, ConfigError::LookaheadBelowFloor);

  // Allowed: no learning (Gamma = 0), no limit (tau_max = +inf).
  c = good;
  c.Gamma = 0;
  c.tau_max = std::numeric_limits<double>::infinity();
  expect(c, ConfigError::None);

  // A good init after a bad one is good again, and gives the same controller.
  Asmc<double> a;
  c = good;
  c.M_hat.setZero();
  CHECK(a.init(c) == ConfigError::SingularMhat);
  CHECK(a.init(good) == ConfigError::None);
  CHECK(a.M_hat_inverse() == Asmc<double>(good).M_hat_inverse());

  for (ConfigError e :
       {ConfigError::None, ConfigError::NotInitialised, ConfigError::NonFinite, ConfigError::NonPositiveDt,
        ConfigError::NonPositiveGain, ConfigError::NegativeGain, ConfigError::SingularMhat,
        ConfigError::NonPositiveMass, ConfigError::NegativeInertia, ConfigError::NonPositiveLength,
        ConfigError::LookaheadBelowFloor, ConfigError::NonPositiveBound})
    CHECK(std::string(to_string(e)).size() > 4);
}

TEST_CASE("wmr::paper's configurations are the documented Section 4 values and valid", "[asmc][config]") {
  const AsmcConfig<double> c = paper::asmc_config<double>();
  CHECK(c.check() == ConfigError::None);
  CHECK(c.K == Vector2<double>(6, 6));
  CHECK(c.tracking.Lambda == Vector2<double>(2, 2));
  CHECK(c.Gamma == 0.005);
  CHECK(c.sigma == 0.15);
  CHECK(c.dt == 1e-3);
  CHECK(c.tracking.C == 0.5);
  CHECK(c.M_hat == 0.8 * ReducedDynamics<double>::from(RobotParameters<double>::table1()).M());
  CHECK(paper::feedback_linearization_config<float>().check() == ConfigError::None);
  CHECK(paper::asmc_config<float>().check() == ConfigError::None);
}

TEST_CASE("the integral surface (K_I, a departure): off at 0, on it integrates s and removes the residual", "[asmc]") {
  // K_I = 0 (the default): the term is skipped; that the law is then eq. (29) bit for bit, against the
  // code before the term, is the golden test's (tests/cli/golden_and_config.sh: the paper's circle CSV).
  Measurement<double> m;
  m.wheel_rates << 3, 2;
  ControlOutput<double> out, out_on;
  Asmc<double> off(paper_asmc());
  off.step(m, Trajectory<double>::line()(0.0), out);
  off.step(m, Trajectory<double>::line()(0.0), out);
  CHECK(off.integral().isZero());
  // On: z_1 = dt s_0 after one step, and the next torque differs from K_I = 0's by Mhat h^-1 (-K_I z_1)
  // (the first steps are the same, so the networks' weights are too).
  AsmcConfig<double> on = paper_asmc();
  on.K_I.setConstant(50);
  Asmc<double> ctrl(on);
  ctrl.step(m, Trajectory<double>::line()(0.0), out_on);
  const Vector2<double> s = ctrl.tracking().s;
  CHECK((ctrl.integral() - on.dt * s).norm() < 1e-15);
  const Vector2<double> z = ctrl.integral();
  Asmc<double> ref(paper_asmc());
  ref.step(m, Trajectory<double>::line()(0.0), out);
  ref.step(m, Trajectory<double>::line()(0.0), out);
  ctrl.step(m, Trajectory<double>::line()(0.0), out_on);
  const Vector2<double> expected = on.M_hat * (ctrl.tracking().h_inv * (-on.K_I.cwiseProduct(z)));
  CHECK((out_on.tau - out.tau - expected).norm() < 1e-9 * (1 + expected.norm()));
  CHECK(expected.norm() > 0);
  // Closed loop on the paper's circle: the paper's gains leave 3.2 cm; the integral takes away two thirds.
  AsmcConfig<double> ki = paper_asmc();
  ki.K_I.setConstant(8);  // fl-i's rule at the paper's K = 6: 2/9 K^2
  const TrackingMetrics p = paper_run<Asmc<double>>(Trajectory<double>::circle(), paper_asmc());
  const TrackingMetrics q = paper_run<Asmc<double>>(Trajectory<double>::circle(), ki);
  INFO("paper " << p.steady_error << " m, with K_I 8: " << q.steady_error << " m");
  CHECK(q.steady_error < 0.4 * p.steady_error);  // measured 0.30 (32.5 -> 9.8 mm)
  // Saturated (anti-windup): the integral does not move.
  AsmcConfig<double> sat = on;
  sat.tau_max = 2.0;
  Asmc<double> held(sat);
  held.step(m, Trajectory<double>::line()(0.0), out);
  CHECK(held.integral().isZero());
  // A negative gain or a non-positive bound is refused.
  AsmcConfig<double> bad = on;
  bad.K_I[1] = -1;
  CHECK(bad.check() == ConfigError::NegativeGain);
  bad = on;
  bad.integral_max = 0;
  CHECK(bad.check() == ConfigError::NonPositiveBound);
}
