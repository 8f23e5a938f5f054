// Pure-pursuit baseline (pure_pursuit.hpp): its geometry on hand-made states,
// and closed-loop bounds on the paper's paths (the conformance suite holds it
// to the shared controller contract).
#include "wmr/pure_pursuit.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "wmr/closed_loop.hpp"
#include "wmr/controller_concept.hpp"
#include "wmr/paper.hpp"
#include "wmr/simulator.hpp"

using namespace wmr;

namespace {

template <class S>
PurePursuitConfig<S> paper_pp() {
  PurePursuitConfig<S> c = PurePursuitConfig<S>::from_robot(paper::robot<S>(), S(paper::kC), S(paper::kMhatRatio));
  c.tracking.Lambda << S(paper::kLambda), S(paper::kLambda);
  c.dt = S(paper::kDt);
  return c;
}

/// A measurement of M at (x, y, th) moving at v along its heading.
Measurement<double> at(double x, double y, double th, double v, const PurePursuitConfig<double>& c) {
  Measurement<double> m;
  m.pose << x, y, th;
  m.pose_rate << v * std::cos(th), v * std::sin(th), 0;
  m.wheel_rates << v / c.tracking.r, v / c.tracking.r;
  return m;
}

}  // namespace

static_assert(check_controller<PurePursuit<double>, double>());
static_assert(check_controller<PurePursuit<float, NoTractionControl<float>>, float>());

TEST_CASE("pure pursuit on the path: D at the look-ahead ahead, moving with the robot: no turn, no correction") {
  const PurePursuitConfig<double> c = paper_pp<double>();
  PurePursuit<double> pp;
  REQUIRE(pp.init(c) == ConfigError::None);
  const double th = 0.3, v = 0.4, C = c.tracking.C;
  TrajectoryPoint<double> ref;
  ref.p << 1 + C * std::cos(th), 2 + C * std::sin(th);
  ref.pd << v * std::cos(th), v * std::sin(th);
  ref.pdd.setZero();
  ControlOutput<double> out;
  const StepStatus st = pp.step(at(1, 2, th, v, c), ref, out);
  CHECK(st.ok());
  // v_c = t . p_D' = v, w_c = 0: both wheels at v / r, which they already turn at: no torque.
  CHECK(pp.wheel_rate_command()[0] == Approx(v / c.tracking.r).epsilon(1e-12));
  CHECK(pp.wheel_rate_command()[1] == Approx(v / c.tracking.r).epsilon(1e-12));
  CHECK(std::fabs(out.tau[0]) < 1e-9);
  CHECK(std::fabs(out.tau[1]) < 1e-9);
}

TEST_CASE("pure pursuit: a target ahead and to the left turns left (right wheel faster), at the arc's curvature") {
  const PurePursuitConfig<double> c = paper_pp<double>();
  PurePursuit<double> pp;
  REQUIRE(pp.init(c) == ConfigError::None);
  TrajectoryPoint<double> ref;
  ref.p << 1.0, 0.5;  // in M's frame (robot at the origin, heading 0): d = (1, 0.5)
  ref.pd << 0.5, 0;
  ref.pdd.setZero();
  ControlOutput<double> out;
  pp.step(at(0, 0, 0, 0, c), ref, out);
  const double dx = 1, dy = 0.5, l2 = dx * dx + dy * dy;
  const double v_c = 0.5 + c.k_v * (dx - c.tracking.C);
  const double w_c = v_c * 2 * dy / l2 + c.k_b * dy / std::sqrt(l2);
  const double r = c.tracking.r, b = c.tracking.b;
  CHECK(pp.wheel_rate_command()[0] == Approx((v_c + b * w_c) / r).epsilon(1e-12));
  CHECK(pp.wheel_rate_command()[1] == Approx((v_c - b * w_c) / r).epsilon(1e-12));
  CHECK(pp.wheel_rate_command()[0] > pp.wheel_rate_command()[1]);
  CHECK(out.tau[0] > out.tau[1]);
}

TEST_CASE("pure pursuit: the target on the robot (l = 0) is no singularity: the floor (C/2)^2 holds") {
  const PurePursuitConfig<double> c = paper_pp<double>();
  PurePursuit<double> pp;
  REQUIRE(pp.init(c) == ConfigError::None);
  TrajectoryPoint<double> ref;
  ref.p << 0, 0;
  ref.pd << 0, 0;
  ref.pdd.setZero();
  ControlOutput<double> out;
  CHECK(pp.step(at(0, 0, 0, 0, c), ref, out).ok());
  CHECK(out.tau.allFinite());
}

