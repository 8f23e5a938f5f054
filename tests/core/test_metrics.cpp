// Metrics against values computed by hand on synthetic runs; the n/a rules
// (a metric that does not exist is NaN, never 0) and the outcome classes.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "wmr/metrics.hpp"

using namespace wmr;

TEST_CASE("metrics of a synthetic run", "[metrics]") {
  // 12 s at dt = 1 s for hand values: t = 0..11, |e| = t (along x), tau = [t, -2t].
  MetricsAccumulator acc(1.0, 12.0, 0.2);
  for (int k = 0; k < 12; ++k) acc.add(double(k), Vector2<double>(k, 0), Vector2<double>(k, -2.0 * k));
  const TrackingMetrics m = acc.result();
  CHECK(m.steps == 12);
  CHECK(m.rms_error == Approx(std::sqrt(506.0 / 12)));           // sum k^2, k = 0..11
  CHECK(m.steady_error == Approx((7 + 8 + 9 + 10 + 11) / 5.0));  // t >= 12 - 5
  CHECK(m.max_error_after == 11.0);
  CHECK(m.max_torque == 22.0);
  CHECK(m.max_torque_after == 22.0);
  CHECK(m.energy == Approx(5.0 * 506));  // sum (k^2 + 4k^2) dt
  CHECK(std::isnan(m.settle_time));      // |e| grows: never settled
  CHECK(acc.outcome(false) == Outcome::Lost);
  CHECK(acc.outcome(true) == Outcome::Diverged);
}

TEST_CASE("metrics: a metric whose window the run does not reach is n/a, never 0", "[metrics]") {
  MetricsAccumulator shortrun(1e-3, 1.0);
  for (int k = 0; k < 1000; ++k) shortrun.add(k * 1e-3, Vector2<double>(0.01, 0), Vector2<double>(1, 1));
  const TrackingMetrics s = shortrun.result();
  CHECK(s.rms_error == Approx(0.01));
  CHECK(s.steady_error == Approx(0.01));  // over what exists: the whole 1 s run (issue 22)
  CHECK(std::isnan(s.max_error_after));   // nothing after 5 s
  CHECK(std::isnan(s.settle_time));       // cannot have settled 5 s before the end
  CHECK(s.max_torque == 1.0);
  CHECK(shortrun.outcome(false) == Outcome::TooShort);  // not "lost": too short to judge
  CHECK(std::string(to_string(Outcome::TooShort)) == "too-short");
  // 5 s <= duration: judged; the steady error is over the last 5 s.
  MetricsAccumulator mid(1e-3, 8.0);
  for (int k = 0; k < 8000; ++k) mid.add(k * 1e-3, Vector2<double>(0.01, 0), Vector2<double>(1, 1));
  CHECK(mid.result().steady_error == Approx(0.01));
  CHECK(mid.outcome(false) == Outcome::Ok);
  CHECK(mid.result().max_error_after == Approx(0.01));
  CHECK(mid.result().settle_time == 0.0);  // below 0.2 m from the start, 3 s before the end
  // A diverged run has no error metric; what happened to the torque stays.
  MetricsAccumulator div(1e-3, 40.0);
  for (int k = 0; k < 2000; ++k) div.add(k * 1e-3, Vector2<double>(1e6, 0), Vector2<double>(500, 1));
  const TrackingMetrics d = div.result(true);
  CHECK(std::isnan(d.rms_error));
  CHECK(std::isnan(d.steady_error));
  CHECK(d.max_torque == 500.0);
  // A run stopped early (interrupted) is incomplete: no steady error.
  MetricsAccumulator cut(1e-3, 40.0);
  for (int k = 0; k < 20000; ++k) cut.add(k * 1e-3, Vector2<double>(0.01, 0), Vector2<double>(1, 1));
  CHECK(std::isnan(cut.result().steady_error));
}

TEST_CASE("metrics: settling time and the ok / lost classes", "[metrics]") {
  auto run = [](double settle_at, double duration) {
    MetricsAccumulator a(1e-3, duration, 0.2);
    const long n = static_cast<long>(duration * 1000 + 0.5);
    for (long k = 0; k < n; ++k) {
      const double t = k * 1e-3;
      a.add(t, Vector2<double>(t < settle_at ? 1.0 : 0.05, 0), Vector2<double>(1, 1));
    }
    return a;
  };
  const MetricsAccumulator early = run(12.0, 30.0);
  CHECK(early.result().settle_time == Approx(12.0).margin(1e-9));
  CHECK(early.outcome(false) == Outcome::Ok);
  CHECK(early.result().steady_error == Approx(0.05));
  // Settled only 3 s before the end: not ok (the margin is 5 s), but the steady error exists.
  const MetricsAccumulator late = run(27.0, 30.0);
  CHECK(std::isnan(late.result().settle_time));
  CHECK(late.outcome(false) == Outcome::Lost);
  CHECK(late.result().steady_error == Approx((2.0 * 1.0 + 3.0 * 0.05) / 5.0).epsilon(1e-3));
  // A steady error of 6 cm (the paper's figure-eight) is ok: lost means off the path.
  MetricsAccumulator f8(1e-3, 20.0, 0.2);
  for (long k = 0; k < 20000; ++k) f8.add(k * 1e-3, Vector2<double>(0.06, 0), Vector2<double>(1, 1));
  CHECK(f8.outcome(false) == Outcome::Ok);
  CHECK(std::string(to_string(Outcome::Lost)) == "lost");
}

TEST_CASE("metrics: along- and cross-track errors split a lag from an offset", "[metrics]") {
  // The target moves along +x at 1 m/s; the robot lags 0.03 m behind and sits 0.04 m to its right.
  MetricsAccumulator acc(1e-3, 10.0, 0.2);
  const Vector2<double> v(1, 0), d(0.03, 0.04), tau(0, 0);
  for (int k = 0; k < 10000; ++k) acc.add(k * 1e-3, Vector2<double>(0.05, 0), tau, d, v);
  const TrackingMetrics m = acc.result();
  CHECK(m.steady_along == Approx(0.03));
  CHECK(m.steady_cross == Approx(0.04));
  CHECK(m.steady_error == Approx(0.05));
  // The same split on a diagonal path: rotation does not change it.
  MetricsAccumulator diag(1e-3, 10.0, 0.2);
  const double c = std::sqrt(0.5);
  for (int k = 0; k < 10000; ++k)
    diag.add(k * 1e-3, Vector2<double>(0.05, 0), tau, Vector2<double>(c * 0.03 - c * 0.04, c * 0.03 + c * 0.04),
             Vector2<double>(2 * c, 2 * c));
  CHECK(diag.result().steady_along == Approx(0.03));
  CHECK(diag.result().steady_cross == Approx(0.04));
  // A target standing still has no direction: neither exists.
  MetricsAccumulator still(1e-3, 10.0, 0.2);
  for (int k = 0; k < 10000; ++k) still.add(k * 1e-3, Vector2<double>(0.05, 0), tau, d, Vector2<double>(0, 0));
  CHECK(std::isnan(still.result().steady_along));
}

TEST_CASE("metrics: the ok threshold is 2% of the distance the target covers in 5 s, at least 5 mm", "[metrics]") {
  CHECK(ok_threshold(0.75) == Approx(0.075));                            // the paper's circle: 3 m at 0.25 rad/s
  CHECK(ok_threshold(std::sqrt(1.25)) == Approx(0.1118).epsilon(1e-3));  // the paper's line
  CHECK(ok_threshold(0.0) == kOkFloor);
  CHECK(ok_threshold(0.01) == kOkFloor);
}
