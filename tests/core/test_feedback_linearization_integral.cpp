// The feedback-linearisation baseline with integral action on s ("fl-i"):
// the poles it documents, rejection of the paper's tau_d, anti-windup, the
// interface (noexcept, NaN input, configuration errors, reset).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "sim_helpers.hpp"

using namespace wmr_test;

namespace {

using Fli = FeedbackLinearizationIntegral<double>;

Trajectory<double> path(int i) {
  return i == 0 ? Trajectory<double>::line()
                : (i == 1 ? Trajectory<double>::circle() : Trajectory<double>::figure_eight());
}
const char* path_name(int i) { return i == 0 ? "line" : (i == 1 ? "circle" : "figure8"); }

}  // namespace

TEST_CASE("fl-i implements the controller interface, step and reset are noexcept", "[fl-i]") {
  STATIC_REQUIRE(check_controller<Fli, double>());
  STATIC_REQUIRE(check_controller<FeedbackLinearizationIntegral<float>, float>());
  STATIC_REQUIRE(!Fli::kEstimatesF);
  const FeedbackLinearizationIntegralConfig<double> cfg = paper_fli();
  Fli c(cfg);
  Measurement<double> m;
  ControlOutput<double> out;
  const auto ref = Trajectory<double>::line()(0.0);
  STATIC_REQUIRE(noexcept(c.step(m, ref, out)));
  STATIC_REQUIRE(noexcept(c.reset()));
  STATIC_REQUIRE(noexcept(c.init(cfg)));
  STATIC_REQUIRE(noexcept(cfg.check()));
  CHECK(c.weight_norm() == 0);
  CHECK(c.init_status() == ConfigError::None);
}

TEST_CASE("fl-i with K_I = 0 is FeedbackLinearization bit for bit", "[fl-i]") {
  FeedbackLinearizationIntegralConfig<double> ci = paper_fli();
  ci.K_I.setZero();
  ClosedLoop<double, Fli> a(paper_plant(), Fli(ci), Trajectory<double>::circle());
  ClosedLoop<double, FeedbackLinearization<double>> b(paper_plant(), FeedbackLinearization<double>(paper_fl()),
                                                      Trajectory<double>::circle());
  int differ = 0;
  for (int k = 0; k < 3000; ++k) {
    const ControlVector<double> ta = a.step().control.tau;
    const ControlVector<double> tb = b.step().control.tau;
    differ += std::memcmp(ta.data(), tb.data(), sizeof(double) * 2) != 0;
  }
  CHECK(differ == 0);
}

TEST_CASE("fl-i poles: exact model, no slip, sigma(t) = s0 (exp(-2t) - exp(-4t))/2 (K = 6, K_I = 8)", "[fl-i]") {
  // sigma'' + K sigma' + K_I sigma = 0, sigma(0) = 0, sigma'(0) = s(0): roots -2, -4.
  // Measured worst deviation over 2 s: 1.8e-4 |s0| (forward Euler and ZOH at 1 ms).
  ClosedLoop<double, Fli> loop(paper_plant(false, false), Fli(paper_fli(1.0)), Trajectory<double>::circle());
  const Vector2<double> s0 = loop.step().s;
  double worst = 0;
  for (int k = 1; k <= 2000; ++k) {
    const double t = loop.step().t + 1e-3;  // integral() after step k is sigma at t_{k+1}
    const Vector2<double> expected = s0 * (0.5 * (std::exp(-2 * t) - std::exp(-4 * t)));
    worst = std::max(worst, (loop.controller().integral() - expected).norm());
  }
  INFO("s0 " << s0.transpose() << " worst " << worst);
  CHECK(s0.norm() > 1.0);
  CHECK(worst < 2e-3 * s0.norm());
}

TEST_CASE("fl-i removes a constant disturbance torque that plain FL cannot (exact model, no slip)", "[fl-i]") {
  // Measured steady errors (mean |e| over 15-20 s): fl-i 5e-12 / 3e-12 / 1e-6 m
  // on line / circle / figure8, plain FL 0.134 m on each.
  const SlippingWmr<double> plant(paper::robot<double>(), SlipProfile<double>::none(),
                                  Disturbance<double>::none().with_step(0.0, Vector2<double>(3, 2.5)));
  for (int i = 0; i < 3; ++i) {
    INFO(path_name(i));
    ClosedLoop<double, Fli> a(plant, Fli(paper_fli(1.0)), path(i));
    ClosedLoop<double, FeedbackLinearization<double>> b(plant, FeedbackLinearization<double>(paper_fl(1.0)), path(i));
    const double ea = run(a, 20.0).steady_error, eb = run(b, 20.0).steady_error;
    INFO("fl-i " << ea << " fl " << eb);
    CHECK(ea < 1e-5);
    CHECK(eb > 0.1);
  }
}

