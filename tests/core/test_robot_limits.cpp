// What a robot can do (include/wmr/robot_limits.hpp, docs/MODEL.md 14): the
// static loads, the tipping interval and the default torque limit, checked
// against the friction plant's load model (friction_plant.hpp) they must agree
// with, and the tip-over angles against the geometry they come from.
#include "wmr/robot_limits.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "wmr/friction_plant.hpp"

using namespace wmr;

namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;
}

TEST_CASE("static loads: Table 1 rests 43.6 N on its caster, 46.8 N on each wheel, the weight in all") {
  const RobotParameters<double> p = RobotParameters<double>::table1();
  const StaticLoads<double> l = static_loads(p);
  CHECK(l.front == Approx(10 * 9.81 * 0.2 / 0.45));
  CHECK(l.wheel == Approx(46.87).epsilon(1e-3));
  CHECK(l.back == 0);
  CHECK(2 * l.wheel + l.front + l.back == Approx((p.m_G + 2 * p.m_W) * kGravity));
  // The friction plant's loads at rest are the same numbers.
  const NormalLoads<double> n = normal_loads(p, kGravity, 0.0, 0.0);
  CHECK(n.right == Approx(l.wheel));
  CHECK(n.caster == Approx(l.front));
}

TEST_CASE("tipping interval: a torque sum just inside keeps every load, just outside loses one") {
  RobotParameters<double> both = RobotParameters<double>::table1();
  both.caster_back = -0.3;
  RobotParameters<double> g_behind = RobotParameters<double>::table1();  // G behind the axle, a back caster only
  g_behind.a = -0.05;
  g_behind.caster_front = 0;
  g_behind.caster_back = -0.25;
  for (const RobotParameters<double>& p : {RobotParameters<double>::table1(), both, g_behind}) {
    const TorqueSumInterval<double> t = tipping_interval(p);
    REQUIRE(t.low < 0);
    REQUIRE(t.high > 0);
    CHECK(normal_loads(p, kGravity, 0.99 * t.high, 0.0).failure == SupportFailure::None);
    CHECK(normal_loads(p, kGravity, 1.01 * t.high, 0.0).failure != SupportFailure::None);
    CHECK(normal_loads(p, kGravity, 0.99 * t.low, 0.0).failure == SupportFailure::None);
    CHECK(normal_loads(p, kGravity, 1.01 * t.low, 0.0).failure != SupportFailure::None);
  }
  const TorqueSumInterval<double> t1 = tipping_interval(RobotParameters<double>::table1());
  CHECK(t1.high == Approx(19.62));                    // m_G g a: rears up
  CHECK(t1.low == Approx(19.62 - 14 * 9.81 * 0.45));  // noses over onto the caster: -42.2 N m
  // A robot that does not stand on its casters has no interval to keep.
  RobotParameters<double> unstable = RobotParameters<double>::table1();
  unstable.caster_front = 0.1;  // G (0.2 m ahead) beyond the caster
  CHECK(std::isinf(tipping_interval(unstable).high));
}

TEST_CASE("tip-over angles: G over the edge the platform pivots on") {
  const TipOverAngles<double> t1 = tip_over_angles(RobotParameters<double>::table1());
  CHECK(t1.nose_up * kDeg == Approx(90));  // no back caster: about the axle, G at axle height
  CHECK(t1.nose_down * kDeg == Approx(std::atan2(0.45 - 0.2, 0.15) * kDeg));  // about the caster: 59 deg
  CHECK(t1.nose_down * kDeg == Approx(59.04).epsilon(1e-3));
  // Rotating G about the front caster's contact by the angle puts it straight above the contact.
  const RobotParameters<double> p = RobotParameters<double>::table1();
  const double ang = t1.nose_down, dx = p.a - p.caster_front, dz = p.r;  // G relative to the contact
  CHECK(dx * std::cos(ang) + dz * std::sin(ang) == Approx(0).margin(1e-12));
  RobotParameters<double> back = p;
  back.caster_back = -0.2;
  CHECK(tip_over_angles(back).nose_up == Approx(std::atan2(0.2 + 0.2, 0.15)));
}

TEST_CASE("default torque limit: the least of stall torque, traction and the tipping share") {
  const RobotParameters<double> p = RobotParameters<double>::table1();
  const TorqueLimit<double> none = default_torque_limit(p, MotorLimits<double>::none());
  CHECK(none.source == TorqueLimitSource::Traction);
  CHECK(none.value == Approx(0.8 * static_loads(p).wheel * 0.15));  // 5.62 N m
  CHECK(none.value == Approx(5.624).epsilon(1e-3));
  CHECK(none.tipping == Approx(0.8 * 19.62 / 2));  // the smaller side of the interval, per wheel
  CHECK(std::isinf(none.motor));
  // A 3 N m motor is the least.
  const TorqueLimit<double> m3 = default_torque_limit(p, MotorLimits<double>{3.0, 20.0});
  CHECK(m3.source == TorqueLimitSource::Motor);
  CHECK(m3.value == 3.0);
  // G close to the axle: the tipping share binds.
  RobotParameters<double> near = p;
  near.a = 0.02;
  const TorqueLimit<double> tip = default_torque_limit(near, MotorLimits<double>::none());
  CHECK(tip.source == TorqueLimitSource::Tipping);
  CHECK(tip.value == Approx(0.8 * 10 * 9.81 * 0.02 / 2));
  // Two wheels at the limit stay inside the tipping interval, both ways.
  for (const RobotParameters<double>& q : {p, near}) {
    const double lim = default_torque_limit(q, MotorLimits<double>::none()).value;
    CHECK(normal_loads(q, kGravity, 2 * lim, 0.0).failure == SupportFailure::None);
    CHECK(normal_loads(q, kGravity, -2 * lim, 0.0).failure == SupportFailure::None);
  }
  // Finite and positive for a robot that does not stand (no tipping share then).
  RobotParameters<double> unstable = p;
  unstable.caster_front = 0;
  const TorqueLimit<double> u = default_torque_limit(unstable, MotorLimits<double>::none());
  CHECK(std::isfinite(u.value));
  CHECK(u.value > 0);
  // float as double, to float's precision.
  CHECK(default_torque_limit(p.cast<float>(), MotorLimits<float>::none()).value == Approx(none.value).epsilon(1e-6));
}
