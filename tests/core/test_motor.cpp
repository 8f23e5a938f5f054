// The drive motors (motor.hpp, docs/MODEL.md "Actuators"): the torque-speed
// envelope, the plant with motors (the envelope at every RK4 stage, no wheel
// past its no-load speed by its own drive), and without them bit for bit the
// plant of before, the logged wheel torque.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "sim_helpers.hpp"
#include "wmr/motor.hpp"

using namespace wmr;
using namespace wmr_test;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const MotorLimits<double> kXl430{1.5, 6.3879};

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool same_bits(const StateVector<double>& a, const StateVector<double>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 8) == 0;
}

bool same_bits(const Vector2<double>& a, const Vector2<double>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 2) == 0;
}

/// The wheel rates' extremes over a run.
struct Extremes {
  double max = -kInf, min = kInf;
  void add(const StateVector<double>& x) {
    for (int i : {state::kPhidotR, state::kPhidotL}) {
      max = std::max(max, x[i]);
      min = std::min(min, x[i]);
    }
  }
};

}  // namespace

// ---- the torque-speed line ------------------------------------------------

TEST_CASE("motor envelope: the DC motor's torque-speed line", "[motor]") {
  const MotorLimits<double> m{2.0, 10.0};
  const double big = 1e9;
  REQUIRE(m.active());

  SECTION("at rest: +-stall torque, smaller commands pass") {
    CHECK(motor_torque(m, big, 0.0) == 2.0);
    CHECK(motor_torque(m, -big, 0.0) == -2.0);
    CHECK(motor_torque(m, 0.7, 0.0) == 0.7);
    CHECK(motor_torque(m, -1.3, 0.0) == -1.3);
    CHECK(motor_torque(m, 2.0, 0.0) == 2.0);
  }
  SECTION("at half the no-load speed: half the stall torque forward, full braking") {
    CHECK(motor_torque(m, big, 5.0) == 1.0);
    CHECK(motor_torque(m, -big, 5.0) == -2.0);
    CHECK(motor_torque(m, 0.5, 5.0) == 0.5);
    CHECK(motor_torque(m, -1.5, 5.0) == -1.5);
    // Mirrored backwards.
    CHECK(motor_torque(m, -big, -5.0) == -1.0);
    CHECK(motor_torque(m, big, -5.0) == 2.0);
  }
  SECTION("linear in between") {
    for (double u : {0.1, 0.25, 0.6, 0.9}) {
      INFO("omega / omega_0 = " << u);
      CHECK(motor_torque(m, big, u * 10.0) == Approx(2.0 * (1 - u)).epsilon(1e-15));
      CHECK(motor_torque(m, -big, u * 10.0) == -2.0);
      CHECK(motor_torque(m, -big, -u * 10.0) == Approx(-2.0 * (1 - u)).epsilon(1e-15));
    }
  }
  SECTION("at and beyond the no-load speed: no forward torque") {
    CHECK(motor_torque(m, big, 10.0) == 0.0);
    CHECK(motor_torque(m, big, 15.0) == -1.0);  // the back-EMF brakes even at full forward voltage
    CHECK(motor_torque(m, 0.0, 15.0) == -1.0);  // even 0 brakes: the back-EMF exceeds the full voltage
    CHECK(motor_torque(m, -big, 15.0) == -2.0);
    CHECK(motor_torque(m, -big, -10.0) == 0.0);
    CHECK(motor_torque(m, -big, -15.0) == 1.0);
    for (double w : {10.0, 12.0, 19.9, 20.0, 30.0, 1e6}) {
      INFO("omega = " << w);
      CHECK(motor_torque(m, big, w) <= 0.0);
      CHECK(motor_torque(m, -big, -w) >= 0.0);
      CHECK(std::fabs(motor_torque(m, big, w)) <= 2.0);  // never beyond the current limit
    }
  }
  SECTION("pushed beyond twice the no-load speed: the current limit's braking torque") {
    CHECK(motor_torque(m, big, 30.0) == -2.0);
    CHECK(motor_torque(m, -big, 30.0) == -2.0);
    CHECK(motor_torque(m, big, -30.0) == 2.0);
    CHECK(motor_torque(m, big, kInf) == -2.0);
  }
  SECTION("both wheels at once") {
    const ControlVector<double> t = motor_torque(m, ControlVector<double>(big, -big), Vector2<double>(5.0, 5.0));
    CHECK(t[0] == 1.0);
    CHECK(t[1] == -2.0);
  }
}

