// Skid-steer test helpers (tests/core/test_skid_steer.cpp, tests/mujoco/test_mujoco.cpp): a four-wheel
// robot, and the robot spun in place:
// the sides held at +-wheel_rate by a proportional speed loop, the steady
// state averaged over the last second of four.
#pragma once

#include <cmath>

#include "wmr/robot_parameters.hpp"
#include "wmr/types.hpp"

namespace wmr::test {

/// A four-wheel skid-steer robot: two wheels a side at x = +-L, half track b, G on M, 48 kg.
inline RobotParameters<double> four_wheels(double L = 0.25, double b = 0.3) {
  RobotParameters<double> p;
  p.m_G = 40;
  p.I_G = 2;
  p.a = 0;
  p.m_W = 2;
  p.I_W = 0.02;
  p.I_D = 0.01;
  p.b = b;
  p.r = 0.15;
  p.caster_front = 0;
  p.caster_back = 0;
  p.wheels_per_side = 2;
  p.wheel_x = {L, -L, 0, 0};
  return p;
}

struct SpinResult {
  double yaw_rate = 0, wheel_rate_R = 0, wheel_rate_L = 0, torque_R = 0, torque_L = 0, skid = 0;
};

template <class Plant>
SpinResult spin_in_place(Plant& plant, double wheel_rate, double seconds = 4, double gain = 20) {
  SpinResult s;
  const long n = std::lround(seconds / plant.dt()), tail = std::lround(1.0 / plant.dt());
  for (long k = 0; k < n; ++k) {
    const auto m = plant.measure();
    const ControlVector<double> tau(gain * (wheel_rate - m.wheel_rates[0]), gain * (-wheel_rate - m.wheel_rates[1]));
    if (k >= n - tail) {
      s.yaw_rate += m.pose_rate[2];
      s.wheel_rate_R += m.wheel_rates[0];
      s.wheel_rate_L += m.wheel_rates[1];
      s.torque_R += tau[0];
      s.torque_L += tau[1];
      s.skid += plant.true_exogenous().skid;
    }
    plant.advance(tau);
  }
  for (double* x : {&s.yaw_rate, &s.wheel_rate_R, &s.wheel_rate_L, &s.torque_R, &s.torque_L, &s.skid})
    *x /= double(tail);
  return s;
}

}  // namespace wmr::test