TEST_CASE("pure pursuit closed loop on the paper's plant: bounded steady error (measured, with margin)") {
  // Measured with the paper's slip and tau_d (wmr_sim --controller pure-pursuit): line 3.8 mm,
  // circle 27.9 mm (pure pursuit cuts inside a curve), figure-eight 52 mm; bounds at about 1.5x.
  struct Case {
    Trajectory<double> traj;
    double bound;
  };
  const Case cases[] = {{paper::example1<double>(), 0.006}, {paper::example2<double>(), 0.042}};
  for (const Case& k : cases) {
    ClosedLoop<double, PurePursuit<double>> loop(paper::plant<double>(), PurePursuit<double>(paper_pp<double>()),
                                                 k.traj);
    double sum = 0;
    int n = 0;
    for (int i = 0; i < 40000; ++i) {
      const StepRecord<double>& r = loop.step();
      REQUIRE(r.control.tau.allFinite());
      if (r.t >= 35.0) {
        sum += r.e.norm();
        ++n;
      }
    }
    CHECK(sum / n < k.bound);
    CHECK(sum / n > 0);  // the slip and tau_d leave something: the loop ran the paper's plant
  }
}

TEST_CASE("pure pursuit: the any-start supervisor acts only under a torque limit, with the target behind") {
  // Target 5 m behind the robot: outside the law's domain (docs/MODEL.md 9.5a). Without a torque
  // limit the law drives (no Recovering, the torque is the law's own); with one the supervisor does.
  PurePursuitConfig<double> c = paper_pp<double>();
  TrajectoryPoint<double> ref;
  ref.p << -5, 0;
  ref.pd << 0.5, 0;
  ref.pdd.setZero();
  ControlOutput<double> free_out, lim_out;
  PurePursuit<double> free_pp(c);
  REQUIRE(free_pp.init_status() == ConfigError::None);
  CHECK_FALSE(free_pp.step(at(0, 0, 0, 0, c), ref, free_out).has(Fault::Recovering));
  CHECK(free_out.tau[0] * free_out.tau[1] > 0);  // the law's own: reverse on both wheels alike
  c.tau_max = 5.0;
  PurePursuit<double> lim_pp(c);
  REQUIRE(lim_pp.init_status() == ConfigError::None);
  const StepStatus st = lim_pp.step(at(0, 0, 0, 0, c), ref, lim_out);
  CHECK(st.has(Fault::Recovering));
  CHECK(lim_out.tau.cwiseAbs().maxCoeff() <= 5.0);
  // The recovery turns toward D (behind: either way, but turning, the wheels opposed), not the
  // law's reverse at full speed on both wheels.
  CHECK(lim_out.tau[0] * lim_out.tau[1] < 0);
}

TEST_CASE("pure pursuit with a motor and no tau_max: the supervisor's limit is the motor's stall torque") {
  // A far start (the circle's target 8 m behind) under a 5 N m stall torque and no tau_max runs
  // as under tau_max = 5 N m: the supervisor's braking curves (recovery.hpp) come from the stall
  // torque. The motor's line is flat here (no-load speed 1e9 rad/s: it clips as tau_max does, to
  // within 2e-7 N m). Given no limit, the recovery turned at full torque and ended elsewhere.
  auto run = [](const PurePursuitConfig<double>& c) {
    ClosedLoop<double, PurePursuit<double>> loop(paper::plant<double>(), PurePursuit<double>(c),
                                                 paper::example2<double>());
    StateVector<double> x0 = StateVector<double>::Zero();
    x0[0] = 13;  // 8 m beyond the circle's start point, heading away from it
    loop.reset(x0);
    long recovering = 0;
    for (int k = 0; k < 8000; ++k) recovering += loop.step().control.status.has(Fault::Recovering);
    CHECK(recovering > 100);
    return Vector2<double>(loop.state()[0], loop.state()[1]);
  };
  PurePursuitConfig<double> c = paper_pp<double>();
  c.tau_max = 5.0;
  const Vector2<double> by_tau = run(c);
  c.tau_max = std::numeric_limits<double>::infinity();
  c.motor = MotorLimits<double>{5.0, 1e9};
  const Vector2<double> by_motor = run(c);
  INFO("tau_max: (" << by_tau.transpose() << "), motor: (" << by_motor.transpose() << ")");
  CHECK((by_tau - by_motor).norm() < 1e-3);
}