TEST_CASE("motor envelope: infinity is no limit", "[motor]") {
  const double vals[] = {0.0, -0.0, 1.5, -7.25, 1e300, -1e300, kInf, std::numeric_limits<double>::quiet_NaN()};
  SECTION("none() (the default): every command passes bit for bit") {
    const MotorLimits<double> none = MotorLimits<double>::none();
    CHECK_FALSE(none.active());
    CHECK_FALSE(MotorLimits<double>{}.active());
    for (double tau : vals)
      for (double w : vals) CHECK(same_bits(motor_torque(none, tau, w), tau));
  }
  SECTION("an infinite stall torque is no motor model, whatever the no-load speed") {
    const MotorLimits<double> m{kInf, 6.0};
    CHECK_FALSE(m.active());
    for (double tau : vals) CHECK(same_bits(motor_torque(m, tau, 100.0), tau));
  }
  SECTION("an infinite no-load speed is a pure torque limit") {
    const MotorLimits<double> m{1.5, kInf};
    CHECK(m.active());
    for (double w : {0.0, 10.0, -1e6, 1e300}) {
      CHECK(motor_torque(m, 1e9, w) == 1.5);
      CHECK(motor_torque(m, -1e9, w) == -1.5);
      CHECK(motor_torque(m, 0.25, w) == 0.25);
    }
  }
  SECTION("float") {
    const MotorLimits<float> m = MotorLimits<double>{2.0, 10.0}.cast<float>();
    CHECK(motor_torque(m, 1e9f, 5.0f) == 1.0f);
    CHECK(motor_torque(m, -1e9f, 5.0f) == -2.0f);
    CHECK_FALSE(MotorLimits<double>{}.cast<float>().active());
  }
}

// ---- the plant with motors ------------------------------------------------

TEST_CASE("with motors no wheel passes its no-load speed under a huge constant torque (open loop)", "[motor][plant]") {
  struct Case {
    const char* what;
    RobotParameters<double> robot;
    MotorLimits<double> motor;
  };
  const Case cases[] = {
      {"TurtleBot3 Burger, XL430", turtlebot3(), kXl430},
      {"Table 1, 5 N m / 10 rad/s", RobotParameters<double>::table1(), MotorLimits<double>{5.0, 10.0}}};
  for (const Case& c : cases) {
    const double w0 = c.motor.no_load_speed;
    for (const ControlVector<double>& tau : {ControlVector<double>(1e6, 1e6), ControlVector<double>(-1e6, -1e6)}) {
      INFO(c.what << ", tau = " << tau.transpose());
      SlippingSimulator<double> with(
          SlippingWmr<double>(c.robot, SlipProfile<double>::none(), Disturbance<double>::none(), c.motor));
      SlippingSimulator<double> without(SlippingWmr<double>(c.robot));
      REQUIRE(with.model().has_motor());
      REQUIRE_FALSE(without.model().has_motor());
      Extremes e, e_free;
      for (int k = 0; k < 10000; ++k) {  // 10 s
        with.advance(tau);
        without.advance(tau);
        e.add(with.state());
        if (without.state_finite()) e_free.add(without.state());
      }
      CHECK(e.max <= w0 * (1 + 1e-12));
      CHECK(e.min >= -w0 * (1 + 1e-12));
      // It does get there: the wheels approach the no-load speed.
      const double v1 = with.state()[state::kPhidotR], v2 = with.state()[state::kPhidotL];
      CHECK(std::fabs(v1) > 0.999 * w0);
      CHECK(std::fabs(v2) > 0.999 * w0);
      // Without the motors the same torque spins the wheels far beyond it.
      CHECK(std::max(e_free.max, -e_free.min) > 100 * w0);
    }
  }
}

