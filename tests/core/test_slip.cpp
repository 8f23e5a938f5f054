// Slip profiles: analytic accelerations against finite differences, the
// slippery patch window, scaling, and "none".
#include <catch2/catch.hpp>

#include <cmath>

#include "wmr/disturbance.hpp"
#include "wmr/slip.hpp"

using namespace wmr;

TEST_CASE("slip accelerations are the time derivatives of the slip rates", "[slip]") {
  const SlipProfile<double> p = SlipProfile<double>::paper();
  const double h = 1e-5;
  for (double t = 0; t < 20; t += 0.173) {
    const SlipSample<double> s = p(t);
    const Vector3<double> fd = (p(t + h).rate - p(t - h).rate) / (2 * h);
    CHECK((fd - s.accel).norm() < 1e-8);
  }
}

TEST_CASE("the paper profile: small oscillation outside the patch, strong slip inside", "[slip]") {
  const SlipProfile<double> p = SlipProfile<double>::paper();
  // Outside the patch only A0 sin(w0 t): |rate| <= A0.
  for (double t : {0.0, 1.0, 2.5, 19.0, 30.0}) {
    const Vector3<double> r = p(t).rate;
    CHECK(std::fabs(r[0]) <= 0.02 + 1e-6);
    CHECK(std::fabs(r[2]) <= 0.01 + 1e-6);
  }
  // Mid-patch W = 1: gamma_R rate = 0.02 sin(5) - 0.15 - 0.05 sin(15).
  const double t = 10;
  CHECK(p(t).rate[0] == Approx(0.02 * std::sin(0.5 * t) - 0.15 - 0.05 * std::sin(1.5 * t)).margin(1e-8));
  CHECK(p(t).rate[1] == Approx(0.02 * std::sin(0.4 * t) - 0.08 - 0.04 * std::sin(1.2 * t)).margin(1e-8));
  CHECK(p(t).rate[2] == Approx(0.01 * std::sin(0.3 * t) + 0.05 + 0.05 * std::sin(0.8 * t)).margin(1e-8));
}

TEST_CASE("none and scaled profiles", "[slip]") {
  const SlipProfile<double> n = SlipProfile<double>::none();
  CHECK_FALSE(n.active());
  CHECK(n(7.0).rate.norm() == 0.0);
  const SlipProfile<double> p = SlipProfile<double>::paper();
  const SlipProfile<double> p5 = p.scaled(5.0);
  CHECK((p5(8.0).rate - 5.0 * p(8.0).rate).norm() < 1e-15);
  CHECK((p5(8.0).accel - 5.0 * p(8.0).accel).norm() < 1e-14);
  CHECK_FALSE(p.scaled(0.0).active());
}

TEST_CASE("the paper's disturbance tau_d = [3 + sin(0.5 t), 2.5 + cos(0.4 t)]", "[slip]") {
  const Disturbance<double> d = Disturbance<double>::paper();
  for (double t : {0.0, 1.3, 17.0}) {
    CHECK(d(t)[0] == Approx(3 + std::sin(0.5 * t)).epsilon(1e-15));
    CHECK(d(t)[1] == Approx(2.5 + std::cos(0.4 * t)).epsilon(1e-15));
  }
  CHECK(Disturbance<double>::none()(3.0).norm() == 0.0);
  const Disturbance<double> st = d.with_step(2.0, Vector2<double>(30, -30));
  CHECK(st(1.999)[0] == d(1.999)[0]);
  CHECK(st(2.0)[0] == Approx(d(2.0)[0] + 30));
}

TEST_CASE("a repeating patch: same window every period, oscillations run on", "[slip]") {
  const SlipProfile<double> p = SlipProfile<double>::paper();
  const SlipProfile<double> r = p.repeating(40.0);
  for (double t : {0.0, 3.0, 10.0, 14.9, 30.0}) {
    // W(t + 40) = W(t): subtract the oscillating part, which is not periodic in 40 s.
    const double osc0 = 0.02 * std::sin(0.5 * t), osc40 = 0.02 * std::sin(0.5 * (t + 40));
    CHECK(r(t + 40).rate[0] - osc40 == Approx(p(t).rate[0] - osc0).margin(1e-12));
  }
  CHECK(std::fabs(p(50.0).rate[0]) <= 0.02 + 1e-9);  // the single patch is over
  CHECK(std::fabs(r(50.0).rate[0]) > 0.1);           // the repeated one is on
}