TEST_CASE("paper setup (slip + tau_d): fl-i tracks line, circle and figure8 within 1.5 cm, 8x better than FL",
          "[fl-i]") {
  // Measured (40 s, mean |e| over the last 5 s): fl-i 9.3 / 9.6 / 9.8 mm, plain
  // FL 145 / 145 / 145 mm; max |e| after 5 s 21 mm (the slip patch); the
  // integrator peaks at 1.2 m (line) in the first second and ends near
  // [0.24, 0.06] m.
  for (int i = 0; i < 3; ++i) {
    INFO(path_name(i));
    ClosedLoop<double, Fli> a(paper_plant(), Fli(paper_fli()), path(i));
    ClosedLoop<double, FeedbackLinearization<double>> b(paper_plant(), FeedbackLinearization<double>(paper_fl()),
                                                        path(i));
    const TrackingMetrics ma = run(a, 40.0), mb = run(b, 40.0);
    INFO("fl-i steady " << ma.steady_error << " max after 5 s " << ma.max_error_after << " fl " << mb.steady_error);
    REQUIRE(a.state_finite());
    CHECK(ma.steady_error < 0.015);
    CHECK(ma.max_error_after < 0.04);
    CHECK(ma.settle_time < 2.0);
    CHECK(mb.steady_error > 8 * ma.steady_error);
    CHECK(a.controller().integral().cwiseAbs().maxCoeff() < 0.5);
  }
}

TEST_CASE("fl-i anti-windup: no integration while torque-limited, bounded integrator, recovery", "[fl-i]") {
  // tau_max = 6 N m on the line (tau_d alone is up to 4 N m): limited on 2424
  // steps, all in the first 4 s; |sigma| peaks at 0.34 m (1.2 m without the
  // limit); settled at 3.6 s, then the same steady error as without a limit.
  // A plain integrator of the same s (no anti-windup) reaches 13.6 m.
  FeedbackLinearizationIntegralConfig<double> cfg = paper_fli();
  cfg.tau_max = 6;
  ClosedLoop<double, Fli> loop(paper_plant(), Fli(cfg), Trajectory<double>::line());
  MetricsAccumulator acc(1e-3, 40.0);
  long limited = 0, moved_while_limited = 0;
  double peak = 0, naive = 0;
  Vector2<double> shadow = Vector2<double>::Zero();  // a plain integrator of the same s, without anti-windup
  for (int k = 0; k < 40000; ++k) {
    const Vector2<double> before = loop.controller().integral();
    const auto& r = loop.step();
    acc.add(r.t, r.e, r.control.tau);
    CHECK_FALSE(r.control.tau.cwiseAbs().maxCoeff() > 6.0);
    if (r.control.status.has(Fault::TorqueLimited)) {
      ++limited;
      moved_while_limited += !(loop.controller().integral() == before);
    }
    shadow += 1e-3 * loop.controller().tracking().s;
    naive = std::max(naive, shadow.cwiseAbs().maxCoeff());
    peak = std::max(peak, loop.controller().integral().cwiseAbs().maxCoeff());
  }
  const TrackingMetrics m = acc.result();
  INFO("limited " << limited << " peak " << peak << " naive " << naive << " settle " << m.settle_time);
  CHECK(limited > 500);
  CHECK(moved_while_limited == 0);
  CHECK(peak < 0.5);
  CHECK(naive > 5.0);
  CHECK(m.settle_time < 6.0);
  CHECK(m.steady_error < 0.015);
}