TEST_CASE("turning on the spot the wheels couple through the platform, and stay bounded", "[motor][plant]") {
  // Opposite torques: M's m12 and the Coriolis term B(w) v (Bc = m_G a r^2/(2b))
  // carry one wheel's drive to the other, so a wheel may pass its no-load
  // speed by the OTHER wheel's drive (docs/MODEL.md, "Actuators"); the
  // current limit's braking keeps both bounded.
  struct Case {
    const char* what;
    RobotParameters<double> robot;
    MotorLimits<double> motor;
  };
  const Case cases[] = {
      {"TurtleBot3 Burger, XL430", turtlebot3(), kXl430},
      {"Table 1, 5 N m / 10 rad/s", RobotParameters<double>::table1(), MotorLimits<double>{5.0, 10.0}}};
  for (const Case& c : cases) {
    INFO(c.what);
    SlippingSimulator<double> sim(
        SlippingWmr<double>(c.robot, SlipProfile<double>::none(), Disturbance<double>::none(), c.motor));
    Extremes e;
    for (int k = 0; k < 10000; ++k) {
      sim.advance(ControlVector<double>(1e6, -1e6));
      e.add(sim.state());
    }
    CHECK(e.max < 2 * c.motor.no_load_speed);
    CHECK(e.min > -2 * c.motor.no_load_speed);
    CHECK(e.max > 0.5 * c.motor.no_load_speed);  // it does turn
  }
}

TEST_CASE("with motors no wheel passes its no-load speed in the closed loop demanding huge torques",
          "[motor][closed_loop]") {
  // The paper's circle (0.75 m/s) is beyond a TurtleBot3's 0.21 m/s: the ASMC
  // with high gains and no torque limit asks for far more than the motors give.
  const RobotParameters<double> p = turtlebot3();
  AsmcConfig<double> cfg = paper::asmc_config<double>(50.0, p);  // Mhat = 50 M: torques ~60x the paper's law
  cfg.K << 60, 60;
  ClosedLoop<double, Asmc<double>> loop(
      SlippingWmr<double>(p, SlipProfile<double>::none(), Disturbance<double>::none(), kXl430), Asmc<double>(cfg),
      paper::example2<double>());
  Extremes e;
  double max_cmd = 0, max_wheel = 0;
  long limited = 0;
  for (int k = 0; k < 10000; ++k) {
    const StepRecord<double>& r = loop.step();
    e.add(loop.state());
    max_cmd = std::max(max_cmd, r.control.tau.cwiseAbs().maxCoeff());
    max_wheel = std::max(max_wheel, r.tau_wheel.cwiseAbs().maxCoeff());
    // The logged torque is the envelope at the state of t_k.
    const ControlVector<double> want =
        motor_torque(kXl430, r.control.tau, Vector2<double>(r.x.segment<2>(state::kPhidotR)));
    REQUIRE(same_bits(r.tau_wheel, want));
    if (!same_bits(r.tau_wheel, r.control.tau)) ++limited;
  }
  REQUIRE(loop.state_finite());
  CHECK(max_cmd > 100 * kXl430.stall_torque);  // the controller asked for huge torques
  CHECK(max_wheel <= kXl430.stall_torque);
  CHECK(limited > 1000);
  CHECK(e.max <= kXl430.no_load_speed * (1 + 1e-12));
  CHECK(e.min >= -kXl430.no_load_speed * (1 + 1e-12));
  CHECK(e.max > 0.99 * kXl430.no_load_speed);  // it drives at the motors' limit
}

