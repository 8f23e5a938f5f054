// The sampled-data loop: t_k from the integer step count, zero-order hold over
// one RK4 step, bit-identical reruns, the logged true f of eq. (23), the
// plant interface (SlippingSimulator against the hand-written sequence, a
// wrapping plant) and the logged e from the plant's truth under measurement faults.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#include "sim_helpers.hpp"

using namespace wmr_test;

TEST_CASE("t_k = k dt exactly, for a long run", "[closed_loop]") {
  ClosedLoop<double, FeedbackLinearization<double>> loop(paper_plant(), FeedbackLinearization<double>(paper_fl()),
                                                         Trajectory<double>::circle());
  for (long k = 0; k < 20000; ++k) REQUIRE(loop.step().t == static_cast<double>(k) * 1e-3);
  CHECK(loop.steps() == 20000);
  CHECK(loop.time() == 20.0);
}

TEST_CASE("two runs give bit-identical records", "[closed_loop]") {
  auto make = [] {
    return ClosedLoop<double, Asmc<double>>(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::line());
  };
  auto a = make(), b = make();
  for (long k = 0; k < 5000; ++k) {
    const auto& ra = a.step();
    const auto& rb = b.step();
    REQUIRE(std::memcmp(ra.x.data(), rb.x.data(), sizeof(double) * 8) == 0);
    REQUIRE(std::memcmp(ra.control.tau.data(), rb.control.tau.data(), sizeof(double) * 2) == 0);
  }
  // reset() restarts the same run.
  a.reset();
  auto c = make();
  for (long k = 0; k < 100; ++k) REQUIRE(a.step().x == c.step().x);
}

TEST_CASE("the torque is held over the step: the plant sees tau_k from t_k to t_k+1", "[closed_loop]") {
  ClosedLoop<double, Asmc<double>> loop(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::circle());
  for (int k = 0; k < 10; ++k) {
    const auto& r = loop.step();
    CHECK(loop.plant().torque() == r.control.tau);
  }
}

TEST_CASE("logged true f satisfies s' = h Mhat^-1 tau + f (finite differences at small dt)", "[closed_loop]") {
  const double dt = 1e-4;  // finer than 1 ms so the forward difference of s is accurate
  AsmcConfig<double> cfg = paper_asmc();
  cfg.dt = dt;
  ClosedLoop<double, Asmc<double>> loop(paper_plant(), Asmc<double>(cfg), Trajectory<double>::circle(), dt);
  double worst = 0, scale = 0;
  StepRecord<double> prev = loop.step();
  Matrix2<double> h_prev = loop.truth().tracking().h;
  for (long k = 1; k < 100000; ++k) {
    const StepRecord<double> r = loop.step();
    if (prev.t > 2.0 && k % 97 == 0) {
      const Vector2<double> sdot_fd = (r.s - prev.s) / dt;
      const Vector2<double> pred = h_prev * (loop.controller().M_hat_inverse() * prev.control.tau) + prev.f;
      worst = std::max(worst, (sdot_fd - pred).norm());
      scale = std::max(scale, pred.norm());
    }
    prev = r;
    h_prev = loop.truth().tracking().h;
  }
  INFO("worst |s'_fd - (h Mhat^-1 tau + f)| = " << worst << ", max |s'| " << scale);
  CHECK(scale > 0.1);
  CHECK(worst < 0.02 * scale);
}

// ---- the plant and controller interfaces ------------------------------------

static_assert(is_plant_v<SlippingSimulator<double>> && is_plant_v<SlippingSimulator<float>>);
static_assert(!is_plant_v<SlippingWmr<double>>, "the model alone is not a plant: no step count, no advance()");
static_assert(!is_plant_v<int>);
static_assert(is_controller_v<Asmc<double>, double> && is_controller_v<Asmc<float, 4>, float>);
static_assert(is_controller_v<FeedbackLinearization<double>, double>);
static_assert(!is_controller_v<SlippingSimulator<double>, double>);

namespace {

/// A plant that wraps another and forwards every call (a later plant, a motor
/// model in front of the wheels, has this shape): counts the periods it advanced.
struct CountingPlant {
  using Scalar = double;
  SlippingSimulator<double> inner;
  long advanced = 0;

  Measurement<double> measure() noexcept { return inner.measure(); }
  void advance(const ControlVector<double>& tau) noexcept {
    ++advanced;
    inner.advance(tau);
  }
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
static_assert(check_plant<CountingPlant>());

bool same_bits(const Vector2<double>& a, const Vector2<double>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 2) == 0;
}

}  // namespace