// advance() replaces sin/cos/tanh at t + h by the addition theorems from the
// phases at t. It must agree with direct evaluation to round-off everywhere
// (patch edges, long times) and refuse a step across a repeating window's wrap.
TEST_CASE("phases advanced by the addition theorems agree with direct evaluation", "[slip]") {
  const SlipProfile<double> p = SlipProfile<double>::paper();
  const double h = 0.0005;  // the RK4 mid-point of a 1 ms step
  const SlipShift<double> sh = p.shift(h);
  double worst_rate = 0, worst_accel = 0;
  for (double t : {0.0, 4.37, 4.9995, 5.0, 5.25, 9.999, 14.75, 15.0005, 29.1, 612.3, 3599.9995}) {
    for (int k = 0; k < 200; ++k) {
      const double t0 = t + k * 0.001;
      SlipPhase<double> q = p.phase(t0);
      REQUIRE(p.advance(q, t0, sh));
      const SlipSample<double> a = p.sample(q), d = p(t0 + h);
      worst_rate = std::max(worst_rate, (a.rate - d.rate).cwiseAbs().maxCoeff());
      worst_accel = std::max(worst_accel, (a.accel - d.accel).cwiseAbs().maxCoeff());
    }
  }
  // Rates are O(0.2 m/s), accelerations O(0.5 m/s^2); the arguments w t reach
  // 5400 rad at 1 h, whose ulp is 9e-13: direct evaluation itself is no better.
  CHECK(worst_rate < 5e-13);
  CHECK(worst_accel < 5e-12);
  CHECK(worst_rate > 0);  // not bit-identical: the comparison is not vacuous

  SECTION("direct evaluation through phase() and sample() is the old operator()") {
    for (double t = 0; t < 20; t += 0.377) {
      const SlipSample<double> a = p.sample(p.phase(t)), b = p(t);
      CHECK(a.rate == b.rate);
      CHECK(a.accel == b.accel);
    }
  }
  SECTION("a repeating window refuses to advance across its wrap, and agrees elsewhere") {
    const SlipProfile<double> r = p.repeating(20.0);
    const SlipShift<double> rs = r.shift(h);
    SlipPhase<double> q = r.phase(19.9998);
    const SlipPhase<double> before = q;
    CHECK_FALSE(r.advance(q, 19.9998, rs));
    CHECK(q.s1[0] == before.s1[0]);  // left alone
    q = r.phase(25.0);
    REQUIRE(r.advance(q, 25.0, rs));
    CHECK((r.sample(q).rate - r(25.0 + h).rate).cwiseAbs().maxCoeff() < 1e-14);
  }
  SECTION("an inactive profile advances to zero rates") {
    const SlipProfile<double> n = SlipProfile<double>::none();
    SlipPhase<double> q = n.phase(3.0);
    REQUIRE(n.advance(q, 3.0, n.shift(h)));
    CHECK(n.sample(q).rate.isZero(0));
  }
}

TEST_CASE("the disturbance advanced by the addition theorems agrees with direct evaluation", "[slip]") {
  const Disturbance<double> d = Disturbance<double>::paper();
  const DisturbanceShift<double> sh = d.shift(0.0005);
  double worst = 0;
  for (double t = 0; t < 3600; t += 7.3) {
    DisturbancePhase<double> q = d.phase(t);
    Disturbance<double>::advance(q, sh);
    const Vector2<double> a = d.sample(q, t + 0.0005);
    worst = std::max(worst, (a - d(t + 0.0005)).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-12);
  CHECK(d.sample(d.phase(12.5), 12.5) == d(12.5));
}
