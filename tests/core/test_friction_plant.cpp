// The friction-limited plant (friction_plant.hpp): its friction law, its
// loads, its agreement with the paper's plant where slip cannot happen, and
// the traction control of traction.hpp acting on it.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "sim_helpers.hpp"

using namespace wmr_test;

namespace {

FrictionPlantConfig<double> floor_of(double mu, bool patch = false) {
  FrictionPlantConfig<double> c;
  c.floor.floor_friction = mu;
  if (patch) {
    c.floor.patch_x0 = 1;
    c.floor.patch_x1 = 2;
  }
  return c;
}

double total_mass(const RobotParameters<double>& p) { return p.m_G + 2 * p.m_W; }

}  // namespace

TEST_CASE("the friction law is tanh(q / s0) mu N along the sliding velocity, saturating at mu N") {
  const double s0 = 0.02;
  double prev = 0;
  for (double q : {1e-9, 1e-7, 1.9e-6, 2.1e-6, 1e-4, 0.005, 0.02, 0.05, 0.2, 1.0, 10.0}) {
    const double f = q * friction_gain(q, s0);  // F / (mu N)
    CHECK(f == Approx(std::tanh(q / s0)).epsilon(1e-12));
    CHECK(f >= prev);  // monotone in the sliding speed (tanh rounds to 1 beyond 19 s0)
    if (q < 0.2) CHECK(f > prev);
    CHECK(f <= 1.0);  // never more than mu N
    prev = f;
  }
  CHECK(0.02 * friction_gain(0.02, s0) == Approx(std::tanh(1.0)));  // 76% of mu N at s0
  CHECK(1.0 * friction_gain(1.0, s0) == Approx(1.0).epsilon(1e-15));
  CHECK(friction_gain(0.0, s0) == Approx(1 / s0));  // the law's slope at rest, finite
}

TEST_CASE("normal loads: the static split, and the torque sum that rears the robot up or noses it over") {
  const RobotParameters<double> p = RobotParameters<double>::table1();
  const double g = 9.81, m = total_mass(p);
  const NormalLoads<double> rest = normal_loads(p, g, 0.0, 0.0);
  CHECK(rest.failure == SupportFailure::None);
  CHECK(rest.caster == Approx(p.m_G * g * p.a / p.caster_front));
  CHECK(rest.right + rest.left + rest.caster == Approx(m * g));
  CHECK(rest.right == Approx(rest.left));
  // The drive torques' reaction unloads the caster: zero at T = m_G g a.
  const double T_up = p.m_G * g * p.a;
  CHECK(normal_loads(p, g, 0.99 * T_up, 0.0).failure == SupportFailure::None);
  CHECK(normal_loads(p, g, 0.99 * T_up, 0.0).caster > 0);
  CHECK(normal_loads(p, g, 1.01 * T_up, 0.0).failure == SupportFailure::RearUp);
  // Braking loads the caster until it carries the whole weight.
  const double T_down = T_up - m * g * p.caster_front;
  REQUIRE(T_down < 0);
  CHECK(normal_loads(p, g, 1.01 * T_down, 0.0).failure == SupportFailure::NoseOver);
  CHECK(normal_loads(p, g, 0.99 * T_down, 0.0).failure == SupportFailure::None);
  // A caster behind catches the rear-up; then the wheels lift when it carries everything.
  RobotParameters<double> q = p;
  q.caster_back = -0.3;
  CHECK(normal_loads(q, g, 1.5 * T_up, 0.0).failure == SupportFailure::None);
  CHECK(normal_loads(q, g, 1.5 * T_up, 0.0).caster == Approx((1.5 * T_up - T_up) / 0.3));
  CHECK(normal_loads(q, g, T_up - m * g * q.caster_back + 1, 0.0).failure == SupportFailure::NoseOver);
  // Cornering moves load to the outer wheel, at most what friction can give.
  const NormalLoads<double> turn = normal_loads(p, g, 0.0, 3.0, 0.8);
  CHECK(turn.right - turn.left == Approx(m * 3.0 * p.r / p.b));
  CHECK(normal_loads(p, g, 0.0, 100.0, 0.8).failure == SupportFailure::None);  // skids before it tips
  CHECK(normal_loads(p, g, 0.0, 100.0).failure == SupportFailure::WheelLift);
}

