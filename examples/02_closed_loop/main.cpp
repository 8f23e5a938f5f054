// 02_closed_loop: the paper's Example 2 (circle) with wmr::ClosedLoop driving
// the slipping plant and the ASMC at 1 kHz for 40 s, then the run's metrics
// (metrics.hpp) as wmr_sim reports them.
#include <wmr/wmr.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using Scalar = double;
  wmr::Asmc<Scalar> asmc;
  if (asmc.init(wmr::paper::asmc_config<Scalar>()) != wmr::ConfigError::None) return 1;
  wmr::ClosedLoop<Scalar, wmr::Asmc<Scalar>> loop(wmr::paper::plant<Scalar>(), asmc, wmr::paper::example2<Scalar>());

  const double dt = wmr::paper::kDt, duration = wmr::paper::kDuration;
  wmr::MetricsAccumulator metrics(dt, duration);
  const long steps = std::lround(duration / dt);
  for (long k = 0; k < steps; ++k) {
    const wmr::StepRecord<Scalar>& r = loop.step();  // measure, control, record from the truth, advance
    metrics.add(r.t, r.e, r.control.tau);
  }
  const wmr::TrackingMetrics m = metrics.result();
  std::printf(
      "02_closed_loop: circle asmc: %s, RMS |e| %.4f m, steady error %.4f m (mean |e| over the last 5 s), "
      "max |tau| %.2f N m (%.2f after 1 s), settled at %.3f s\n",
      wmr::to_string(metrics.outcome(false)), m.rms_error, m.steady_error, m.max_torque, m.max_torque_after,
      m.settle_time);
  return m.steady_error < 0.1 ? 0 : 1;
}
