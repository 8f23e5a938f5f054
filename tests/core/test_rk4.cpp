// The classic RK4 stepper: the exact one-step polynomial on a linear ODE, exact
// quadrature of cubics, and fourth-order convergence on the slipping plant.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "wmr/plant.hpp"
#include "wmr/rk4.hpp"

using Vec1 = Eigen::Matrix<double, 1, 1>;

TEST_CASE("one RK4 step of x' = lambda x is the 4th-order Taylor polynomial", "[rk4]") {
  wmr::Rk4<Vec1> rk;
  const double lambda = -3.0, h = 0.1;
  auto sys = [&](const Vec1& x, Vec1& dx, double) { dx = lambda * x; };
  Vec1 x(1.0);
  rk.do_step(sys, x, 0.0, h);
  const double z = lambda * h;
  CHECK(x[0] == Approx(1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24).epsilon(1e-15));
}

TEST_CASE("RK4 integrates a cubic in t exactly (Simpson's rule)", "[rk4]") {
  wmr::Rk4<Vec1> rk;
  auto sys = [](const Vec1&, Vec1& dx, double t) { dx[0] = 4 * t * t * t - 3 * t * t + 1; };
  Vec1 x(0.0);
  double t = 0;
  for (int i = 0; i < 7; ++i, t += 0.3) rk.do_step(sys, x, t, 0.3);
  const double T = 2.1;
  CHECK(x[0] == Approx(T * T * T * T - T * T * T + T).epsilon(1e-13));
}

namespace {
wmr::StateVector<double> open_loop(double dt, double t0, double t1) {
  wmr::SlippingWmr<double> plant(wmr::RobotParameters<double>::table1(), wmr::SlipProfile<double>::paper(),
                                 wmr::Disturbance<double>::paper());
  plant.set_torque(wmr::ControlVector<double>(4.0, 3.2));
  wmr::Rk4<wmr::StateVector<double>> rk;
  wmr::StateVector<double> x = wmr::StateVector<double>::Zero();
  x[wmr::state::kPhidotR] = 2.0;
  x[wmr::state::kPhidotL] = 1.0;
  const long n = std::lround((t1 - t0) / dt);
  for (long k = 0; k < n; ++k) rk.do_step(plant, x, t0 + k * dt, dt);
  return x;
}
}  // namespace

TEST_CASE("RK4 on the slipping plant converges with order 4", "[rk4]") {
  // Open loop across the edge of the slippery patch (t = 5 s), smooth inputs.
  const double t0 = 4.0, t1 = 6.0;
  const auto ref = open_loop(0.04 / 64, t0, t1);
  double err[3];
  const double dts[3] = {0.04, 0.02, 0.01};
  for (int i = 0; i < 3; ++i) err[i] = (open_loop(dts[i], t0, t1) - ref).norm();
  const double r1 = err[0] / err[1], r2 = err[1] / err[2];
  INFO("errors " << err[0] << " " << err[1] << " " << err[2] << ", ratios " << r1 << " " << r2);
  CHECK(r1 > 13.0);
  CHECK(r1 < 19.0);
  CHECK(r2 > 13.0);
  CHECK(r2 < 19.0);
  // Observed order log2(ratio) close to 4.
  CHECK(std::log2(r2) == Approx(4.0).margin(0.25));
}

TEST_CASE("do_step with t_next = t + dt is the four-argument step bit for bit, and t_next is the last stage's time",
          "[rk4]") {
  using V2 = Eigen::Vector2d;
  wmr::Rk4<V2> a, b;
  V2 xa(1.0, -0.5), xb = xa;
  auto sys = [](const V2& x, V2& dx, double t) { dx << x[1] * std::cos(t), -x[0] + std::sin(3 * t); };
  for (int k = 0; k < 50; ++k) {
    a.do_step(sys, xa, 0.01 * k, 0.01);
    b.do_step(sys, xb, 0.01 * k, 0.01, 0.01 * k + 0.01);
  }
  CHECK(xa == xb);
  std::vector<double> times;
  auto rec = [&](const V2&, V2& dx, double t) {
    times.push_back(t);
    dx.setZero();
  };
  V2 x = V2::Zero();
  wmr::Rk4<V2> c;
  c.do_step(rec, x, 0.2, 0.1, 0.3);  // 0.2 + 0.1 = 0.30000000000000004 != 0.3
  REQUIRE(times.size() == 4);
  CHECK(times[0] == 0.2);
  CHECK(times[1] == 0.2 + 0.05);
  CHECK(times[2] == 0.2 + 0.05);
  CHECK(times[3] == 0.3);
  CHECK(0.2 + 0.1 != 0.3);
}
