// Metrics against values computed by hand on a synthetic run.
#include <catch2/catch.hpp>

#include <cmath>

#include "wmr/metrics.hpp"

using namespace wmr;

TEST_CASE("metrics of a synthetic run", "[metrics]") {
  // 10 s at dt = 0.5 ms... use dt = 1 s for hand values: t = 0..9,
  // |e| = t (along x), tau = [t, -2t].
  MetricsAccumulator acc(1.0, 5.0, 5.0, 1.0);
  for (int k = 0; k < 10; ++k) acc.add(double(k), Vector2<double>(k, 0), Vector2<double>(k, -2.0 * k));
  const TrackingMetrics m = acc.result();
  CHECK(m.steps == 10);
  CHECK(m.rms_error == Approx(std::sqrt(285.0 / 10)));   // sum k^2 = 285
  CHECK(m.mean_error_tail == Approx((5 + 6 + 7 + 8 + 9) / 5.0));
  CHECK(m.max_error_after == 9.0);
  CHECK(m.max_torque == 18.0);
  CHECK(m.max_torque_after == 18.0);
  CHECK(m.energy == Approx(5.0 * 285));                   // sum (k^2 + 4k^2) dt
  MetricsAccumulator peak(1.0, 0.0, 0.0, 1.0);
  peak.add(0.0, Vector2<double>(3, 4), Vector2<double>(100, 0));
  peak.add(1.0, Vector2<double>(0, 1), Vector2<double>(1, 0));
  CHECK(peak.result().max_torque == 100.0);
  CHECK(peak.result().max_torque_after == 1.0);
  CHECK(peak.result().max_error_after == 5.0);
}