TEST_CASE("fl-i: the integrator is clamped at integral_max and frozen while h is regularised", "[fl-i]") {
  FeedbackLinearizationIntegralConfig<double> cfg = paper_fli();
  cfg.integral_max = 0.05;
  ClosedLoop<double, Fli> loop(paper_plant(), Fli(cfg), Trajectory<double>::line());
  double peak = 0;
  for (int k = 0; k < 3000; ++k) {
    loop.step();
    peak = std::max(peak, loop.controller().integral().cwiseAbs().maxCoeff());
  }
  CHECK(peak == 0.05);

  // Target abeam of M (zeta1 = 0): SingularH, no integration (the any-start
  // supervisor off: it would hold the recovery law until the robot is near the path).
  FeedbackLinearizationIntegralConfig<double> bare = paper_fli();
  bare.recovery.enabled = false;
  Fli c(bare);
  Measurement<double> m;
  m.pose << 0, 0, 0;
  TrajectoryPoint<double> ref{Vector2<double>(0, 1), Vector2<double>(1, 0), Vector2<double>(0, 0)};
  ControlOutput<double> out;
  const StepStatus st = c.step(m, ref, out);
  CHECK(st.has(Fault::SingularH));
  CHECK(out.tau.allFinite());
  CHECK(c.integral() == Vector2<double>::Zero());
  ref.p << 1, 1;  // target ahead: integrates
  CHECK_FALSE(c.step(m, ref, out).has(Fault::SingularH));
  CHECK(c.integral() != Vector2<double>::Zero());

  // With the supervisor: the abeam target starts the recovery law, which the
  // integrator does not follow, even once the target is ahead but still far.
  Fli sup(paper_fli());
  ref.p << 0, 1;
  CHECK(sup.step(m, ref, out).has(Fault::Recovering));
  ref.p << 1, 1;
  CHECK(sup.step(m, ref, out).has(Fault::Recovering));
  CHECK(sup.integral() == Vector2<double>::Zero());
}

TEST_CASE("fl-i holds its torque and integrator on a non-finite input", "[fl-i]") {
  Fli c(paper_fli());
  Measurement<double> m;
  ControlOutput<double> out;
  const auto traj = Trajectory<double>::line();
  c.step(m, traj(0.0), out);
  c.step(m, traj(0.001), out);
  const ControlVector<double> good = out.tau;
  const Vector2<double> sigma = c.integral();
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    m.pose_rate[1] = bad;
    const StepStatus st = c.step(m, traj(0.002), out);
    CHECK(st.has(Fault::NonFiniteInput));
    CHECK(st.degraded());
    CHECK(out.tau == good);
    CHECK(c.integral() == sigma);
  }
  m.pose_rate[1] = 0;
  TrajectoryPoint<double> ref = traj(0.002);
  ref.pdd[0] = std::nan("");
  CHECK(c.step(m, ref, out).has(Fault::NonFiniteInput));
  CHECK(out.tau == good);
}

TEST_CASE("FeedbackLinearizationIntegralConfig::check and init report each configuration error", "[fl-i][config]") {
  const FeedbackLinearizationIntegralConfig<double> good = paper_fli();
  CHECK(good.check() == ConfigError::None);
  CHECK(FeedbackLinearizationIntegralConfig<double>::from_robot(turtlebot3()).check() == ConfigError::None);
  CHECK(Fli().init_status() == ConfigError::NotInitialised);
  auto expect = [](const FeedbackLinearizationIntegralConfig<double>& c, ConfigError e) {
    INFO(to_string(e));
    CHECK(c.check() == e);
    Fli f;
    CHECK(f.init(c) == e);
    CHECK(Fli(c).init_status() == e);
    // Reported, not refused: a step still gives a finite torque.
    Measurement<double> m;
    ControlOutput<double> out;
    f.step(m, Trajectory<double>::line()(0.0), out);
    CHECK(out.tau.allFinite());
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  FeedbackLinearizationIntegralConfig<double> c = good;
  c.tracking.r = -0.15;
  expect(c, ConfigError::NonPositiveLength);
  c = good;
  c.tracking.C = 0.01;
  expect(c, ConfigError::LookaheadBelowFloor);
  c = good;
  c.K_I[1] = nan;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.dt = inf;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.integral_max = inf;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.tau_max = nan;
  expect(c, ConfigError::NonFinite);
  c = good;
  c.dt = 0;
  expect(c, ConfigError::NonPositiveDt);
  c = good;
  c.K[0] = 0;
  expect(c, ConfigError::NonPositiveGain);
  c = good;
  c.K_I[0] = -1;
  expect(c, ConfigError::NegativeGain);
  c = good;
  c.tau_max = 0;
  expect(c, ConfigError::NonPositiveBound);
  c = good;
  c.integral_max = -1;
  expect(c, ConfigError::NonPositiveBound);
  c = good;
  c.M_hat << 2, 1, 4, 2;
  expect(c, ConfigError::SingularMhat);
  c = good;
  c.tau_max = inf;  // no limit is valid
  expect(c, ConfigError::None);
}

TEST_CASE("fl-i reset() empties the integrator: a rerun is byte-identical", "[fl-i]") {
  ClosedLoop<double, Fli> loop(paper_plant(), Fli(paper_fli()), Trajectory<double>::figure_eight());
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
