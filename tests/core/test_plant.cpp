// The slipping robot: kinematics (5), the perturbed constraints (6)-(8),
// pure rolling without slip, the power balance of (13), and (13) itself.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "wmr/plant.hpp"
#include "wmr/random.hpp"
#include "wmr/rk4.hpp"

using namespace wmr;
using S = StateVector<double>;

namespace {
const RobotParameters<double> P = RobotParameters<double>::table1();

S random_state(SplitMix64& rng) {
  S x = S::Zero();
  for (int i = 0; i < 5; ++i) x[i] = 4 * rng.uniform01() - 2;
  x[state::kPhidotR] *= 10;
  x[state::kPhidotL] *= 10;
  return x;
}
}  // namespace

TEST_CASE("without slip M moves along its heading only (nonholonomic constraint)", "[plant]") {
  SlippingWmr<double> plant(P);
  Rk4<S> rk;
  S x = S::Zero();
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * 1e-3;
    plant.set_torque(ControlVector<double>(2 * std::sin(t), 1.5 * std::cos(0.7 * t)));
    const Vector3<double> pr = plant.pose_rate(x, t);
    const double c = std::cos(x[2]), s = std::sin(x[2]);
    worst = std::max(worst, std::fabs(-pr[0] * s + pr[1] * c));  // lateral velocity of M
    rk.do_step(plant, x, t, 1e-3);
  }
  CHECK(std::hypot(x[0], x[1]) > 0.1);  // it did move
  CHECK(worst < 1e-15);
  CHECK(x.tail<3>().norm() == 0.0);  // slip coordinates stay 0
}

TEST_CASE("pose rates satisfy the perturbed constraints (6)-(8) with the slip rates", "[plant]") {
  SlippingWmr<double> plant(P, SlipProfile<double>::paper());
  SplitMix64 rng(7);
  for (int i = 0; i < 50; ++i) {
    const S x = random_state(rng);
    const double t = 20 * rng.uniform01();
    const Vector3<double> pr = plant.pose_rate(x, t);
    const SlipSample<double> sl = plant.slip()(t);
    const double c = std::cos(x[2]), s = std::sin(x[2]);
    const double xd = pr[0], yd = pr[1], w = pr[2];
    CHECK(-P.r * x[3] + xd * c + yd * s + P.b * w == Approx(sl.rate[0]).margin(1e-14));  // (6)
    CHECK(-P.r * x[4] + xd * c + yd * s - P.b * w == Approx(sl.rate[1]).margin(1e-14));  // (7)
    CHECK(-xd * s + yd * c == Approx(sl.rate[2]).margin(1e-14));                         // (8)
  }
}

TEST_CASE("power balance: d/dt (v^T M v / 2) = v^T tau without slip or disturbance", "[plant]") {
  // B(w) is skew, so it does no work; a wrong M^-1 or a stray term breaks this.
  SlippingWmr<double> plant(P);
  const Matrix2<double> M = plant.dynamics().M();
  SplitMix64 rng(11);
  for (int i = 0; i < 50; ++i) {
    const S x = random_state(rng);
    const ControlVector<double> tau(10 * rng.uniform01() - 5, 10 * rng.uniform01() - 5);
    plant.set_torque(tau);
    S dx;
    plant(x, dx, 0.0);
    const Vector2<double> v = x.segment<2>(3), vd = dx.segment<2>(3);
    CHECK(v.dot(M * vd) == Approx(v.dot(tau)).margin(1e-12));
  }
}

TEST_CASE("wheel accelerations solve eq. (13) with every slip and disturbance term", "[plant]") {
  SlippingWmr<double> plant(P, SlipProfile<double>::paper(), Disturbance<double>::paper());
  const ReducedDynamics<double> d = plant.dynamics();
  SplitMix64 rng(5);
  for (int i = 0; i < 50; ++i) {
    const S x = random_state(rng);
    const double t = 4 + 12 * rng.uniform01();
    const ControlVector<double> tau(10 * rng.uniform01() - 5, 10 * rng.uniform01() - 5);
    plant.set_torque(tau);
    S dx;
    plant(x, dx, t);
    const SlipSample<double> sl = plant.slip()(t);
    const Vector2<double> v = x.segment<2>(3), vd = dx.segment<2>(3);
    const Vector2<double> gd = sl.rate.head<2>(), gdd = sl.accel.head<2>();
    const double etad = sl.rate[2], etadd = sl.accel[2];
    const double w = P.r * (v[0] - v[1]) / (2 * P.b) + (gd[0] - gd[1]) / (2 * P.b);
    Matrix2<double> B;
    B << 0, d.Bc * w, -d.Bc * w, 0;
    const Vector2<double> tau_d(3 + std::sin(0.5 * t), 2.5 + std::cos(0.4 * t));
    const Vector2<double> residual = d.M() * vd + B * v + d.Q() * gdd + B * gd / P.r +
                                     d.Cc * w * etad * Vector2<double>(1, 1) + d.Gc * etadd * Vector2<double>(1, -1) +
                                     tau_d - tau;
    CHECK(residual.norm() < 1e-12);
    CHECK(dx[2] == Approx(w).margin(1e-15));
    CHECK((dx.tail<3>() - sl.rate).norm() == 0.0);
  }
}