TEST_CASE("the motor acts at every RK4 stage: the step equals RK4 on the envelope of the stage state",
          "[motor][plant]") {
  // A hand-written system: the held command through the envelope at each
  // stage's wheel rates, into the plant without motors.
  struct ByHand {
    SlippingWmr<double> raw;
    MotorLimits<double> m;
    ControlVector<double> tau = ControlVector<double>::Zero();
    void operator()(const StateVector<double>& x, StateVector<double>& dxdt, double t) noexcept {
      raw.set_torque(motor_torque(m, tau, Vector2<double>(x.segment<2>(state::kPhidotR))));
      raw(x, dxdt, t);
    }
  };
  const double dt = 1e-3;
  const MotorLimits<double> m{5.0, 10.0};
  ByHand sys{paper_plant(), m};
  sys.raw.set_stage_shift(dt / 2);
  Rk4<StateVector<double>> rk4;
  StateVector<double> x = StateVector<double>::Zero();
  SlippingSimulator<double> sim(
      SlippingWmr<double>(paper::robot<double>(), paper::slip<double>(), paper::disturbance<double>(), m), dt);
  for (std::int64_t k = 0; k < 20000; ++k) {
    const double t = static_cast<double>(k) * dt;
    sys.tau = ControlVector<double>(40 * std::sin(0.3 * t) + 3, 40 * std::cos(0.2 * t));
    REQUIRE(same_bits(sim.true_wheel_torque(sys.tau),
                      motor_torque(m, sys.tau, Vector2<double>(x.segment<2>(state::kPhidotR)))));
    sim.advance(sys.tau);
    rk4.do_step(sys, x, t, dt, static_cast<double>(k + 1) * dt);
    REQUIRE(same_bits(sim.state(), x));
  }
  CHECK(x.segment<2>(state::kPhidotR).cwiseAbs().maxCoeff() > 5.0);  // the envelope's slope mattered
}

TEST_CASE("with motors the true f(x) of eq. (23) sees the torque the wheels get", "[motor][plant]") {
  const MotorLimits<double> m{5.0, 10.0};
  SlippingSimulator<double> sim(
      SlippingWmr<double>(paper::robot<double>(), paper::slip<double>(), paper::disturbance<double>(), m));
  for (int k = 0; k < 3000; ++k) sim.advance(ControlVector<double>(50, 20));
  const ControlVector<double> cmd(50, -50);
  const ControlVector<double> got = sim.true_wheel_torque(cmd);
  CHECK(got.cwiseAbs().maxCoeff() <= 5.0);
  CHECK(same_bits(sim.true_wheel_acceleration(cmd),
                  sim.model().wheel_acceleration(sim.state(), sim.true_exogenous(), got)));
}

// ---- without motors: the plant of before, bit for bit -----------------------

TEST_CASE("without motors the plant is bit-identical to one without the motor argument", "[motor][plant]") {
  const double dt = 1e-3;
  const SlippingWmr<double> plain(paper::robot<double>(), paper::slip<double>(), paper::disturbance<double>());
  const MotorLimits<double> offs[] = {MotorLimits<double>::none(), MotorLimits<double>{kInf, kInf},
                                      MotorLimits<double>{kInf, 6.0}};
  for (const MotorLimits<double>& off : offs) {
    INFO("stall " << off.stall_torque << ", no-load " << off.no_load_speed);
    SlippingSimulator<double> a(plain, dt);
    SlippingSimulator<double> b(
        SlippingWmr<double>(paper::robot<double>(), paper::slip<double>(), paper::disturbance<double>(), off), dt);
    REQUIRE_FALSE(b.model().has_motor());
    for (int k = 0; k < 20000; ++k) {
      const double t = k * dt;
      const ControlVector<double> tau(200 * std::sin(0.7 * t), 150 * std::cos(0.3 * t) + 40);
      REQUIRE(same_bits(b.true_wheel_torque(tau), tau));
      REQUIRE(same_bits(a.true_wheel_acceleration(tau), b.true_wheel_acceleration(tau)));
      a.advance(tau);
      b.advance(tau);
      REQUIRE(same_bits(a.state(), b.state()));
    }
  }
}

TEST_CASE("without motors the closed loop logs the commanded torque as the wheels' and runs as before",
          "[motor][closed_loop]") {
  ClosedLoop<double, Asmc<double>> a(paper_plant(), Asmc<double>(paper_asmc()), paper::example2<double>());
  ClosedLoop<double, Asmc<double>> b(SlippingWmr<double>(paper::robot<double>(), paper::slip<double>(),
                                                         paper::disturbance<double>(), MotorLimits<double>::none()),
                                     Asmc<double>(paper_asmc()), paper::example2<double>());
  for (int k = 0; k < 20000; ++k) {
    const StepRecord<double> ra = a.step();
    const StepRecord<double>& rb = b.step();
    REQUIRE(same_bits(ra.tau_wheel, ra.control.tau));
    REQUIRE(same_bits(rb.tau_wheel, rb.control.tau));
    REQUIRE(same_bits(ra.control.tau, rb.control.tau));
    REQUIRE(same_bits(ra.x, rb.x));
    REQUIRE(same_bits(ra.f, rb.f));
  }
}

