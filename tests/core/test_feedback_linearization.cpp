// The feedback-linearisation baseline: with the true model and no slip or
// disturbance the sliding vector decays as s' = -K s (poles of e'' + 8e' + 12e).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "sim_helpers.hpp"

using namespace wmr_test;

TEST_CASE("exact model, no slip: s(t) = s(0) exp(-K t) up to the sample-and-hold error", "[fl]") {
  ClosedLoop<double, FeedbackLinearization<double>> loop(
      paper_plant(false, false), FeedbackLinearization<double>(paper_fl(1.0)), Trajectory<double>::circle());
  const Vector2<double> s0 = loop.step().s;
  double worst = 0;
  for (int k = 1; k <= 1500; ++k) {
    const auto& r = loop.step();
    worst = std::max(worst, (r.s - s0 * std::exp(-6.0 * r.t)).norm());
  }
  INFO("s0 " << s0.transpose() << " worst deviation " << worst);
  CHECK(s0.norm() > 1.0);
  CHECK(worst < 5e-3 * s0.norm());  // ZOH at 1 ms: O(K dt) relative
  const TrackingMetrics m = run(loop, 10.0);
  // What is left is the O(dt) error of holding tau over 1 ms on a curved path (measured 12 um).
  CHECK(m.steady_error < 5e-5);
}

TEST_CASE("the baseline cannot reject the disturbance or the slip", "[fl]") {
  ClosedLoop<double, FeedbackLinearization<double>> loop(paper_plant(), FeedbackLinearization<double>(paper_fl()),
                                                         Trajectory<double>::line());
  const TrackingMetrics m = run(loop, 40.0);
  CHECK(m.steady_error > 0.05);
  CHECK(m.steady_error < 0.5);
}

TEST_CASE("baseline step is noexcept and holds its torque on bad input", "[fl]") {
  FeedbackLinearization<double> fl(paper_fl());
  Measurement<double> m;
  ControlOutput<double> out;
  const auto ref = Trajectory<double>::line()(0.0);
  STATIC_REQUIRE(noexcept(fl.step(m, ref, out)));
  fl.step(m, ref, out);
  const auto good = out.tau;
  m.wheel_rates[0] = std::nan("");
  CHECK(fl.step(m, ref, out).has(Fault::NonFiniteInput));
  CHECK(out.tau == good);
}

TEST_CASE("FeedbackLinearizationConfig::check and init report each configuration error", "[fl][config]") {
  const FeedbackLinearizationConfig<double> good = paper_fl();
  CHECK(good.check() == ConfigError::None);
  CHECK(FeedbackLinearization<double>().init_status() == ConfigError::NotInitialised);
  auto expect = [](const FeedbackLinearizationConfig<double>& c, ConfigError e) {
    INFO(to_string(e));
    CHECK(c.check() == e);
    FeedbackLinearization<double> f;
    CHECK(f.init(c) == e);
    CHECK(FeedbackLinearization<double>(c).init_status() == e);
  };
  FeedbackLinearizationConfig<double> c = good;
  c.M_hat << 2, 1, 4, 2;
  expect(c, ConfigError::SingularMhat);
  c = good;
  c.K[0] = -6;
  expect(c, ConfigError::NonPositiveGain);
  c = good;
  c.Bc_hat = std::numeric_limits<double>::quiet_NaN();
  expect(c, ConfigError::NonFinite);
  c = good;
  c.tau_max = -1;
  expect(c, ConfigError::NonPositiveBound);
  c = good;
  c.tracking.r = -0.15;
  expect(c, ConfigError::NonPositiveLength);
}