TEST_CASE("SlippingSimulator's measure()/advance() reproduce the hand-written loop bit for bit", "[closed_loop]") {
  // The sequence ClosedLoop and the firmware used to spell out: stage shift
  // dt/2, measurement from the state at t_k = k dt, RK4 with t_next = (k+1) dt.
  const double dt = paper::kDt;
  SlippingWmr<double> model = paper_plant();
  model.set_stage_shift(dt / 2);
  Rk4<StateVector<double>> rk4;
  StateVector<double> x = StateVector<double>::Zero();
  SlippingSimulator<double> sim = paper::plant<double>();
  Asmc<double> ca(paper_asmc()), cb(paper_asmc());
  const Trajectory<double> tr = paper::example2<double>();
  ControlOutput<double> oa, ob;
  for (std::int64_t k = 0; k < 20000; ++k) {
    const double t = static_cast<double>(k) * dt;
    REQUIRE(sim.time() == t);
    REQUIRE(sim.steps() == k);
    Measurement<double> m;
    m.pose = x.head<3>();
    m.pose_rate = model.pose_rate(x, t);
    m.wheel_rates = x.segment<2>(state::kPhidotR);
    const Measurement<double> ms = sim.measure();
    REQUIRE(std::memcmp(ms.pose.data(), m.pose.data(), sizeof(double) * 3) == 0);
    REQUIRE(std::memcmp(ms.pose_rate.data(), m.pose_rate.data(), sizeof(double) * 3) == 0);
    REQUIRE(same_bits(ms.wheel_rates, m.wheel_rates));
    ca.step(m, tr(t), oa);
    cb.step(ms, tr(t), ob);
    model.set_torque(oa.tau);
    rk4.do_step(model, x, t, dt, static_cast<double>(k + 1) * dt);
    sim.advance(ob.tau);
    REQUIRE(std::memcmp(sim.state().data(), x.data(), sizeof(double) * 8) == 0);
  }
  // reset(x0) starts over from a given start state.
  StateVector<double> x0 = StateVector<double>::Zero();
  x0[state::kTheta] = 0.3;
  sim.reset(x0);
  CHECK(sim.steps() == 0);
  CHECK(sim.state() == x0);
}

TEST_CASE("a plant wrapping the simulator plugs into ClosedLoop and gives the same records", "[closed_loop]") {
  ClosedLoop<double, Asmc<double>> a(paper::plant<double>(), Asmc<double>(paper_asmc()), paper::example2<double>());
  ClosedLoop<double, Asmc<double>, CountingPlant> b(CountingPlant{paper::plant<double>()}, Asmc<double>(paper_asmc()),
                                                    paper::example2<double>());
  for (long k = 0; k < 3000; ++k) {
    const StepRecord<double>& ra = a.step();
    const StepRecord<double>& rb = b.step();
    REQUIRE(std::memcmp(ra.x.data(), rb.x.data(), sizeof(double) * 8) == 0);
    REQUIRE(same_bits(ra.e, rb.e));
    REQUIRE(same_bits(ra.f, rb.f));
  }
  CHECK(b.plant().advanced == 3000);
}

namespace {

/// The least a controller is (issue 21 item 5): step() and reset() only; no config, no kEstimatesF,
/// no weight_norm(). A constant torque, counting its steps.
struct BareController {
  double torque = 0.5;
  long steps = 0;
  StepStatus step(const Measurement<double>&, const TrajectoryPoint<double>&, ControlOutput<double>& out) noexcept {
    ++steps;
    out.tau = ControlVector<double>::Constant(torque);
    return StepStatus{};
  }
  void reset() noexcept { steps = 0; }
};

}  // namespace

static_assert(is_controller_v<BareController, double>);
static_assert(!estimates_f_v<BareController> && estimates_f_v<Asmc<double>>);

TEST_CASE("a controller with only step() and reset() runs: no weights logged as 0, the paper's C and Lambda",
          "[closed_loop]") {
  ClosedLoop<double, BareController> bare(paper_plant(), BareController{}, Trajectory<double>::circle());
  for (int k = 0; k < 500; ++k) {
    const StepRecord<double>& r = bare.step();
    REQUIRE(r.control.tau == ControlVector<double>::Constant(0.5));
    REQUIRE(r.weight_norm == 0);
    REQUIRE(r.f == Vector2<double>::Zero());
    REQUIRE(std::isfinite(r.e.norm()));
  }
  CHECK(bare.controller().steps == 500);
  CHECK(bare.truth().config().C == TrackingConfig<double>{}.C);
  CHECK(weight_norm_of<double>(Asmc<double>(paper_asmc())) == Asmc<double>(paper_asmc()).weight_norm());
  CHECK(tracking_config_of<double>(BareController{}).Lambda == TrackingConfig<double>{}.Lambda);
}