TEST_CASE("a torque sum above the tipping limit ends the friction plant's support") {
  FrictionPlant<double> plant(floor_of(0.8));
  plant.advance(ControlVector<double>(5, 5));
  CHECK(plant.failure() == SupportFailure::None);
  plant.advance(ControlVector<double>(12, 12));  // 24 N m > m_G g a = 19.6 N m
  CHECK(plant.failure() == SupportFailure::RearUp);
  CHECK(std::string(to_string(plant.failure())).find("reared up") != std::string::npos);
  plant.reset();
  CHECK(plant.failure() == SupportFailure::None);
}

TEST_CASE("a spinning wheel gets at most mu N from the ground") {
  // Opposite torques: no pitch, the robot spins in place; the wheels spin up
  // at (tau - r mu N) / I_W once they slide.
  const FrictionPlantConfig<double> c = floor_of(0.8);
  FrictionPlant<double> plant(c);
  const ControlVector<double> tau(8, -8);
  for (int k = 0; k < 300; ++k) plant.advance(tau);
  const double w0 = plant.state()[state::kPhidotR];
  const Vector3<double> N = plant.normal_loads(tau);
  plant.advance(tau);
  const double accel = (plant.state()[state::kPhidotR] - w0) / c.dt;
  const double slip = -plant.true_exogenous().slip.rate[0];
  REQUIRE(slip > 0.3);  // sliding: tanh(slip / s0) = 1 to 1e-12
  const double expected = (tau[0] - c.robot.r * c.floor.floor_friction * N[0]) / c.robot.I_W;
  CHECK(accel == Approx(expected).epsilon(0.02));  // loads shift a little within the period
}

TEST_CASE("with high friction and small torques the friction plant is the paper's plant with slip off") {
  double err[2] = {0, 0};
  for (int j = 0; j < 2; ++j) {
    FrictionPlantConfig<double> c = floor_of(3);
    c.floor.slip_scale = j == 0 ? 0.02 : 0.01;
    FrictionPlant<double> fp(c);
    SlippingSimulator<double> sp(SlippingWmr<double>(RobotParameters<double>::table1()), 1e-3);
    for (int k = 0; k < 10000; ++k) {
      const double t = k * 1e-3;
      const ControlVector<double> tau(1.0 + 0.5 * std::sin(t), 1.0 - 0.5 * std::cos(0.7 * t));
      fp.advance(tau);
      sp.advance(tau);
    }
    err[j] = (fp.state().head<2>() - sp.state().head<2>()).norm();
    CHECK(std::fabs(fp.state()[2] - sp.state()[2]) < 1e-3);
    CHECK(std::fabs(fp.state()[state::kPhidotR] - sp.state()[state::kPhidotR]) < 0.01);
  }
  CHECK(err[0] < 0.01);  // 4.5 mm over 25 m: the creep of the regularised law
  // The difference is the law's creep: it halves with s0 (first order).
  CHECK(err[1] / err[0] == Approx(0.5).margin(0.1));
}

TEST_CASE("the friction plant's measurement, slip and determinism") {
  FrictionPlantConfig<double> c = floor_of(0.8, true);
  c.disturbance = paper::disturbance<double>();
  FrictionPlant<double> a(c), b(c);
  for (int k = 0; k < 2000; ++k) {
    const ControlVector<double> tau(k < 500 ? 9.0 : 2.0, k < 500 ? 7.0 : 3.0);
    a.advance(tau);
    b.advance(tau);
  }
  CHECK(a.state() == b.state());  // bit for bit
  const Measurement<double> m = a.measure();
  CHECK(m.pose == a.state().head<3>());
  CHECK(m.wheel_rates[0] == a.state()[state::kPhidotR]);
  // The slip observer of traction.hpp reads the plant's true slip from the measurement.
  TractionConfig<double> tc = TractionConfig<double>::from_robot(c.robot, c.dt);
  TractionControl<double> obs;
  obs.observe(tc, m);
  CHECK(obs.slip()[0] == Approx(-a.true_exogenous().slip.rate[0]).margin(1e-12));
  CHECK(obs.slip()[1] == Approx(-a.true_exogenous().slip.rate[1]).margin(1e-12));
}

