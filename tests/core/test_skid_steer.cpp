// Skid-steer robots (docs/MODEL.md 17): the ICR expansion factor, the
// equivalent differential drive the controllers see, the wheel loads, and
// the friction plant's spin in place against the hand-computed ICR case.
#include <catch2/catch.hpp>
#include <cmath>

#include "wmr/friction_plant.hpp"
#include "wmr/robot_parameters.hpp"
#include "skid_spin.hpp"

using wmr::RobotParameters;

namespace {

using wmr::test::four_wheels;

/// The yaw moment about M of the floor's Coulomb forces in the quasi-static
/// spin (RobotParameters::icr_expansion's equation), per unit mu N.
double spin_moment(const RobotParameters<double>& p, double chi) {
  const double rho = chi * p.b;
  double f = 0;
  for (int j = 0; j < p.wheels_per_side; ++j) {
    const double x = p.wheel_x[j];
    f += (p.b * rho - (x * x + p.b * p.b)) / std::hypot(rho - p.b, x);
  }
  return f;
}

}  // namespace

TEST_CASE("ICR expansion factor: 1 + (L/b)^2 for two wheels a side, the moment's root for three") {
  const RobotParameters<double> p = four_wheels(0.25, 0.3);
  CHECK(p.icr_expansion() == Approx(1 + (0.25 / 0.3) * (0.25 / 0.3)).epsilon(1e-14));
  // Husky's and Jackal's layouts (data/robots): 1.805 and 1.487, beside the
  // separation multipliers their makers' diff_drive_controller configs use, 1.875 and 1.5.
  CHECK(four_wheels(0.256, 0.2854).icr_expansion() == Approx(1.8046).epsilon(1e-4));
  CHECK(four_wheels(0.131, 0.187795).icr_expansion() == Approx(1.4866).epsilon(1e-4));
  RobotParameters<double> six = four_wheels();
  six.wheels_per_side = 3;
  six.wheel_x = {0.4, 0, -0.4, 0};
  const double chi = six.icr_expansion();
  CHECK(chi > 1);
  CHECK(std::abs(spin_moment(six, chi)) < 1e-9);
  CHECK(spin_moment(six, chi * (1 - 1e-6)) < 0);
  CHECK(spin_moment(six, chi * (1 + 1e-6)) > 0);
  RobotParameters<double> given = four_wheels();
  given.icr_factor = 1.5;
  CHECK(given.icr_expansion() == 1.5);
  CHECK(RobotParameters<double>::table1().icr_expansion() == 1);
}

TEST_CASE("equivalent drive: the robot itself for one wheel a side, the side's sums and chi b for skid steer") {
  const RobotParameters<double> t = RobotParameters<double>::table1();
  const RobotParameters<double> e1 = t.equivalent_drive();
  CHECK(e1.b == t.b);
  CHECK(e1.m_W == t.m_W);
  CHECK(e1.caster_front == t.caster_front);
  const RobotParameters<double> p = four_wheels(0.25, 0.3);
  REQUIRE(p.valid());
  const RobotParameters<double> e = p.equivalent_drive();
  CHECK_FALSE(e.skid_steer());
  CHECK(e.valid());
  CHECK(e.b == Approx(p.icr_expansion() * 0.3));
  CHECK(e.m_W == Approx(4));
  CHECK(e.I_W == Approx(0.04));
  CHECK(e.I_D == Approx(2 * 0.01 + 2 * (2 * 0.25 * 0.25)));
  CHECK(e.caster_front == Approx(0.25));  // the front and rear wheels carry the pitch moment
  CHECK(e.caster_back == Approx(-0.25));
  CHECK(e.statically_stable());
}

TEST_CASE("skid-steer layouts refused: casters, a wheel count outside 1..4, wheels not centred on M") {
  RobotParameters<double> p = four_wheels();
  p.caster_front = 0.3;
  CHECK(p.check() == wmr::ConfigError::BadWheelLayout);
  p = four_wheels();
  p.wheel_x = {0.3, -0.2, 0, 0};  // mean 0.05: M is not their centre
  CHECK(p.check() == wmr::ConfigError::BadWheelLayout);
  p = four_wheels();
  p.wheels_per_side = 5;
  CHECK(p.check() == wmr::ConfigError::BadWheelLayout);
  p = four_wheels();
  p.wheel_x = {0.25, 0.25, 0, 0};
  CHECK(p.check() == wmr::ConfigError::BadWheelLayout);
  p = four_wheels();
  p.icr_factor = 0.5;
  CHECK(p.check() == wmr::ConfigError::BadWheelLayout);
  p = four_wheels();
  p.a = 0.3;  // ahead of the front wheels
  CHECK(p.valid());
  CHECK_FALSE(p.statically_stable());
}