namespace {

/// The least a plant is (issue 21 item 5): measure, advance, time, steps, dt, reset, state; no truth.
struct BarePlant {
  using Scalar = double;
  SlippingSimulator<double> inner;
  Measurement<double> measure() noexcept { return inner.measure(); }
  void advance(const ControlVector<double>& tau) noexcept { inner.advance(tau); }
  double time() const noexcept { return inner.time(); }
  std::int64_t steps() const noexcept { return inner.steps(); }
  double dt() const noexcept { return inner.dt(); }
  void reset(const StateVector<double>& x0) noexcept { inner.reset(x0); }
  StateVector<double> state() const noexcept { return inner.state(); }
};

}  // namespace

static_assert(check_plant<BarePlant>() && !has_truth_v<BarePlant> && has_truth_v<SlippingSimulator<double>>);

TEST_CASE("a plant without the truth runs: e and s from its measurement, f NaN (no true wheel accelerations)",
          "[closed_loop]") {
  ClosedLoop<double, Asmc<double>> full(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::circle());
  ClosedLoop<double, Asmc<double>, BarePlant> bare(BarePlant{SlippingSimulator<double>(paper_plant(), 1e-3)},
                                                   Asmc<double>(paper_asmc()), Trajectory<double>::circle());
  for (int k = 0; k < 2000; ++k) {
    const StepRecord<double>& a = full.step();
    const StepRecord<double>& b = bare.step();
    REQUIRE(same_bits(a.control.tau, b.control.tau));  // the controller sees the same
    REQUIRE((a.e - b.e).norm() <= 1e-12);              // the truth's e and s: the measurement is exact
    REQUIRE((a.s - b.s).norm() <= 1e-9);
    REQUIRE(std::isnan(b.f[0]));
  }
}

TEST_CASE("exact measurement: the logged e and s from the truth equal the controller's bit for bit", "[closed_loop]") {
  ClosedLoop<double, Asmc<double>> asmc(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::circle());
  ClosedLoop<double, FeedbackLinearization<double>> fl(paper_plant(), FeedbackLinearization<double>(paper_fl()),
                                                       Trajectory<double>::figure_eight());
  for (long k = 0; k < 20000; ++k) {
    const StepRecord<double>& ra = asmc.step();
    REQUIRE(same_bits(ra.e, asmc.controller().tracking().e));
    REQUIRE(same_bits(ra.s, asmc.controller().tracking().s));
    const StepRecord<double>& rf = fl.step();
    REQUIRE(same_bits(rf.e, fl.controller().tracking().e));
    REQUIRE(same_bits(rf.s, fl.controller().tracking().s));
  }
}

namespace {

/// |p_D - p_P| with P from the plant's true state (independent of the loop's code).
double true_distance(const StepRecord<double>& r, double C) {
  const Vector2<double> p_P(r.x[state::kX] + C * std::cos(r.x[state::kTheta]),
                            r.x[state::kY] + C * std::sin(r.x[state::kTheta]));
  return (r.ref.p - p_P).norm();
}

}  // namespace

TEST_CASE("a 1 m pose offset seen by the controller: the logged |e| is the true |p_D - p_P|", "[closed_loop][faults]") {
  ClosedLoop<double, Asmc<double>> loop(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::circle());
  // A 20 ms localisation glitch at 10 s (held for long, a 1 m offset is a
  // wrong target the loop follows away until h turns singular: it diverges).
  const std::int64_t on = 10000, off = 10020;
  auto offset = [&](std::int64_t k, Measurement<double>& m) {
    if (k >= on && k < off) m.pose[0] += 1.0;
  };
  double largest_view_gap = 0;
  for (std::int64_t k = 0; k < 12000; ++k) {
    const StepRecord<double>& r = loop.step(offset);
    REQUIRE(r.e.norm() < 3.0);
    const double truth = true_distance(r, paper::kC);
    REQUIRE(r.e.norm() == Approx(truth).margin(1e-12));
    REQUIRE((r.ref.p - r.p_P).norm() == Approx(truth).margin(1e-12));
    // The controller's own e is of the offset pose: about 1 m away from the truth.
    const double gap = (loop.controller().tracking().e - r.e).norm();
    if (k >= on && k < off) {
      REQUIRE(gap == Approx(1.0).margin(1e-9));  // a rotation of the 1 m offset into the body frame
      largest_view_gap = std::max(largest_view_gap, gap);
    } else {
      REQUIRE(gap == 0.0);
    }
  }
  CHECK(largest_view_gap > 0.99);
}