TEST_CASE("the friction plant refuses what it cannot simulate") {
  FrictionPlantConfig<double> c;
  CHECK(c.check() == ConfigError::None);
  FrictionPlantConfig<double> bad = c;
  bad.robot.I_W = 0;
  CHECK(bad.check() == ConfigError::NegativeInertia);
  bad = c;
  bad.robot.caster_front = 0.1;  // G at a = 0.2 m is ahead of the only caster
  CHECK(bad.check() == ConfigError::CasterSide);
  bad = c;
  bad.floor.patch_friction = 0;
  CHECK(bad.check() == ConfigError::NonPositiveBound);
  bad = c;
  bad.floor.slip_scale = std::nan("");
  CHECK(bad.check() == ConfigError::NonFinite);
}

TEST_CASE("the traction window bounds a spinning wheel, holds its slip, and lets go when it grips") {
  // mu = 0.15 (the patch's): a wheel carries about mu N (r + 2 I_W / (m r)) = 1.7 N m from rest.
  const FrictionPlantConfig<double> c = floor_of(0.15);
  FrictionPlant<double> plant(c);
  const TractionConfig<double> tc = TractionConfig<double>::from_robot(c.robot, c.dt);
  REQUIRE(tc.check() == ConfigError::None);
  TractionControl<double> tcs;
  double max_slip_late = 0;
  bool limited = false, tipped = false;
  for (int k = 0; k < 2000; ++k) {  // 2 s asking 4 N m a wheel
    const Measurement<double> m = plant.measure();
    tcs.observe(tc, m);
    ControlVector<double> tau(4.0, 4.0);
    StepStatus st;
    tcs.limit(tc, tau, st);
    tcs.commit(tau);
    limited = limited || st.has(Fault::TractionLimited);
    tipped = tipped || st.has(Fault::TipLimited);
    plant.advance(tau);
    REQUIRE(plant.failure() == SupportFailure::None);
    if (k >= 1000) max_slip_late = std::max(max_slip_late, std::fabs(tcs.slip()[0]));
  }
  CHECK(limited);
  CHECK(!tipped);  // 8 N m is inside the tipping interval
  CHECK(tcs.window_active(0));
  CHECK(max_slip_late < 2 * tc.slip_target);  // held near the PI loop's target, not spinning up
  // Then a command the ground can carry: the wheel grips and the window is handed back.
  bool released = false;
  for (int k = 0; k < 1000 && !released; ++k) {
    const Measurement<double> m = plant.measure();
    tcs.observe(tc, m);
    ControlVector<double> tau(0.3, 0.3);
    StepStatus st;
    tcs.limit(tc, tau, st);
    tcs.commit(tau);
    plant.advance(tau);
    released = !tcs.window_active(0) && !tcs.window_active(1);
    if (released) {
      CHECK(tau == ControlVector<double>(0.3, 0.3));  // untouched
      CHECK(!st.has(Fault::TractionLimited));
    }
  }
  CHECK(released);
}