TEST_CASE("the exogenous cache never changes values", "[plant]") {
  SlippingWmr<double> plant(P, SlipProfile<double>::paper(), Disturbance<double>::paper());
  const auto a = plant.exogenous(7.25);
  plant.exogenous(3.0);
  const auto b = plant.exogenous(7.25);
  CHECK(a.slip.rate == b.slip.rate);
  CHECK(a.slip.accel == b.slip.accel);
  CHECK(a.tau_d == b.tau_d);
  CHECK(a.tau_d == Disturbance<double>::paper()(7.25));
}

TEST_CASE("direct exogenous evaluation equals the profile and the disturbance evaluated alone, bit for bit",
          "[plant]") {
  Disturbance<double> odd = Disturbance<double>::paper().scaled(0.7);  // shares the slips' 0.5 and 0.4
  const SlipProfile<double> slips[] = {SlipProfile<double>::paper(), SlipProfile<double>::paper().scaled(0.5),
                                       SlipProfile<double>::paper().scaled(0.0),
                                       SlipProfile<double>::paper().repeating(20.0), SlipProfile<double>::none()};
  const Disturbance<double> dists[] = {Disturbance<double>::paper(), odd, Disturbance<double>::none(),
                                       Disturbance<double>::paper().with_step(3.0, Eigen::Vector2d(1, -1))};
  for (const SlipProfile<double>& sl : slips)
    for (const Disturbance<double>& d : dists) {
      SlippingWmr<double> plant(P, sl, d);
      for (int k = 0; k < 4000; k += 7) {
        const double t = 0.01 * k;
        const ExogenousSample<double> ex = plant.exogenous(t);
        const SlipSample<double> want = sl(t);
        CHECK(std::memcmp(ex.slip.rate.data(), want.rate.data(), sizeof(double) * 3) == 0);
        CHECK(std::memcmp(ex.slip.accel.data(), want.accel.data(), sizeof(double) * 3) == 0);
        const Eigen::Vector2d td = d(t);
        CHECK(std::memcmp(ex.tau_d.data(), td.data(), sizeof(double) * 2) == 0);
      }
    }
}

TEST_CASE("the stage shift: t + h from the cached t by the addition theorems, else directly", "[plant]") {
  SlippingWmr<double> shifted(P, SlipProfile<double>::paper(), Disturbance<double>::paper());
  shifted.set_stage_shift(0.0005);
  SlippingWmr<double> direct(P, SlipProfile<double>::paper(), Disturbance<double>::paper());
  for (double t = 4.0; t < 16.0; t += 0.001) {
    shifted.exogenous(t);
    const auto a = shifted.exogenous(t + 0.0005);  // the shortcut
    const auto b = direct.exogenous(t + 0.0005);
    CHECK((a.slip.rate - b.slip.rate).cwiseAbs().maxCoeff() < 1e-13);
    CHECK((a.slip.accel - b.slip.accel).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((a.tau_d - b.tau_d).cwiseAbs().maxCoeff() < 1e-13);
  }
  // Any other time is evaluated directly, bit for bit.
  shifted.exogenous(7.0);
  const auto c = shifted.exogenous(7.25);
  const auto e = direct.exogenous(7.25);
  CHECK(c.slip.rate == e.slip.rate);
  CHECK(c.tau_d == e.tau_d);
  // Off again: the same as never set.
  shifted.set_stage_shift(0);
  shifted.exogenous(7.0);
  CHECK(shifted.exogenous(7.0005).slip.rate == direct.exogenous(7.0005).slip.rate);
}
