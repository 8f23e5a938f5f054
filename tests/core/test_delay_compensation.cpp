// The delay compensator (include/wmr/delay_compensation.hpp, docs/MODEL.md 15)
// against the undelayed loop: with a measurement and an actuation delay it must
// close most of the gap the delay opens, also with the delay it assumes off by
// one period and by 25%; with no delay it changes nothing, bit for bit.
#include "wmr/delay_compensation.hpp"

#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>

#include "wmr/asmc.hpp"
#include "wmr/closed_loop.hpp"
#include "wmr/metrics.hpp"
#include "wmr/paper.hpp"

using namespace wmr;

namespace {

/// README's improved settings (K 24, Lambda 1, Gamma 5, sigma 3, input scales 1 1 0.01 0.01, tau_max 20):
/// a loop whose steady error (0.3 mm on the line) a delay visibly spoils.
AsmcConfig<double> improved() {
  AsmcConfig<double> c = paper::asmc_config<double>();
  c.K << 24, 24;
  c.tracking.Lambda << 1, 1;
  c.Gamma = 5;
  c.sigma = 3;
  c.input_scale[2] = c.input_scale[3] = 0.01;
  c.tau_max = 20;
  return c;
}

/// The steady error (mean |e| over the last 5 s of 40 s) on `traj` with a measurement
/// delay of `dm` and an actuation delay of `da` periods, the compensator assuming
/// `assumed_m`, `assumed_a` (negative: no compensator).
double steady(const Trajectory<double>& traj, int dm, int da, int assumed_m, int assumed_a) {
  using Loop = ClosedLoop<double, Asmc<double>>;
  auto loop = std::make_unique<Loop>(paper::plant<double>(), Asmc<double>(improved()), traj);
  loop->set_actuation_delay(da);
  auto comp = std::make_unique<DelayCompensator<double, 256>>();
  DelayCompensationConfig<double> dc;
  dc.measurement_delay = assumed_m < 0 ? 0 : assumed_m;
  dc.actuation_delay = assumed_a < 0 ? 0 : assumed_a;
  REQUIRE(comp->init(dc) == ConfigError::None);
  std::array<Measurement<double>, 257> ring{};
  MetricsAccumulator acc(1e-3, 40.0);
  for (std::int64_t k = 0; k < 40000; ++k) {
    const StepRecord<double>& r = loop->step(
        [&](std::int64_t kk, Measurement<double>& m) noexcept {
          ring[static_cast<std::size_t>(kk % 257)] = m;
          if (dm > 0) m = ring[static_cast<std::size_t>((kk >= dm ? kk - dm : 0) % 257)];
          comp->predict(m);
        },
        [&](std::int64_t, TrajectoryPoint<double>& ref) noexcept { comp->ahead(ref); });
    comp->sent(r.control.tau);
    acc.add(r.t, r.e, r.control.tau);
  }
  return acc.result().steady_error;
}

}  // namespace

TEST_CASE("no delay: the compensator changes nothing, bit for bit") {
  DelayCompensator<double, 8> c;
  REQUIRE(c.init(DelayCompensationConfig<double>{}) == ConfigError::None);
  CHECK_FALSE(c.active());
  Measurement<double> m;
  m.pose << 1, 2, 0.3;
  m.pose_rate << 0.4, 0.5, 0.6;
  m.wheel_rates << 7, 8;
  const Measurement<double> before = m;
  c.predict(m);
  CHECK(m.pose == before.pose);
  CHECK(m.pose_rate == before.pose_rate);
  CHECK(m.wheel_rates == before.wheel_rates);
  TrajectoryPoint<double> ref = paper::example2<double>()(1.0), ref0 = ref;
  c.ahead(ref);
  CHECK(ref.p == ref0.p);
  CHECK(ref.pd == ref0.pd);
}

TEST_CASE("the prediction: the nominal model's state after the torques sent, the target ahead by its derivatives") {
  // No disturbance estimate, a robot at rest, 10 periods of a constant torque already sent:
  // the wheels gain dt Mhat^-1 tau per period.
  DelayCompensator<double, 32> c;
  DelayCompensationConfig<double> dc;
  dc.measurement_delay = 6;
  dc.actuation_delay = 4;
  dc.disturbance_bandwidth = 0;
  REQUIRE(c.init(dc) == ConfigError::None);
  const ControlVector<double> tau(1.0, 1.0);
  for (int k = 0; k < 10; ++k) c.sent(tau);
  Measurement<double> m;  // at rest at the origin
  c.predict(m);
  const Matrix2<double> Mhat = 0.8 * ReducedDynamics<double>::from(RobotParameters<double>::table1()).M();
  Matrix2<double> Minv;
  REQUIRE(invert2(Mhat, Minv));
  const Vector2<double> v = 10 * 1e-3 * (Minv * tau);  // no yaw, no Coriolis term
  CHECK(m.wheel_rates[0] == Approx(v[0]).epsilon(1e-12));
  CHECK(m.wheel_rates[1] == Approx(v[1]).epsilon(1e-12));
  CHECK(m.pose[2] == Approx(0).margin(1e-15));  // straight: equal wheels
  // Forward distance: sum over the horizon of the speed at each period's start.
  double x = 0;
  for (int j = 0; j < 10; ++j) x += 1e-3 * 0.15 * (j * 1e-3 * (Minv * tau)[0]);
  CHECK(m.pose[0] == Approx(x).epsilon(1e-9));
  // The target 4 ms ahead, to third order.
  const Trajectory<double> circle = paper::example2<double>();
  TrajectoryPoint<double> ref = circle(10.0);
  c.ahead(ref);
  const TrajectoryPoint<double> later = circle(10.004);
  CHECK((ref.p - later.p).norm() < 1e-8);
  CHECK((ref.pd - later.pd).norm() < 1e-5);
}

TEST_CASE("closed loop: a 20 ms delay's gap is mostly closed, also with the delay assumed off by 1 period or 25%") {
  for (const Trajectory<double>& traj : {paper::example1<double>(), paper::example2<double>()}) {
    const double none = steady(traj, 0, 0, -1, -1);
    const double delayed = steady(traj, 20, 0, -1, -1);
    const double compensated = steady(traj, 20, 0, 20, 0);
    INFO("steady error: no delay " << none << " m, 20 ms " << delayed << " m, compensated " << compensated << " m");
    REQUIRE(delayed > 10 * none);                              // the delay does spoil it (0.3 -> 22 mm on the line)
    CHECK(compensated <= 2 * none);                            // issue 22's goal: at most twice
    CHECK((delayed - compensated) >= 0.9 * (delayed - none));  // most of the gap
    for (int assumed : {19, 21, 15, 25}) {
      const double off = steady(traj, 20, 0, assumed, 0);
      INFO("assumed " << assumed << " periods: " << off << " m");
      CHECK((delayed - off) >= 0.5 * (delayed - none));
    }
    // Half of it in the actuators: the same horizon, the target ahead.
    const double split = steady(traj, 10, 10, -1, -1), split_c = steady(traj, 10, 10, 10, 10);
    INFO("10 + 10 ms: " << split << " m, compensated " << split_c << " m");
    CHECK(split_c <= 2 * none);
    CHECK(split_c < split);
  }
}