TEST_CASE("NaN pose for 5 steps: the logged e stays the true one (not the controller's stale view)",
          "[closed_loop][faults]") {
  ClosedLoop<double, Asmc<double>> loop(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::line());
  const std::int64_t on = 3000, off = 3005;
  auto nan_pose = [&](std::int64_t k, Measurement<double>& m) {
    if (k >= on && k < off) m.pose.setConstant(std::numeric_limits<double>::quiet_NaN());
  };
  Vector2<double> stale = Vector2<double>::Zero();
  for (std::int64_t k = 0; k < 4000; ++k) {
    const StepRecord<double>& r = loop.step(nan_pose);
    REQUIRE(r.e.allFinite());
    REQUIRE(r.e.norm() == Approx(true_distance(r, paper::kC)).margin(1e-12));
    if (k == on - 1) stale = loop.controller().tracking().e;
    if (k >= on && k < off) {
      REQUIRE(r.control.status.has(Fault::NonFiniteInput));
      REQUIRE(loop.controller().tracking().e == stale);  // the controller's view is frozen ...
      REQUIRE_FALSE(r.e == stale);                       // ... the log is not
    }
  }
}

TEST_CASE("the truth takes b and r from the plant, C and Lambda from the controller", "[closed_loop]") {
  RobotParameters<double> robot = paper::robot<double>();
  robot.b = 0.31;  // the real robot is a little wider than the controller believes
  robot.r = 0.152;
  AsmcConfig<double> cfg = paper_asmc();
  cfg.tracking.C = 0.45;
  cfg.tracking.Lambda << 2.5, 2;
  cfg.tracking.zeta_dot_source = ZetaDotSource::Encoders;
  ClosedLoop<double, Asmc<double>> loop(SlippingWmr<double>(robot), Asmc<double>(cfg), Trajectory<double>::circle());
  const TrackingConfig<double>& t = loop.truth().config();
  CHECK(t.b == 0.31);
  CHECK(t.r == 0.152);
  CHECK(t.C == 0.45);
  CHECK(t.Lambda == Vector2<double>(2.5, 2));
  CHECK(t.zeta_dot_source == ZetaDotSource::PoseRate);  // the true zeta_dot, whatever the controller uses
  for (int k = 0; k < 5000; ++k) {
    const StepRecord<double>& r = loop.step();
    REQUIRE(r.e.norm() < 5.0);
    REQUIRE(r.e.norm() == Approx(true_distance(r, 0.45)).margin(1e-12));
    // s from the true zeta_dot: e' + Lambda e with e' = zeta_dot of the true pose rate
    const Vector2<double> zd = loop.truth().tracking().zeta_dot;
    REQUIRE(r.s[0] == zd[0] + 2.5 * r.e[0]);
    REQUIRE(r.s[1] == zd[1] + 2 * r.e[1]);
  }
}

TEST_CASE("RK4's first stage is the true wheel acceleration at t_k, bit for bit, with and without motors",
          "[closed_loop]") {
  MotorLimits<double> motor;
  motor.stall_torque = 4.0;
  motor.no_load_speed = 20.0;
  for (const MotorLimits<double>& m : {MotorLimits<double>::none(), motor}) {
    SlippingWmr<double> model(RobotParameters<double>::table1(), SlipProfile<double>::paper(),
                              Disturbance<double>::paper(), m);
    SlippingSimulator<double> sim(model, 0.001);
    for (int k = 0; k < 3000; ++k) {
      const ControlVector<double> tau(6.0 * std::sin(0.01 * k), 5.0 * std::cos(0.013 * k));
      const Vector2<double> want = sim.true_wheel_acceleration(tau);
      sim.advance(tau);
      const Vector2<double> got = sim.first_stage_wheel_acceleration();
      REQUIRE(std::memcmp(want.data(), got.data(), sizeof(double) * 2) == 0);
    }
  }
}

