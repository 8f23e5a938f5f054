// The wheels' bearing friction (bearing_friction.hpp): the law, its checks,
// and what the paper's and the friction plant do with it.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "wmr/bearing_friction.hpp"
#include "wmr/friction_plant.hpp"
#include "wmr/plant.hpp"
#include "wmr/random.hpp"
#include "wmr/simulator.hpp"

using namespace wmr;
using S = StateVector<double>;

namespace {
const RobotParameters<double> P = RobotParameters<double>::table1();
const BearingFriction<double> F{0.05, 0.3, 0.1};
}  // namespace

TEST_CASE("the law: viscous plus tanh-smoothed Coulomb, odd, saturating at the Coulomb torque") {
  CHECK(F.torque(0.0) == 0.0);
  for (double w : {0.01, 0.3, 2.0, 9.0}) {
    CHECK(F.torque(-w) == -F.torque(w));
    CHECK(F.torque(w) == Approx(0.05 * w + 0.3 * std::tanh(w / 0.1)).epsilon(1e-15));
  }
  CHECK(F.torque(10.0) - 0.05 * 10.0 == Approx(0.3).epsilon(1e-12));          // Coulomb saturated
  CHECK(F.torque(0.001) == Approx(0.05 * 0.001 + 0.3 * 0.01).epsilon(1e-4));  // linear near 0 (tanh)
  CHECK_FALSE(BearingFriction<double>::none().active());
  CHECK(BearingFriction<double>{0, 0.2}.active());
  CHECK(BearingFriction<double>{0.1, 0}.active());
}

TEST_CASE("check_bearing refuses negative, non-finite and a zero tanh width") {
  CHECK(check_bearing(F) == ConfigError::None);
  CHECK(check_bearing(BearingFriction<double>::none()) == ConfigError::None);
  CHECK(check_bearing(BearingFriction<double>{-0.1, 0}) == ConfigError::NonPositiveBound);
  CHECK(check_bearing(BearingFriction<double>{0, -1}) == ConfigError::NonPositiveBound);
  CHECK(check_bearing(BearingFriction<double>{0, 1, 0}) == ConfigError::NonPositiveBound);
  CHECK(check_bearing(BearingFriction<double>{std::nan(""), 0}) == ConfigError::NonFinite);
  CHECK(check_bearing(BearingFriction<double>{0, std::numeric_limits<double>::infinity()}) == ConfigError::NonFinite);
  FrictionPlantConfig<double> c;
  c.bearing = BearingFriction<double>{0, -1};
  CHECK(c.check() == ConfigError::NonPositiveBound);
}

TEST_CASE("paper plant: the friction enters eq. (13) as a torque, v' differs by -M^-1 tau_f(v)") {
  const SlipProfile<double> slip = SlipProfile<double>::paper();
  SlippingWmr<double> with(P, slip, Disturbance<double>::none(), MotorLimits<double>::none(), F);
  SlippingWmr<double> without(P, slip);
  Matrix2<double> Minv;
  REQUIRE(invert2(without.dynamics().M(), Minv));
  SplitMix64 rng(7);
  for (int i = 0; i < 50; ++i) {
    S x = S::Zero();
    for (int k = 0; k < 5; ++k) x[k] = 4 * rng.uniform01() - 2;
    x[state::kPhidotR] *= 10;
    x[state::kPhidotL] *= 10;
    const ControlVector<double> tau(10 * rng.uniform01() - 5, 10 * rng.uniform01() - 5);
    with.set_torque(tau);
    without.set_torque(tau);
    S a, b;
    const double t = 3 * rng.uniform01();
    with(x, a, t);
    without(x, b, t);
    const Vector2<double> tf(F.torque(x[state::kPhidotR]), F.torque(x[state::kPhidotL]));
    const Vector2<double> expect = -(Minv * tf);
    CHECK((a.segment<2>(3) - b.segment<2>(3) - expect).norm() < 1e-12 * (1 + expect.norm()));
    CHECK(a.head<3>() == b.head<3>());  // the kinematics are untouched
    const ControlVector<double> tw = with.wheel_torque(x, tau);
    CHECK((tw - (tau - tf)).norm() < 1e-15);
  }
}

TEST_CASE("paper plant: the friction only dissipates, d/dt (v^T M v / 2) = v^T tau - v^T tau_f(v) <= v^T tau") {
  SlippingWmr<double> plant(P, SlipProfile<double>::none(), Disturbance<double>::none(), MotorLimits<double>::none(),
                            F);
  const Matrix2<double> M = plant.dynamics().M();
  SplitMix64 rng(3);
  for (int i = 0; i < 50; ++i) {
    S x = S::Zero();
    x[state::kPhidotR] = 20 * rng.uniform01() - 10;
    x[state::kPhidotL] = 20 * rng.uniform01() - 10;
    const ControlVector<double> tau(10 * rng.uniform01() - 5, 10 * rng.uniform01() - 5);
    plant.set_torque(tau);
    S dx;
    plant(x, dx, 0.0);
    const Vector2<double> v = x.segment<2>(3);
    const Vector2<double> tf(F.torque(v[0]), F.torque(v[1]));
    CHECK(v.dot(M * dx.segment<2>(3)) == Approx(v.dot(tau) - v.dot(tf)).margin(1e-12));
    CHECK(v.dot(tf) >= 0);
  }
}

TEST_CASE("no friction is the plant without it, bit for bit, with and without motors") {
  for (const MotorLimits<double>& m : {MotorLimits<double>::none(), MotorLimits<double>{6, 20}}) {
    const SlippingWmr<double> a(P, SlipProfile<double>::paper(), Disturbance<double>::none(), m);
    const SlippingWmr<double> b(P, SlipProfile<double>::paper(), Disturbance<double>::none(), m,
                                BearingFriction<double>::none());
    SlippingSimulator<double> sa(a, 1e-3), sb(b, 1e-3);
    for (int k = 0; k < 3000; ++k) {
      const ControlVector<double> tau(4 * std::sin(1e-3 * k), 3.0);
      sa.advance(tau);
      sb.advance(tau);
    }
    CHECK(sa.state() == sb.state());
  }
}

TEST_CASE("friction plant: a coasting robot stops sooner with bearing friction, and none changes no bit") {
  FrictionPlantConfig<double> c;
  c.floor.floor_friction = 0.8;
  S x0 = S::Zero();
  x0[state::kPhidotR] = x0[state::kPhidotL] = 5;  // rolling at 0.75 m/s
  FrictionPlantConfig<double> cf = c;
  cf.bearing = F;
  FrictionPlantConfig<double> cn = c;
  cn.bearing = BearingFriction<double>::none();
  FrictionPlant<double> plain(c, x0), fric(cf, x0), none(cn, x0);
  const ControlVector<double> zero(0, 0);
  for (int k = 0; k < 500; ++k) {
    plain.advance(zero);
    fric.advance(zero);
    none.advance(zero);
  }
  CHECK(none.state() == plain.state());
  const double w_plain = plain.state()[state::kPhidotR], w_fric = fric.state()[state::kPhidotR];
  CHECK(w_fric < w_plain - 0.05);  // slowed by the friction
  CHECK(w_fric > 0);               // but still rolling forward after 0.5 s
  // The wheel torque it reports is the command less the friction at the wheel rates.
  const ControlVector<double> tw = fric.true_wheel_torque(ControlVector<double>(1, 1));
  CHECK(tw[0] == Approx(1 - F.torque(w_fric)).epsilon(1e-12));
}