TEST_CASE("the tipping limit keeps the torque sum inside the interval and the steering difference") {
  const RobotParameters<double> p = RobotParameters<double>::table1();
  const TractionConfig<double> tc = TractionConfig<double>::from_robot(p, 1e-3);
  const double g = 9.81, up = p.m_G * g * p.a, down = up - total_mass(p) * g * p.caster_front;
  CHECK(tc.tip_high < up);
  CHECK(tc.tip_low > down);
  CHECK(tc.tip_high - tc.tip_low == Approx(0.8 * (up - down)));
  TractionControl<double> tcs;
  ControlVector<double> tau(25, 5);  // under the a-priori cap, 1.5 m g r = 30.9 N m
  StepStatus st;
  tcs.limit(tc, tau, st);
  CHECK(st.has(Fault::TipLimited));
  CHECK(!st.has(Fault::TractionLimited));
  CHECK(tau.sum() == Approx(tc.tip_high));
  CHECK(tau[0] - tau[1] == Approx(20));
  // More than any floor carries is capped at once, before any slip is seen.
  ControlVector<double> spin(400, -400);
  StepStatus st3;
  tcs.limit(tc, spin, st3);
  CHECK(tc.wheel_torque_max == Approx(1.5 * total_mass(p) * g * p.r));
  CHECK(spin == ControlVector<double>(tc.wheel_torque_max, -tc.wheel_torque_max));
  CHECK(st3.has(Fault::TractionLimited));
  CHECK(normal_loads(p, g, tau.sum(), 0.0).failure == SupportFailure::None);
  StepStatus st2;
  ControlVector<double> brake(-25, -25);
  tcs.limit(tc, brake, st2);
  CHECK(brake.sum() == Approx(tc.tip_low));
  CHECK(normal_loads(p, g, brake.sum(), 0.0).failure == SupportFailure::None);
  TractionConfig<double> bad = tc;
  bad.slip_off = bad.slip_on;
  CHECK(bad.check() == ConfigError::BadTraction);
  CHECK(TractionConfig<double>{}.check() == ConfigError::None);  // disabled: nothing to check
}

TEST_CASE("closed loop on the friction plant: every controller tracks the circle with traction control") {
  FrictionPlantConfig<double> c = floor_of(0.8);
  const Trajectory<double> traj = paper::example2<double>();
  // A mu = 0.15 band across the circle where the target is from 10 s to 12 s (wmr_sim's default band).
  c.floor.patch_x0 = std::min(traj(10.0).p[0], traj(12.0).p[0]);
  c.floor.patch_x1 = std::max(traj(10.0).p[0], traj(12.0).p[0]);
  c.disturbance = paper::disturbance<double>();
  const TractionConfig<double> tc = TractionConfig<double>::from_robot(c.robot, c.dt);
  auto run = [&](auto cfg, double bound) {
    cfg.traction = tc;
    using C = std::conditional_t<std::is_same<decltype(cfg), AsmcConfig<double>>::value, Asmc<double>,
                                 FeedbackLinearizationIntegral<double>>;
    REQUIRE(cfg.check() == ConfigError::None);
    ClosedLoop<double, C, FrictionPlant<double>> loop(FrictionPlant<double>(c), C(cfg), traj);
    double sum = 0, max_slip = 0;
    int n = 0;
    for (int k = 0; k < 40000; ++k) {
      const StepRecord<double>& r = loop.step();
      REQUIRE(loop.plant().failure() == SupportFailure::None);
      REQUIRE(r.normal_load.minCoeff() > 0);
      if (k >= 1000) max_slip = std::max(max_slip, r.slip_rate.head<2>().cwiseAbs().maxCoeff());
      if (k >= 35000) {  // the steady error: mean |e| over the last 5 s
        sum += r.e.norm();
        ++n;
      }
    }
    CHECK(sum / n < bound);
    CHECK(max_slip < 0.5);
  };
  run(paper_asmc(), 0.04);  // 24 mm measured
  run(paper_fli(), 0.015);  // 10 mm
}

TEST_CASE("NoTractionControl compiles traction out and changes nothing else") {
  using Compact = Asmc<double, 1, NoTractionControl<double>>;
  Asmc<double> full(paper_asmc());
  Compact compact(paper_asmc());
  REQUIRE(compact.init_status() == ConfigError::None);
  ClosedLoop<double, Asmc<double>> a(paper::plant<double>(), full, paper::example2<double>());
  ClosedLoop<double, Compact> b(paper::plant<double>(), compact, paper::example2<double>());
  for (int k = 0; k < 3000; ++k) REQUIRE(a.step().control.tau == b.step().control.tau);  // bit for bit
  // Asking it for traction control is a configuration error, not a silent no-op.
  AsmcConfig<double> c = paper_asmc();
  c.traction = TractionConfig<double>::from_robot(RobotParameters<double>::table1(), c.dt);
  CHECK(Compact(c).init_status() == ConfigError::BadTraction);
  CHECK(Asmc<double>(c).init_status() == ConfigError::None);
  FeedbackLinearizationConfig<double> f = paper_fl();
  f.traction = c.traction;
  CHECK(FeedbackLinearization<double, NoTractionControl<double>>(f).init_status() == ConfigError::BadTraction);
}