TEST_CASE("skid-steer wheel loads: they sum to the weight, carry the pitch moment, and tip beyond the end wheels") {
  RobotParameters<double> p = four_wheels();
  p.wheels_per_side = 3;
  p.wheel_x = {0.4, 0, -0.4, 0};
  p.a = 0.1;
  const double g = 9.81, m = p.m_G + 6 * p.m_W;
  double N[2][4];
  for (double T : {0.0, 20.0, -15.0}) {
    const wmr::NormalLoads<double> n = wmr::skid_normal_loads(p, wmr::SkidLayout<double>::of(p), g, T, 0.5, 10.0, N);
    double sum = 0, moment = 0;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 3; ++j) {
        sum += N[i][j];
        moment += N[i][j] * p.wheel_x[j];
      }
    CHECK(sum == Approx(m * g));
    CHECK(moment == Approx(p.m_G * g * p.a - T));  // the support's moment about M balances G's and the drive's
    CHECK(n.right + n.left == Approx(m * g));
    CHECK(n.right - n.left == Approx(m * 0.5 * p.r / p.b));  // the lateral transfer of a_y = 0.5
    CHECK(n.failure == wmr::SupportFailure::None);
  }
  // A drive torque beyond m g x_front nose-up tips it over its rear wheels.
  CHECK(wmr::skid_normal_loads(p, wmr::SkidLayout<double>::of(p), g, p.m_G * g * p.a - m * g * (-0.4) + 1, 0.0, 10.0, N)
            .failure == wmr::SupportFailure::RearUp);
}

TEST_CASE("friction plant: a skid-steer spin in place matches the hand-computed ICR case") {
  wmr::FrictionPlantConfig<double> c;
  c.robot = four_wheels(0.25, 0.3);
  c.floor.floor_friction = 0.8;
  wmr::FrictionPlant<double> plant(c);
  const wmr::test::SpinResult s = wmr::test::spin_in_place(plant, 4.0);
  const double chi = 1 + (0.25 / 0.3) * (0.25 / 0.3);
  const double b = 0.3, L = 0.25, r = 0.15, mu = 0.8, g = 9.81;
  const double N = (c.robot.m_G + 4 * c.robot.m_W) * g / 4;  // equal loads: G on M, no cornering
  // The rim turns at chi b per unit yaw rate, and each side's torque holds
  // two wheels' longitudinal Coulomb force, the (chi - 1) b part of the sliding direction.
  CHECK(s.yaw_rate == Approx(r * (s.wheel_rate_R - s.wheel_rate_L) / (2 * chi * b)).epsilon(1e-3));
  const double per_wheel = mu * N * (chi - 1) * b / std::hypot((chi - 1) * b, L);
  CHECK(s.torque_R == Approx(2 * r * per_wheel).epsilon(2e-3));
  CHECK(s.torque_L == Approx(-2 * r * per_wheel).epsilon(2e-3));
  // Every wheel skids sideways at L times the yaw rate.
  CHECK(s.skid == Approx(L * s.yaw_rate).epsilon(1e-3));
  CHECK(plant.failure() == wmr::SupportFailure::None);
}

TEST_CASE("friction plant: a skid-steer robot driven straight rolls without skid, as its equivalent drive") {
  wmr::FrictionPlantConfig<double> c;
  c.robot = four_wheels();
  wmr::FrictionPlant<double> plant(c);
  for (int k = 0; k < 2000; ++k) plant.advance(wmr::ControlVector<double>(1.0, 1.0));
  CHECK(std::abs(plant.state()[wmr::state::kTheta]) < 1e-12);
  CHECK(plant.true_exogenous().skid < 1e-12);
  CHECK(plant.parameters().b == Approx(c.robot.icr_expansion() * 0.3));
  const wmr::Vector3<double> n = plant.normal_loads(wmr::ControlVector<double>(1.0, 1.0));
  CHECK(n[2] == 0);
  CHECK(n[0] + n[1] == Approx((c.robot.m_G + 4 * c.robot.m_W) * 9.81));
}