namespace {

template <class V>
bool same_mem(const V& a, const V& b) {
  return std::memcmp(a.data(), b.data(), sizeof(typename V::Scalar) * static_cast<std::size_t>(a.size())) == 0;
}

/// Two copies of a loop, the truth computed again in one (set_reuse_tracking(false)) and taken
/// from the controller in the other: every logged number equal bit for bit; returns the steps
/// at which the controller offered its tracking state (the reuse happened).
template <class Loop, class State = std::decay_t<decltype(std::declval<Loop&>().state())>>
long compare_reuse(Loop on, long steps, const State* x0 = nullptr) {
  Loop off = on;
  off.set_reuse_tracking(false);
  if (x0) {
    on.reset(*x0);
    off.reset(*x0);
  }
  long offered = 0;
  for (long k = 0; k < steps; ++k) {
    const auto& a = on.step();
    const auto& b = off.step();
    offered += on.controller().exact_tracking() != nullptr ? 1 : 0;
    REQUIRE(same_mem(a.e, b.e));
    REQUIRE(same_mem(a.s, b.s));
    REQUIRE(same_mem(a.p_P, b.p_P));
    REQUIRE(same_mem(a.f, b.f));
    REQUIRE(same_mem(a.control.tau, b.control.tau));
    REQUIRE(same_mem(a.x, b.x));
    REQUIRE(same_mem(on.truth().tracking().kappa, off.truth().tracking().kappa));
    REQUIRE(same_mem(on.truth().tracking().zeta_dot, off.truth().tracking().zeta_dot));
  }
  return offered;
}

}  // namespace

// Issue 27: with exact sensors the truth's tracking output is the controller's own (the same
// function of the same values), so the loop takes it instead of computing it again.
TEST_CASE("the truth taken from the controller's tracking state equals the truth computed again, bit for bit",
          "[closed_loop]") {
  using L = ClosedLoop<double, Asmc<double>>;
  CHECK(compare_reuse(L(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::circle()), 6000) == 6000);
  CHECK(compare_reuse(ClosedLoop<float, Asmc<float>>(paper_plant<float>(), Asmc<float>(paper_asmc<float>()),
                                                     Trajectory<float>::circle()),
                      6000) == 6000);
  CHECK(compare_reuse(ClosedLoop<double, FeedbackLinearization<double>>(
                          paper_plant(), FeedbackLinearization<double>(paper_fl()), Trajectory<double>::figure_eight()),
                      4000) == 4000);
  CHECK(
      compare_reuse(ClosedLoop<double, FeedbackLinearizationIntegral<double>>(
                        paper_plant(), FeedbackLinearizationIntegral<double>(paper_fli()), Trajectory<double>::line()),
                    4000) == 4000);
  CHECK(compare_reuse(ClosedLoop<double, BoundaryLayerSmc<double>>(paper_plant(), BoundaryLayerSmc<double>(paper_smc()),
                                                                   Trajectory<double>::circle()),
                      4000) == 4000);
  // A heading past 16 turns, which the controller and the truth wrap alike (remainder, then sincos).
  StateVector<double> far = StateVector<double>::Zero();
  far[state::kTheta] = 120.0;
  CHECK(compare_reuse(L(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::circle()), 3000, &far) == 3000);
  // The controller's geometry is not the plant's: never taken, computed again.
  RobotParameters<double> wide = paper::robot<double>();
  wide.b = 0.31;
  CHECK(compare_reuse(L(SlippingWmr<double>(wide), Asmc<double>(paper_asmc()), Trajectory<double>::circle()), 2000) ==
        2000);  // offered by the controller ...
  L other(SlippingWmr<double>(wide), Asmc<double>(paper_asmc()), Trajectory<double>::circle());
  for (int k = 0; k < 2000; ++k) {
    const StepRecord<double>& r = other.step();
    REQUIRE(r.e.norm() == Approx(true_distance(r, paper::kC)).margin(1e-12));  // ... but the truth is the plant's
  }
  // Laws that compute only part of the state offer none.
  ClosedLoop<double, Backstepping<double>> bs(paper_plant(), Backstepping<double>(paper_backstepping()),
                                              Trajectory<double>::circle());
  CHECK(compare_reuse(bs, 2000) == 0);
}

TEST_CASE("the friction plant: the truth taken from the controller equals the truth computed again, traction on",
          "[closed_loop]") {
  FrictionPlantConfig<double> c;
  c.floor.floor_friction = 0.3;  // the wheels break loose: traction control latches their rates out
  AsmcConfig<double> a = paper_asmc();
  a.traction = TractionConfig<double>::from_robot(paper::robot<double>(), 1e-3);
  a.tau_max = 5;
  ClosedLoop<double, Asmc<double>, FrictionPlant<double>> loop(FrictionPlant<double>(c), Asmc<double>(a),
                                                               Trajectory<double>::figure_eight());
  const long offered = compare_reuse(loop, 6000);
  CHECK(offered > 0);
  CHECK(offered <= 6000);
}