namespace {

/// Table 1's robot with light wheels (I_W / `lighter`, 400: a TurtleBot3's ratio of wheel to body), on the
/// floor of mu `mu` with a mu 0.15 band from x = 0.3 to 0.6 m: a stiff slip mode (RK4 would need
/// 496 substeps at 400) and a stick-slip transition where the wheels cross the band.
FrictionPlantConfig<double> stiff_robot(FrictionIntegrator integrator, int substeps, double mu = 0.8, bool band = true,
                                        bool adaptive = false, double lighter = 400) {
  FrictionPlantConfig<double> c = floor_of(mu);
  if (!adaptive) c.ros2_tolerance = std::numeric_limits<double>::infinity();
  c.robot.I_W /= lighter;
  if (band) {
    c.floor.patch_x0 = 0.3;
    c.floor.patch_x1 = 0.6;
  }
  c.integrator = integrator;
  c.substeps = substeps;
  return c;
}

/// The open-loop state after `seconds` under torques that first spin the wheels on the band, then grip.
StateVector<double> open_loop_state(const FrictionPlantConfig<double>& c, double seconds, double gain = 1) {
  FrictionPlant<double> p(c);
  const int n = static_cast<int>(std::lround(seconds / c.dt));
  for (int k = 0; k < n; ++k) {
    const double t = k * c.dt;
    const double ramp = std::min(1.0, t / 0.05);  // from rest without a step: no initial layer in the slip
    p.advance(gain * ramp * ControlVector<double>(0.8 + 0.6 * std::sin(3 * t), 0.7 + 0.5 * std::cos(2 * t)));
  }
  return p.state();
}

}  // namespace

TEST_CASE("a stiff robot is stepped by ROS2 at 4 substeps a millisecond, Table 1 by RK4 as before") {
  const FrictionPlant<double> table1(floor_of(0.8));
  CHECK_FALSE(table1.implicit());
  CHECK(table1.substeps() == 3);  // RK4: h x rate <= 1
  const FrictionPlant<double> stiff(stiff_robot(FrictionIntegrator::Auto, 0));
  CHECK(stiff.implicit());
  CHECK(stiff.substeps() == 4);
  FrictionPlantConfig<double> slow = stiff_robot(FrictionIntegrator::Auto, 0);
  slow.dt = 0.002;  // at most 0.25 ms a substep
  CHECK(FrictionPlant<double>(slow).substeps() == 8);
  const FrictionPlant<double> rk4(stiff_robot(FrictionIntegrator::Rk4, 0));
  CHECK_FALSE(rk4.implicit());
  CHECK(rk4.substeps() > 300);                    // what explicit RK4 needs for the same robot
  CHECK(stiff.slip_scale() == rk4.slip_scale());  // the friction law itself is not changed
}

