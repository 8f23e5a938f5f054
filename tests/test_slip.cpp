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