TEST_CASE("a plant without true_wheel_torque: the loop logs the command", "[motor][closed_loop]") {
  struct Forwarding {  // the plant interface only, no true_wheel_torque
    using Scalar = double;
    SlippingSimulator<double> inner;
    Measurement<double> measure() noexcept { return inner.measure(); }
    void advance(const ControlVector<double>& tau) noexcept { inner.advance(tau); }
    double time() const noexcept { return inner.time(); }
    std::int64_t steps() const noexcept { return inner.steps(); }
    double dt() const noexcept { return inner.dt(); }
    void reset(const StateVector<double>& x0) noexcept { inner.reset(x0); }
    const StateVector<double>& state() const noexcept { return inner.state(); }
    Measurement<double> true_measurement() noexcept { return inner.true_measurement(); }
    Vector2<double> true_heading() noexcept { return inner.true_heading(); }
    const ExogenousSample<double>& true_exogenous() noexcept { return inner.true_exogenous(); }
    Vector2<double> true_wheel_acceleration(const ControlVector<double>& tau) noexcept {
      return inner.true_wheel_acceleration(tau);
    }
    const RobotParameters<double>& parameters() const noexcept { return inner.parameters(); }
  };
  static_assert(is_plant_v<Forwarding> && !has_true_wheel_torque_v<Forwarding>);
  static_assert(has_true_wheel_torque_v<SlippingSimulator<double>> &&
                has_true_wheel_torque_v<SlippingSimulator<float>>);
  ClosedLoop<double, Asmc<double>, Forwarding> loop(Forwarding{paper::plant<double>()}, Asmc<double>(paper_asmc()),
                                                    paper::example2<double>());
  for (int k = 0; k < 100; ++k) {
    const StepRecord<double>& r = loop.step();
    REQUIRE(same_bits(r.tau_wheel, r.control.tau));
  }
}

TEST_CASE("float plant with motors", "[motor][float]") {
  const MotorLimits<float> m{1.5f, 6.3879f};
  SlippingSimulator<float> sim(
      SlippingWmr<float>(turtlebot3().cast<float>(), SlipProfile<float>::none(), Disturbance<float>::none(), m));
  float vmax = 0;
  for (int k = 0; k < 5000; ++k) {
    sim.advance(ControlVector<float>(1e5f, 1e5f));
    vmax = std::max(vmax, sim.state().segment<2>(state::kPhidotR).maxCoeff());
  }
  CHECK(vmax <= 6.3879f * (1 + 1e-5f));
  CHECK(vmax > 0.99f * 6.3879f);
}

TEST_CASE("motor_speed_scale: the factor that brings a wheel-rate command within a share of the no-load speed",
          "[motor]") {
  const Vector2<double> v(10.0, -4.0);
  CHECK(motor_speed_scale(MotorLimits<double>::none(), v, 0.9) == 1.0);      // no motor: 1
  CHECK(motor_speed_scale(kXl430, Vector2<double>(5.0, -5.0), 0.9) == 1.0);  // within 0.9 x 6.3879
  CHECK(motor_speed_scale(kXl430, v, 0.9) == Approx(0.9 * 6.3879 / 10.0).epsilon(1e-15));
  CHECK(motor_speed_scale(kXl430, Vector2<double>(1.0, -kInf), 0.9) == 1.0);  // not finite: untouched
  CHECK(motor_speed_scale(kXl430, Vector2<double>(std::nan(""), 1.0), 0.9) == 1.0);
  CHECK(motor_speed_scale(MotorLimits<double>{1.5, kInf}, v, 0.9) == 1.0);  // no fall-off: no cap
}