TEST_CASE("ROS2 on a stiff robot: stable at 31 times RK4's step, order 2 against a fine RK4 reference") {
  // Wheels I_W / 100 (RK4 needs 124 substeps). Errors of x, y and theta after 1 s open loop against
  // RK4 at 1024 substeps (h x rate = 0.12), for ROS2 at 4 ... 64 substeps (4: h x rate = 31).
  const auto robot = [](FrictionIntegrator i, int n, double mu, bool band) {
    return stiff_robot(i, n, mu, band, false, 100);
  };
  const auto errors = [&robot](double mu, bool band, StateVector<double>& ref) {
    ref = open_loop_state(robot(FrictionIntegrator::Rk4, 1024, mu, band), 1.0);
    REQUIRE(ref.allFinite());
    std::vector<double> e;
    for (int n : {4, 8, 16, 32, 64}) {
      const StateVector<double> x = open_loop_state(robot(FrictionIntegrator::Ros2, n, mu, band), 1.0);
      REQUIRE(x.allFinite());
      e.push_back((x.head<2>() - ref.head<2>()).norm() + std::fabs(x[state::kTheta] - ref[state::kTheta]));
    }
    return e;
  };
  StateVector<double> grip_ref, band_ref;
  // Gripping on a smooth floor: second order (measured ratios 3.6, 3.4, 3.1, 2.9 per halving, the last
  // ones nearer the reference's own error; 2.5e-8 at 4 substeps).
  const std::vector<double> grip = errors(0.3, false, grip_ref);
  CHECK(grip[0] < 5e-8);
  CHECK(grip[0] / grip[1] > 3.3);
  CHECK(grip[1] / grip[2] > 3.3);
  for (std::size_t i = 0; i + 1 < grip.size(); ++i) CHECK(grip[i] / grip[i + 1] > 2.5);
  // Stick and slip across a mu 0.15 band: the friction jumps at its edges, which caps any fixed-step
  // method's order (measured 3.1, 3.3, 3.2, 2.2; 5.0e-6 at 4 substeps).
  const std::vector<double> band = errors(0.8, true, band_ref);
  CHECK(band[0] < 1e-5);
  for (std::size_t i = 0; i + 1 < band.size(); ++i) CHECK(band[i] / band[i + 1] > 2);
  // RK4 at ROS2's 4 substeps is unstable on this robot: its slip mode chatters, bounded only by the
  // law's saturation, and the wheels' slip is nothing like the reference's.
  const StateVector<double> rk4 = open_loop_state(robot(FrictionIntegrator::Rk4, 4, 0.3, false), 1.0);
  const StateVector<double> ros2 = open_loop_state(robot(FrictionIntegrator::Ros2, 4, 0.3, false), 1.0);
  const double slip_rk4 = (rk4.tail<3>() - grip_ref.tail<3>()).norm(),
               slip_ros2 = (ros2.tail<3>() - grip_ref.tail<3>()).norm();
  INFO("slip error RK4 " << slip_rk4 << ", ROS2 " << slip_ros2);  // measured 1.6e-3 and 1.6e-6
  CHECK(!(slip_rk4 < 300 * slip_ros2));
}

TEST_CASE("ROS2 halves its substeps where a wheel breaks loose, and only there") {
  // From rest, 1.5 N m on light wheels that carry about 0.84 N m at mu 0.15: they break loose in the
  // first substep (the Kobuki's first step from a far start, wmr_sim's default line). One control period.
  const auto after = [](FrictionIntegrator integrator, int substeps, bool adaptive) {
    FrictionPlantConfig<double> c = stiff_robot(integrator, substeps, 0.15, false, adaptive);
    FrictionPlant<double> p(c);
    p.advance(ControlVector<double>(1.5, 1.2));
    return std::make_pair(p.state(), p.integration_steps());
  };
  const StateVector<double> ref = after(FrictionIntegrator::Rk4, 4096, false).first;
  const auto [fixed, fixed_steps] = after(FrictionIntegrator::Auto, 0, false);
  const auto [adaptive, adaptive_steps] = after(FrictionIntegrator::Auto, 0, true);
  const double rate_ref = ref[state::kPhidotR];
  INFO("phidot_R after 1 ms: reference " << rate_ref << ", fixed 4 substeps " << fixed[state::kPhidotR] << ", adaptive "
                                         << adaptive[state::kPhidotR] << " in " << adaptive_steps << " steps");
  CHECK(fixed_steps == 4);
  CHECK(std::fabs(fixed[state::kPhidotR] - rate_ref) > 0.05 * std::fabs(rate_ref));  // the linearisation at grip
  CHECK(adaptive[state::kPhidotR] == Approx(rate_ref).epsilon(0.005));
  CHECK(adaptive[state::kPhidotL] == Approx(ref[state::kPhidotL]).epsilon(0.005));
  CHECK(adaptive_steps > 4);
  // Gripping on a smooth floor, no halving: 4 steps a control period.
  FrictionPlantConfig<double> grip = stiff_robot(FrictionIntegrator::Auto, 0, 0.8, false, true);
  FrictionPlant<double> p(grip);
  for (int k = 0; k < 1000; ++k) p.advance(ControlVector<double>(0.3 + 0.1 * std::sin(k * 1e-3), 0.3));
  CHECK(p.integration_steps() <= 4 * 1000 + 40);
}
